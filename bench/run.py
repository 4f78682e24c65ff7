#!/usr/bin/env python3
"""Runs eggshade's benchmarks and writes OUT/results.json (bench/plot.py turns it into tables and
plots): mesh generation against memset/memcpy (Google Benchmark), frame times of Gouraud,
Phong and Analytic (`eggshade bench`) against the legacy pipeline and the rasteriser floor
(eggshade_frame_bench) at 1280x800, image error against a high-N ground truth, and, when the
viewer is built, its start-up, idle CPU and interactive frame under Xvfb next to the headless
frame, timed in the same run.

Usage: bench/run.py [--build DIR] [--out DIR] [--quick] [--only-viewer-frames | --only-image-error]
Standard library only. Takes about 6-8 minutes on 2 cores (--quick: about 3).
"""

import argparse
import json
import os
import platform
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
WIDTH, HEIGHT = 1280, 800
FRAME_NS = [16, 64, 256, 1024, 2048]
# Frames per process and rounds per N: enough for a stable median, few enough that N = 2048
# (seconds a frame for the legacy pipeline) keeps the whole run within minutes. Each round runs
# every mode once, in alternating order, so that a change in the machine's load (it is shared)
# hits all modes alike; the reported median is the median of the rounds' medians.
FRAMES = {16: 40, 64: 40, 256: 15, 1024: 5, 2048: 3}
ROUNDS = {16: 3, 64: 3, 256: 3, 1024: 3, 2048: 2}
QUICK_FRAMES = {16: 20, 64: 20, 256: 8, 1024: 3, 2048: 2}
QUICK_ROUNDS = {16: 1, 64: 1, 256: 1, 1024: 1, 2048: 1}
ERROR_NS = [8, 12, 16, 24, 32, 48, 64, 128, 256, 512]
TRUTH_N = 2048


def log(text):
    print(f"bench: {text}", file=sys.stderr, flush=True)


