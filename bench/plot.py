#!/usr/bin/env python3
"""Turns bench/run.py's OUT/results.json into OUT/results.md (tables, ratios, the issue's
targets met or missed) and, with gnuplot, OUT/frame-time.png and OUT/image-error.png.

Usage: bench/plot.py [OUT] [--no-plots]      (OUT defaults to bench/results)
Standard library and gnuplot (Debian: gnuplot-nox) only.
"""

import argparse
import json
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MODES = ["gouraud", "phong", "legacy", "floor"]
LABELS = {"gouraud": "Gouraud", "phong": "Phong", "analytic": "Analytic", "legacy": "legacy (glLight + glBegin/glEnd)",
          "floor": "floor (constant colour)"}
ERROR_SHADINGS = ["gouraud", "phong", "analytic"]  # the image error's curves, those measured


def frame_table(frames):
    """{(mode, N): result} for the main modes; the variants separately."""
    return {(f["mode"], f["subdivisions"]): f for f in frames}


def fmt(x, digits=1):
    return "–" if x is None else f"{x:.{digits}f}"


def ratio(a, b):
    return None if a is None or b in (None, 0) else a / b


def markdown(r, out):
    m, lines = r["machine"], []
    add = lines.append
    add("# eggshade benchmarks\n")
    add(f"Machine: {m['cpu']}, {m['cores']} cores, {m['memory']}, Linux {m['kernel']}; "
        f"GL: {m['renderer']}; load average {m['load_average_start']:.2f} at the start and "
        f"{m['load_average_end']:.2f} at the end (the machine is shared: wall times move with "
        f"other load, the CPU columns much less); {m['date']}; the whole run took "
        f"{r['run_seconds'] / 60:.1f} min{' (--quick)' if r.get('quick') else ''}.\n")
    add("Reproduce: `make bench` (or `bench/run.py --build build --out bench/results && "
        "bench/plot.py bench/results`).\n")

    # --- Frames ------------------------------------------------------------------------------
    table = frame_table(r["frames"])
    ns = sorted({n for (_, n) in table})
    add(f"## Frame time at {r['width']}×{r['height']}, 4× MSAA, default scene\n")
    add("Wall time of a frame up to `glFinish` (`eggshade bench` for Gouraud and Phong, "
        "`eggshade_frame_bench` for the baselines): each N runs every mode in 2-3 rounds of K "
        "frames, in alternating order, and the table gives the median of the rounds' medians "
        "(\"frames\" counts all rounds). \"CPU\" is CPU time per frame over all threads, the "
        "rasteriser's included.\n")
    add("| N | triangles | frames | Gouraud ms | Phong ms | legacy ms | floor ms | "
        "Gouraud ÷ legacy | Phong ÷ legacy | Gouraud ÷ floor | Phong ÷ floor | "
        "CPU ms: Gouraud / Phong / legacy / floor |")
    add("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    for n in ns:
        ms = {mode: table.get((mode, n), {}).get("ms_median") for mode in MODES}
        cpu = {mode: table.get((mode, n), {}).get("cpu_ms_per_frame") for mode in MODES}
        tri = table.get(("phong", n), {}).get("triangles")
        add(f"| {n} | {tri} | {table[('phong', n)]['frames']} | {fmt(ms['gouraud'])} | "
            f"{fmt(ms['phong'])} | {fmt(ms['legacy'])} | {fmt(ms['floor'])} | "
            f"{fmt(ratio(ms['gouraud'], ms['legacy']), 2)} | {fmt(ratio(ms['phong'], ms['legacy']), 2)} | "
            f"{fmt(ratio(ms['gouraud'], ms['floor']), 2)} | {fmt(ratio(ms['phong'], ms['floor']), 2)} | "
            f"{' / '.join(fmt(cpu[mode], 0) for mode in MODES)} |")
    add("\nlegacy draws the report's 2N² triangles of the (N+1)² grid (the pole cells included) in "
        "one glBegin/glEnd per frame with precomputed points, depth test and no culling, as the "
        "report does; eggshade draws 2N(N−2) indexed triangles from buffers uploaded once, "
        "back faces culled. Both into the same 4× MSAA 1280×800 target.\n")

    variants = [f for f in r["frames"] if f["mode"] not in MODES + ["analytic"]]
    if variants:
        base = {mode: table.get((mode, 64), {}) for mode in MODES}
        add("### Where Phong's time goes at N = 64 (profiling variants, same run)\n")
        add("| program | ms | ÷ floor | CPU ms |")
        add("|---|---:|---:|---:|")
        rows = [("floor (constant colour)", base["floor"]), ("Phong, shipped", base["phong"])]
        rows += [(f"Phong variant: {v['mode']}", v) for v in variants]
        for name, v in rows:
            add(f"| {name} | {fmt(v.get('ms_median'))} | "
                f"{fmt(ratio(v.get('ms_median'), base['floor'].get('ms_median')), 2)} | "
                f"{fmt(v.get('cpu_ms_per_frame'), 1)} |")
        add("\nphong-unlit: Phong's vertex stage and interpolation, the normal renormalised, no "
            "lighting at all. phong-no-pow: the shipped equation (compiled for the scene's 2 lights, "
            "Blinn, all terms) with pow(N·H, shininess) replaced by N·H.\n")

    analytic = {n: table[("analytic", n)] for n in ns if ("analytic", n) in table}
    if analytic:
        add("### What the exact normal costs (Analytic, same run)\n")
        add("Analytic is Phong with the egg's own normal found per fragment from its position "
            "(docs/conventions.md): its frame against Phong's.\n")
        add("| N | Analytic ms | Phong ms | Analytic ÷ Phong | CPU ms: Analytic / Phong |")
        add("|---:|---:|---:|---:|---|")
        for n, a in analytic.items():
            p = table.get(("phong", n), {})
            add(f"| {n} | {fmt(a['ms_median'])} | {fmt(p.get('ms_median'))} | "
                f"{fmt(ratio(a['ms_median'], p.get('ms_median')), 2)} | "
                f"{fmt(a.get('cpu_ms_per_frame'), 0)} / {fmt(p.get('cpu_ms_per_frame'), 0)} |")
        add("")

    # --- Mesh ----------------------------------------------------------------------------------
    mesh = r["mesh"]
    add("## Mesh generation (Google Benchmark, medians)\n")
    add("`buildEggMesh(N, mesh)` reusing its storage, against `memset` and `memcpy` of the same "
        "bytes (vertices + indices). Wall time: from N = 512 the generation runs on every core "
        f"({min(8, r['machine'].get('cores') or 1)} here), so `memset` is given on one core and split "
        "over all of them.\n")
    add("| N | vertices | MB | generation ms | Mvertices/s | GB/s | memset ms | memset ms, all cores | memcpy ms | "
        "generation ÷ memset | generation ÷ memset on all cores | upload ms (N → N+2, generation + glBufferData + glFinish) |")
    add("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for key in sorted(mesh["MeshGeneration"], key=int):
        g = mesh["MeshGeneration"][key]
        s, c = mesh["Memset"].get(key, {}), mesh["Memcpy"].get(key, {})
        a = mesh.get("MemsetAllCores", {}).get(key, {})
        up = mesh.get("SubdivisionChange", {}).get(key, {})
        vertices = 2 + (int(key) - 2) * int(key)
        add(f"| {key} | {vertices} | {g['MB']:.1f} | {g['real_ms']:.3f} | "
            f"{g['vertices_per_second'] / 1e6:.0f} | {g['bytes_per_second'] / 1e9:.1f} | "
            f"{s.get('real_ms', 0):.3f} | {fmt(a.get('real_ms'), 3)} | {c.get('real_ms', 0):.3f} | "
            f"{fmt(ratio(g['real_ms'], s.get('real_ms')), 2)} | {fmt(ratio(g['real_ms'], a.get('real_ms')), 2)} | "
            f"{fmt(up.get('real_ms'), 2) if up else '–'} |")
    extra = {k: v for k, v in mesh.get("SubdivisionChange", {}).items() if k not in mesh["MeshGeneration"]}
    for key in sorted(extra, key=int):
        add(f"| {key} | | | | | | | | | | | {extra[key]['real_ms']:.2f} |")
    add("")

    # --- Image error ---------------------------------------------------------------------------
    err = r["image_error"]
    add(f"## Image error against a high-N ground truth ({err['truth']})\n")
    add("Inside the silhouette both images share (2 pixels along each outline left out: the "
        "coarse egg's polygonal outline is the same for both modes); mean of the per-pixel max "
        "channel difference in 8-bit steps, and the share of pixels off by more than 16.\n")
    if "machine" in err:
        add(f"Measured again on {err['machine']['date']} (`bench/run.py --only-image-error`: renders, "
            "whatever the machine's load), with Analytic: Phong with the egg's exact normal per fragment, "
            "so that Phong's error splits into the interpolated normals' (Phong − Analytic) and the flat "
            "facets' (Analytic).\n")
    by = {(row["shading"], row["subdivisions"]): row for row in err["rows"]}
    shadings = [s for s in ERROR_SHADINGS if any(row["shading"] == s for row in err["rows"])]
    add("| N | triangles | " + " | ".join(f"{LABELS[s]} mean | {LABELS[s]} > 16 | {LABELS[s]} max"
                                         for s in shadings) + " |")
    add("|---:|---:|" + "---:|---:|---:|" * len(shadings))
    for n in sorted({row["subdivisions"] for row in err["rows"]}):
        cells = [by[(s, n)] for s in shadings]
        add(f"| {n} | {2 * n * (n - 2)} | " + " | ".join(
            f"{c['mean']:.2f} | {100 * c['share_over_16']:.2f} % | {c['max']}" for c in cells) + " |")
    add("")

    # --- Viewer --------------------------------------------------------------------------------
    v = r["viewer"]
    add("## Viewer under Xvfb\n")
    if not v.get("available"):
        add(f"Not measured: `eggshade view` is not available ({v.get('why', '?')}).\n")
    else:
        if "startup_s_median" in v:
            add(f"- `eggshade view --frames 1 --screenshot`: median {v['startup_s_median']:.3f} s "
                f"over {len(v['startup_s_all'])} runs "
                f"({', '.join(f'{t:.2f}' for t in v['startup_s_all'])}).")
        if "window_floor_s_median" in v:
            add(f"- The start-up floor, `eggshade_window_floor` (a bare GLFW program opening the same "
                f"1280×800 GL 3.3 core window with one sample, clearing and reading it back, nothing "
                f"else), timed alternately with the viewer: median {v['window_floor_s_median']:.3f} s "
                f"({', '.join(f'{t:.2f}' for t in v['window_floor_s_all'])}).")
        if "idle_cpu_percent" in v:
            add(f"- Idle `eggshade view`, 5 s with no input: {v['idle_cpu_percent']:.2f} % of one core.")
        if "failure" in v:
            add(f"- Failed: `{v['failure']}`")
        add("")

    # --- Viewer frame --------------------------------------------------------------------------
    vf = r.get("viewer_frames", {})
    if vf.get("available"):
        short, long = vf["frames"]
        add("## The viewer's frame against the headless frame (1280×800, default scene)\n")
        add(f"Each mode: (wall time of `--frames {long}` − wall time of `--frames {short}`) ÷ {long - short}, "
            f"so that start-up and exit cancel; {vf['rounds']} round(s) in alternating order, the median of "
            "the rounds. `headless` is `eggshade bench` (4× MSAA target, up to glFinish); the viewer's "
            "modes are `eggshade view` under Xvfb (scene drawn 4× MSAA offscreen each frame, as in an orbit, "
            "resolved where it can have changed; the window keeps its pixels and only the changed "
            "rectangles get the scene and the panel again and are copied to the screen: "
            "docs/viewer.md \"The viewer's frame\"); panel-only frames are `view` with EGGSHADE_BENCH_PANEL_ONLY=1 (the scene "
            "drawn once and its image reused, the pointer moved between two of the panel's boxes each "
            "frame, so every frame draws a hover); \"whole frames\" are the same with EGGSHADE_PRESENT=swap "
            "(every frame drawn whole and swapped, as on a GPU and as before the window kept its pixels).\n")
        modes = vf["modes"]
        head = modes["headless"]["ms_median"]
        add("| mode | command | ms a frame | ÷ headless | rounds (ms) |")
        add("|---|---|---:|---:|---|")
        for name, m in modes.items():
            base = modes["headless, 1 sample"]["ms_median"] if "1 sample" in name else head
            command = " ".join([f"{k}={v}" for k, v in m.get("env", {}).items()] + [m["command"]])
            add(f"| {name} | `{command}` | {m['ms_median']:.1f} | {ratio(m['ms_median'], base):.2f} | "
                f"{', '.join(f'{x:.1f}' for x in m['ms_rounds'])} |")
        add("")
        add("Where the viewer's frame goes (`view --frames K --timings FILE`: medians in ms; a glFinish "
            "ends each phase, so the phases add up to more than the frame above):\n")
        phases = vf["phases"]
        names = []
        for t in phases.values():
            for ph in t["phases"]:
                if ph["name"] not in names:
                    names.append(ph["name"])
        add("| mode | " + " | ".join(names) + " | frame |")
        add("|---|" + "---:|" * (len(names) + 1))
        for mode, t in phases.items():
            by = {ph["name"]: ph["median_ms"] for ph in t["phases"]}
            add(f"| {mode} | " + " | ".join(f"{by.get(n, 0):.1f}" for n in names) +
                f" | {t['frame']['median_ms']:.1f} |")
        add("")
        progressive_section(add, vf)
    web_section(add, out)

    # --- Targets -------------------------------------------------------------------------------
    add("## Targets (issues 5 and 14)\n")
    add("| target | measured | |")
    add("|---|---|---|")
    for name, measured, ok in targets(r, table):
        add(f"| {name} | {measured} | {'met' if ok else ('–' if ok is None else '**missed**')} |")
    add("")
    return "\n".join(lines)


def progressive_section(add, vf):
    """The orbits' interactive frames against the same orbits drawn full (docs/performance.md)."""
    orbits = [(name, t) for name, t in vf["phases"].items() if "orbit" in name and "kinds" in t]
    if not orbits:
        return
    add("### Progressive frames: an orbit's frames\n")
    add("An orbit (EGGSHADE_BENCH_INTERACTIVE=1: the camera a degree further each frame, the frames "
        "interactive as in a drag) with progressive frames, and the same orbit with `--progressive off` "
        "(every frame full: what the refined frame after a drag costs). The ms are the table's above "
        "(no glFinish between phases); the qualities drawn are from the same run with `--timings`.\n")
    add("| mode | ms a frame | frames by kind (timed run) | interactive qualities |")
    add("|---|---:|---|---|")
    for name, t in orbits:
        kinds = ", ".join(f"{k} {v['frames']}" for k, v in t["kinds"].items() if v["frames"])
        qualities = "; ".join(f"{q}: {n}" for q, n in t["kinds"]["interactive"].get("qualities", {}).items())
        add(f"| {name} | {vf['modes'][name]['ms_median']:.1f} | {kinds} | {qualities or '– (all full)'} |")
    add("")


def web_section(add, out):
    """`make bench-web`'s page frames (bench/results/web-frames.json), when it has been run."""
    path = Path(out) / "web-frames.json"
    if not path.exists():
        return
    web = json.loads(path.read_text())
    add("## The page (`make bench-web`)\n")
    add(f"Headless Chromium on SwiftShader, {web.get('when', '')}; each row's frames timed up to their "
        "completion (a pixel read back). `eggshade bench` is the desktop's headless frame of the same "
        "size and scene on llvmpipe, in the same run.\n")
    add("| page | frames | ms median | ms p95 | by kind | `eggshade bench` ms |")
    add("|---|---|---:|---:|---|---:|")
    for row in web["rows"]:
        p = row["page"]
        kinds = ", ".join(f"{k} {v['frames']} ({v['ms_median']:.0f} ms)" for k, v in p.get("kinds", {}).items()
                          if v["frames"])
        bench = row.get("eggshade_bench", {}).get("ms_median")
        add(f"| `{row['query']}` | {row['frames']} | {p['ms_median']:.1f} | {p['ms_p95']:.1f} | {kinds} | "
            f"{'–' if bench is None else f'{bench:.1f}'} |")
    if "refined_ms" in web:
        add(f"\nAfter the orbit's last interactive frame the refined frame was drawn "
            f"{web['refined_ms']:.0f} ms after it (the release's next frame, and the frame itself).")
    add("")


def targets(r, table):
    def ms(mode, n):
        return table.get((mode, n), {}).get("ms_median")

    out = []
    q = ratio(ms("phong", 64), ms("floor", 64))
    out.append(("N = 64 Phong ≤ 1.15 × floor", f"{fmt(q, 2)} × ({fmt(ms('phong', 64))} vs {fmt(ms('floor', 64))} ms)",
                None if q is None else q <= 1.15))
    q = ratio(ms("phong", 1024), ms("legacy", 1024))
    f = ratio(ms("floor", 1024), ms("legacy", 1024))
    out.append(("N = 1024 Phong ≤ 0.4 × legacy",
                f"{fmt(q, 2)} × ({fmt(ms('phong', 1024), 0)} vs {fmt(ms('legacy', 1024), 0)} ms; "
                f"the floor itself is {fmt(f, 2)} × legacy)", None if q is None else q <= 0.4))
    g = r["mesh"]["MeshGeneration"].get("2048", r["mesh"]["MeshGeneration"].get(2048))
    s = r["mesh"]["Memset"].get("2048", r["mesh"]["Memset"].get(2048))
    a = r["mesh"].get("MemsetAllCores", {}).get("2048", r["mesh"].get("MemsetAllCores", {}).get(2048, {}))
    q = ratio(g["real_ms"], s["real_ms"])
    qa = ratio(g["real_ms"], a.get("real_ms"))
    out.append(("mesh generation at N = 2048 ≤ 2 × memset of the same bytes",
                f"{fmt(q, 2)} × ({g['real_ms']:.1f} vs {s['real_ms']:.1f} ms, wall); against memset split "
                f"over all cores, as the generation is: {fmt(qa, 2)} ×", q <= 2))
    change = r["mesh"].get("SubdivisionChange", {})
    worst = max((v["real_ms"] for k, v in change.items() if int(k) <= 256), default=None)
    out.append(("subdivision change at N ≤ 256: generation + upload ≤ 10 ms",
                f"{fmt(worst, 2)} ms at worst", None if worst is None else worst <= 10))
    v = r["viewer"]
    idle, start = v.get("idle_cpu_percent"), v.get("startup_s_median")
    out.append(("idle viewer < 1 % of one core", "not measured" if idle is None else f"{idle:.2f} %",
                None if idle is None else idle < 1))
    floor = v.get("window_floor_s_median")
    start_text = "not measured" if start is None else f"{start:.3f} s" + (
        "" if floor is None else f" (a bare window with the same MSAA: {floor:.3f} s)")
    out.append(("`view --frames 1 --screenshot` ≤ 0.5 s", start_text,
                None if start is None else start <= 0.5))
    vf = r.get("viewer_frames", {})
    if vf.get("available"):
        m = {name: mode["ms_median"] for name, mode in vf["modes"].items()}
        for name, text, a, b, limit in [
                ("viewer frame ≤ 1.25 × headless frame (4× MSAA)", "viewer ÷ headless", "viewer", "headless", 1.25),
                ("panel-only frame ≤ 0.3 × scene frame", "panel-only ÷ viewer", "viewer, panel-only frames",
                 "viewer", 0.3),
                ("side by side ≤ 1.2 × single view", "side ÷ single", "viewer, side by side", "viewer", 1.2),
                ("difference ≤ 1.2 × single view", "difference ÷ single", "viewer, difference", "viewer", 1.2),
                ("N = 20: an orbit's interactive frame ≤ its full frame", "interactive ÷ full",
                 "viewer, orbit, interactive", "viewer, orbit, full frames", 1.1)]:
            if a not in m or b not in m:
                continue
            q = ratio(m[a], m[b])
            out.append((name, f"{fmt(q, 2)} × ({m[a]:.1f} vs {m[b]:.1f} ms)", q <= limit))
        interactive = m.get("viewer, N = 1024, orbit, interactive")
        if interactive is not None:
            full = m.get("viewer, N = 1024, orbit, full frames")
            out.append(("N = 1024: an orbit's frame ≤ 33 ms (progressive frames)",
                        f"{interactive:.1f} ms (full frames: {fmt(full)} ms)", interactive <= 33))
    return out


def gnuplot(out, r):
    table = frame_table(r["frames"])
    data = out / "frame-time.dat"
    with data.open("w") as f:
        f.write("# N " + " ".join(MODES) + " (median ms)\n")
        for n in sorted({n for (_, n) in table}):
            f.write(f"{n} " + " ".join(fmt(table.get((m, n), {}).get("ms_median"), 3).replace("–", "NaN")
                                       for m in MODES) + "\n")
    errors = out / "image-error.dat"
    rows = r["image_error"]["rows"]
    by = {(row["shading"], row["subdivisions"]): row for row in rows}
    shadings = [s for s in ERROR_SHADINGS if any(row["shading"] == s for row in rows)]
    with errors.open("w") as f:
        f.write("# N " + " ".join(f"{s}_mean" for s in shadings) + " " +
                " ".join(f"{s}_share_over_16_percent" for s in shadings) + "\n")
        for n in sorted({row["subdivisions"] for row in rows}):
            cells = [by[(s, n)] for s in shadings]
            f.write(f"{n} " + " ".join(str(c["mean"]) for c in cells) + " " +
                    " ".join(str(100 * c["share_over_16"]) for c in cells) + "\n")
    points = {"gouraud": 7, "phong": 5, "analytic": 9}
    error_curves = ", \\\n     ".join(
        f"'{errors if k == 0 else ''}' using 1:{k + 2} with linespoints lw 2 pt {points[s]} title '{LABELS[s]}'"
        for k, s in enumerate(shadings))
    machine = f"{r['machine']['renderer']}, {r['machine']['cores']} cores".replace('"', "'")
    script = f"""
set terminal pngcairo size 900,560 enhanced font 'Sans,11'
set grid
set key top left
set logscale xy
set xlabel 'subdivisions N (2N(N-2) triangles)'
set output '{out / "frame-time.png"}'
set title 'Frame time at {r["width"]}x{r["height"]}, 4x MSAA ({machine})'
set ylabel 'median frame time (ms)'
set xtics (16, 64, 256, 1024, 2048)
set xrange [12:2800]
plot '{data}' using 1:2 with linespoints lw 2 pt 7 title 'Gouraud', \\
     '' using 1:3 with linespoints lw 2 pt 5 title 'Phong', \\
     '' using 1:4 with linespoints lw 2 pt 9 title 'legacy: glLight + glBegin/glEnd', \\
     '' using 1:5 with linespoints lw 2 pt 13 dt 2 title 'floor: constant colour'
set output '{out / "image-error.png"}'
set title 'Image error against Phong at N = 2048 (inside the silhouette)'
set ylabel 'mean error (8-bit steps)'
set key top right
set xtics (8, 16, 32, 64, 128, 256, 512)
set xrange [6:700]
plot {error_curves}
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", nargs="?", default=str(ROOT / "bench/results"))
    parser.add_argument("--no-plots", action="store_true", help="the markdown only")
    args = parser.parse_args()
    out = Path(args.out).resolve()
    r = json.loads((out / "results.json").read_text())
    text = markdown(r, out)
    (out / "results.md").write_text(text)
    print(text)
    if not args.no_plots:
        if not shutil.which("gnuplot"):
            sys.exit("bench/plot.py: gnuplot is missing (Debian: gnuplot-nox; `make bench` installs it), "
                     "or pass --no-plots")
        gnuplot(out, r)
        print(f"plots: {out / 'frame-time.png'}, {out / 'image-error.png'}")


if __name__ == "__main__":
    main()