def run_json(command):
    """Runs a command that prints one JSON object; returns it with the child's CPU seconds."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    result = subprocess.run(command, capture_output=True, text=True)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, command))} failed:\n{result.stderr}")
    parsed = json.loads(result.stdout.strip().splitlines()[-1])
    parsed["_cpu_s"] = (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)
    parsed["_wall_s"] = wall
    return parsed


def machine():
    cpu = "unknown"
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    memory = "unknown"
    for line in Path("/proc/meminfo").read_text().splitlines():
        if line.startswith("MemTotal"):
            memory = f"{int(line.split()[1]) / 1048576:.0f} GiB"
    return {"cpu": cpu, "cores": os.cpu_count(), "memory": memory, "kernel": platform.release(),
            "load_average_start": os.getloadavg()[0],
            "date": time.strftime("%Y-%m-%d %H:%M %Z")}


def mesh_benchmarks(build, out, quick):
    log("mesh generation vs memset/memcpy, subdivision change (Google Benchmark)")
    path = out / "mesh-benchmark.json"
    command = [build / "bench/eggshade_mesh_bench", f"--benchmark_out={path}",
               "--benchmark_out_format=json", "--benchmark_format=console"]
    if quick:
        command.append("--benchmark_min_time=0.1")
    else:
        # Repetitions randomly interleaved: generation and memset/memcpy see the same memory
        # bandwidth (it moves a lot on a shared machine) instead of each its own moment.
        command += ["--benchmark_repetitions=6", "--benchmark_enable_random_interleaving=true",
                    "--benchmark_report_aggregates_only=true"]
    subprocess.run(command, check=True, stdout=sys.stderr)
    rows = {}
    for b in json.loads(path.read_text())["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        match = re.match(r"BM_(\w+)/(\d+)", b["name"])
        rows.setdefault(match.group(1), {})[int(match.group(2))] = {
            "real_ms": b["real_time"], "cpu_ms": b["cpu_time"],
            "bytes_per_second": b.get("bytes_per_second"),
            "vertices_per_second": b.get("items_per_second"), "MB": b.get("MB")}
    return rows


def frame_benchmarks(build, frames, rounds, shader_variants):
    eggshade = build / "eggshade"
    frame_bench = build / "bench/eggshade_frame_bench"
    results = []
    for n in FRAME_NS:
        k = frames[n]
        runs = [("floor", [frame_bench, "--mode", "floor"]),
                ("phong", [eggshade, "bench", "--shading", "phong"]),
                ("gouraud", [eggshade, "bench", "--shading", "gouraud"]),
                # Phong with the egg's exact normal per fragment: what the normal's search costs.
                ("analytic", [eggshade, "bench", "--shading", "analytic"]),
                ("legacy", [frame_bench, "--mode", "legacy"])]
        if n == 64:
            for name, directory in shader_variants.items():
                runs.append((name, [eggshade, "bench", "--shading", "phong", "--shaders", directory]))
        common = ["--subdivisions", str(n), "--width", str(WIDTH), "--height", str(HEIGHT)]
        per_mode = {mode: [] for mode, _ in runs}
        for r in range(rounds[n]):
            for mode, command in (runs if r % 2 == 0 else runs[::-1]):
                log(f"frames: N = {n}, {mode}, round {r + 1}/{rounds[n]}, {k} frames")
                per_mode[mode].append(run_json(command + common + ["--frames", str(k)]))
        for mode, command in runs:
            # CPU time per frame over all threads (the rasteriser's included): a run of one frame
            # gives the start-up to subtract. Less sensitive to other load than wall time.
            one = run_json(command + common + ["--frames", "1"])
            done = per_mode[mode]
            result = dict(done[0])
            result["ms_median"] = statistics.median(d["ms_median"] for d in done)
            result["ms_p95"] = statistics.median(d["ms_p95"] for d in done)
            result["round_medians"] = [d["ms_median"] for d in done]
            result["frames"] = k * len(done)
            cpu = statistics.median(d["_cpu_s"] for d in done)
            result["cpu_ms_per_frame"] = max(0.0, (cpu - one["_cpu_s"]) * 1000 / (k - 1))
            result["mode"] = mode
            results.append(result)
    return results


def shader_variants(work):
    """Profiling variants of the Phong program at N = 64, built from shaders/ for --shaders DIR:
    what the lighting costs on this rasteriser apart from everything else a frame does."""
    variants = {}
    # 1. No lighting: the normal interpolated and renormalised, nothing else.
    unlit = work / "phong-unlit"
    shutil.copytree(ROOT / "shaders", unlit)
    (unlit / "phong.frag").write_text(
        "#version 330 core\n// Bench variant: Phong's inputs with no lighting.\n"
        "in vec3 v_position;\nin vec3 v_normal;\nout vec4 fragColour;\n"
        "void main() { fragColour = vec4(normalize(v_normal) * 0.5 + 0.5, 1.0); }\n")
    variants["phong-unlit"] = unlit
    # 2. The shipped equation with the specular power left out (N·H instead of pow(N·H, s)):
    # what llvmpipe's pow, an exp2 of a log2, costs per fragment.
    no_pow = work / "phong-no-pow"
    shutil.copytree(ROOT / "shaders", no_pow)
    lighting = (no_pow / "lighting.glsl").read_text()
    power = "pow(base, u_material.shininess)"
    if power in lighting:
        (no_pow / "lighting.glsl").write_text(lighting.replace(power, "base"))
        variants["phong-no-pow"] = no_pow
    else:
        log("lighting.glsl has no pow(base, u_material.shininess) as expected: skipping phong-no-pow")
    return variants


def image_error(build, out):
    log(f"image error against Phong at N = {TRUTH_N}")
    images = build / "bench-images"  # 31 renders: kept for looking at, not beside the results
    images.mkdir(exist_ok=True)
    eggshade = build / "eggshade"

    def render(shading, n):
        path = images / f"{shading}-{n}.png"
        subprocess.run([eggshade, "render", "--shading", shading, "--subdivisions", str(n),
                        "--width", str(WIDTH), "--height", str(HEIGHT), "--output", path], check=True)
        return path

    truth = render("phong", TRUTH_N)
    rows = []
    # Analytic: Phong with the exact normal, so that what is left of its error is the facets'.
    for shading in ("gouraud", "phong", "analytic"):
        paths = [render(shading, n) for n in ERROR_NS]
        output = subprocess.run([build / "bench/eggshade_image_error", truth] + paths, check=True,
                                capture_output=True, text=True).stdout
        for n, line in zip(ERROR_NS, output.strip().splitlines()):
            row = json.loads(line)
            row.update({"shading": shading, "subdivisions": n,
                        "image": Path(row["image"]).name})
            rows.append(row)
    return {"truth": f"phong, N = {TRUTH_N}", "rows": rows}


def viewer(build, out, quick):
    """Start-up of `eggshade view --frames 1 --screenshot` and idle CPU, under Xvfb."""
    eggshade = build / "eggshade"
    # The same window opened, cleared and read back by a bare GLFW program: the start-up floor.
    window_floor = build / "bench/eggshade_window_floor"
    if not shutil.which("xvfb-run"):
        return {"available": False, "why": "xvfb-run is not installed"}
    probe = subprocess.run([eggshade, "view", "--help"], capture_output=True, text=True)
    if probe.returncode != 0:
        return {"available": False, "why": (probe.stderr or probe.stdout).strip()[:300]}
    log("viewer start-up and idle CPU under Xvfb")
    script = out / "viewer-measure.sh"
    repeats = 3 if quick else 7
    # One Xvfb for all measurements; a private config directory so nothing of the user's is
    # read or written. Idle: CPU ticks of the viewer's process over 5 s with no input, after a
    # 2 s settling time.
    script.write_text(f"""#!/bin/sh
set -u
export XDG_CONFIG_HOME="$1/config" HOME="$1/home"
mkdir -p "$XDG_CONFIG_HOME" "$HOME"
viewer_run() {{
  s=$(date +%s.%N)
  "{eggshade}" view --frames 1 --screenshot "$1/shot.png" >/dev/null 2>"$1/view.err" || {{ echo "startup_failed $?"; cat "$1/view.err"; exit 0; }}
  echo "startup $s $(date +%s.%N)"
}}
floor_run() {{
  [ -x "{window_floor}" ] || return 0
  s=$(date +%s.%N)
  "{window_floor}" >/dev/null 2>&1 && echo "floor $s $(date +%s.%N)"
}}
# Alternately, the order swapped every round (ABBA), so neither always goes first.
for k in $(seq {repeats}); do
  if [ $((k % 2)) -eq 1 ]; then viewer_run "$1"; floor_run; else floor_run; viewer_run "$1"; fi
done
"{eggshade}" view >/dev/null 2>"$1/idle.err" &
pid=$!
sleep 2
kill -0 $pid 2>/dev/null || {{ echo "idle_failed"; cat "$1/idle.err"; exit 0; }}
a=$(awk '{{print $14 + $15}}' /proc/$pid/stat); ta=$(date +%s.%N)
sleep 5
b=$(awk '{{print $14 + $15}}' /proc/$pid/stat); tb=$(date +%s.%N)
kill $pid; wait $pid 2>/dev/null
echo "idle $a $b $ta $tb $(getconf CLK_TCK)"
""")
    with tempfile.TemporaryDirectory() as work:
        result = subprocess.run(["xvfb-run", "-a", "-s", f"-screen 0 {WIDTH}x{HEIGHT}x24 -nolisten tcp",
                                 "sh", script, work], capture_output=True, text=True, timeout=300)
        shot = Path(work) / "shot.png"
        if shot.exists():
            shutil.copy(shot, out / "viewer-screenshot.png")
    script.unlink()
    startups, floors, report = [], [], {"available": True}
    for line in result.stdout.splitlines():
        words = line.split()
        if words[0] == "startup":
            startups.append(float(words[2]) - float(words[1]))
        elif words[0] == "floor":
            floors.append(float(words[2]) - float(words[1]))
        elif words[0] == "idle":
            a, b, ta, tb, hz = map(float, words[1:])
            report["idle_cpu_percent"] = 100 * (b - a) / hz / (tb - ta)
        elif words[0].endswith("_failed"):
            report["failure"] = result.stdout.strip()[:500]
    if startups:
        report["startup_s_median"] = statistics.median(startups)
        report["startup_s_all"] = startups
    if floors:
        report["window_floor_s_median"] = statistics.median(floors)
        report["window_floor_s_all"] = floors
    return report


# The viewer's frame against the headless one (docs/performance.md). Each mode is timed as the
# issue that asked for it did: (wall time of K_LONG frames - wall time of K_SHORT frames) over
# the difference, so that start-up and exit cancel and every frame counts whole (no glFinish
# between phases, which --timings adds). `eggshade bench` is timed the same way, beside the
# viewer, in alternating rounds.
VIEWER_FRAME_MODES = [
    ("headless", ["bench"], {}),
    ("viewer", ["view"], {}),
    ("viewer, side by side", ["view", "--layout", "side"], {}),
    ("viewer, difference", ["view", "--layout", "diff"], {}),
    ("viewer, panel-only frames", ["view"], {"EGGSHADE_BENCH_PANEL_ONLY": "1"}),
    ("headless, 1 sample", ["bench", "--samples", "1"], {}),
    ("viewer, 1 sample", ["view", "--samples", "1"], {}),
    # The same viewer with every frame drawn whole and swapped (docs/viewer.md "The viewer's frame"):
    # what each frame cost before the window kept its pixels, and what a GPU's path does.
    ("viewer, whole frames", ["view"], {"EGGSHADE_PRESENT": "swap"}),
    ("viewer, panel-only, whole frames", ["view"], {"EGGSHADE_PRESENT": "swap", "EGGSHADE_BENCH_PANEL_ONLY": "1"}),
    # Progressive frames (docs/performance.md "Progressive frames"): an orbit, the camera a degree
    # further each frame, its frames interactive as in a drag (EGGSHADE_BENCH_INTERACTIVE=1), against
    # the same orbit drawn full every frame (--progressive off: what the refined frame costs). N = 1024's
    # full frames are slow: fewer of them.
    ("viewer, orbit, interactive", ["view"], {"EGGSHADE_BENCH_INTERACTIVE": "1"}),
    ("viewer, orbit, full frames", ["view", "--progressive", "off"], {"EGGSHADE_BENCH_INTERACTIVE": "1"}),
    ("viewer, N = 1024, orbit, interactive", ["view", "--subdivisions", "1024"], {"EGGSHADE_BENCH_INTERACTIVE": "1"}),
    ("viewer, N = 1024, orbit, full frames", ["view", "--subdivisions", "1024", "--progressive", "off"],
     {"EGGSHADE_BENCH_INTERACTIVE": "1"}, (3, 13)),
]


def viewer_frames_inside_xvfb(build, out_path, quick):
    """Runs under xvfb-run (see viewer_frames): times every mode of VIEWER_FRAME_MODES."""
    eggshade = build / "eggshade"
    short, long = (10, 50) if quick else (10, 110)
    rounds = 1 if quick else 5  # a shared machine moves single rounds by ±30 %: the median of 5
    env = dict(os.environ)
    work = Path(tempfile.mkdtemp())
    env.update({"XDG_CONFIG_HOME": str(work / "config"), "HOME": str(work / "home")})

    def wall(args, extra_env, frames):
        start = time.monotonic()
        subprocess.run([eggshade] + args + ["--frames", str(frames)], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env={**env, **extra_env})
        return time.monotonic() - start

    def frames(mode):  # a mode's own (short, long), or the default
        return mode[3] if len(mode) > 3 else (short, long)

    per_mode = {mode[0]: [] for mode in VIEWER_FRAME_MODES}
    for r in range(rounds):
        modes = VIEWER_FRAME_MODES if r % 2 == 0 else VIEWER_FRAME_MODES[::-1]
        for mode in modes:
            name, args, extra_env = mode[:3]
            k_short, k_long = frames(mode)
            log(f"viewer frame: {name}, round {r + 1}/{rounds}")
            a = wall(args, extra_env, k_short)
            b = wall(args, extra_env, k_long)
            per_mode[name].append(1000 * (b - a) / (k_long - k_short))
    result = {"frames": [short, long], "rounds": rounds, "modes": {}}
    for mode in VIEWER_FRAME_MODES:
        name, args = mode[:2]
        result["modes"][name] = {"command": "eggshade " + " ".join(args), "ms_median":
                                 statistics.median(per_mode[name]), "ms_rounds": per_mode[name],
                                 "frames": list(frames(mode)), "env": mode[2]}
    # The phases (view --timings: a glFinish after each, so their sum exceeds the frame above), and
    # the kinds of frames drawn (an orbit's interactive ones: at which qualities).
    result["phases"] = {}
    for mode in VIEWER_FRAME_MODES:
        name, args, extra_env = mode[:3]
        if args[0] != "view":
            continue
        path = work / "timings.json"
        subprocess.run([eggshade] + args + ["--frames", str(frames(mode)[1]), "--timings", str(path)], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env={**env, **extra_env})
        result["phases"][name] = json.loads(path.read_text())
    shutil.rmtree(work)
    Path(out_path).write_text(json.dumps(result))


def viewer_frames(build, out, quick):
    if not shutil.which("xvfb-run") or not (build / "bench/eggshade_window_floor").exists():
        return {"available": False, "why": "xvfb-run or the viewer is missing"}
    log("the viewer's frame under Xvfb next to the headless frame")
    with tempfile.TemporaryDirectory() as work:
        path = Path(work) / "viewer-frames.json"
        command = ["xvfb-run", "-a", "-s", f"-screen 0 {WIDTH}x{HEIGHT}x24 -nolisten tcp",
                   sys.executable, __file__, "--build", str(build), "--viewer-frames-into", str(path)]
        if quick:
            command.append("--quick")
        subprocess.run(command, check=True, timeout=1200)
        result = json.loads(path.read_text())
    result["available"] = True
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(ROOT / "build"), help="CMake build directory")
    parser.add_argument("--out", default=str(ROOT / "bench/results"), help="where results go")
    parser.add_argument("--quick", action="store_true", help="fewer frames and repetitions")
    parser.add_argument("--viewer-frames-into", help=argparse.SUPPRESS)  # run by viewer_frames
    parser.add_argument("--only-viewer-frames", action="store_true",
                        help="measure only the viewer's frame against the headless one")
    parser.add_argument("--only-image-error", action="store_true",
                        help="measure only the image error (renders: no timing, the machine's load does not matter)")
    args = parser.parse_args()
    build, out = Path(args.build).resolve(), Path(args.out).resolve()
    if args.viewer_frames_into:
        viewer_frames_inside_xvfb(build, args.viewer_frames_into, args.quick)
        return
    # One part measured again into the results of the last whole run, its own machine and date with it.
    for only, part, measure in [(args.only_viewer_frames, "viewer_frames", viewer_frames),
                                (args.only_image_error, "image_error", lambda b, o, q: image_error(b, o))]:
        if only:
            out.mkdir(parents=True, exist_ok=True)
            previous = json.loads((out / "results.json").read_text())
            previous[part] = measure(build, out, args.quick)
            previous[part]["machine"] = machine()
            (out / "results.json").write_text(json.dumps(previous, indent=1, default=str) + "\n")
            log(f"updated {out / 'results.json'}")
            return
    for tool in ("eggshade", "bench/eggshade_mesh_bench", "bench/eggshade_frame_bench",
                 "bench/eggshade_image_error"):
        if not (build / tool).exists():
            sys.exit(f"bench: {build / tool} is missing: build with -DEGGSHADE_BUILD_BENCH=ON first")
    out.mkdir(parents=True, exist_ok=True)
    started = time.monotonic()
    results = {"machine": machine(), "width": WIDTH, "height": HEIGHT, "quick": args.quick}
    results["mesh"] = mesh_benchmarks(build, out, args.quick)
    with tempfile.TemporaryDirectory() as work:
        variants = shader_variants(Path(work))
        results["frames"] = frame_benchmarks(build, QUICK_FRAMES if args.quick else FRAMES,
                                              QUICK_ROUNDS if args.quick else ROUNDS, variants)
    results["image_error"] = image_error(build, out)
    results["viewer"] = viewer(build, out, args.quick)
    results["viewer_frames"] = viewer_frames(build, out, args.quick)
    results["machine"]["renderer"] = results["frames"][0]["renderer"]
    results["machine"]["load_average_end"] = os.getloadavg()[0]
    results["run_seconds"] = time.monotonic() - started
    (out / "results.json").write_text(json.dumps(results, indent=1, default=str) + "\n")
    log(f"wrote {out / 'results.json'} in {results['run_seconds']:.0f} s")


if __name__ == "__main__":
    main()
