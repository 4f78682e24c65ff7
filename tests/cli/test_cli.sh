#!/bin/bash
# CLI test: every subcommand as a user or a script calls it, the exit codes and one-line errors
# of docs/command-line.md, and atomic output (no file left behind by a failed run, none damaged).
# Usage: test_cli.sh PATH/TO/eggshade
source "$(dirname "$0")/cli_helpers.sh"
# terminal_safe FILE: what eggshade may print to a terminal (tests/support/terminal_safe.py).
support=$(cd "$(dirname "$0")/../support" && pwd)
terminal_safe() { python3 "$support/terminal_safe.py" "$1"; }
# expect_one_error_line NAME PATTERN: stderr is exactly one line, "eggshade: error: ", matching
# PATTERN, and safe to show on a terminal.
expect_one_error_line() {
  local name=$1 pattern=$2
  local lines; lines=$(printf '%s' "$err" | grep -c '')
  if [[ $lines == 1 && $err == "eggshade: error: "* && $err =~ $pattern ]] && terminal_safe "$work/err" 2>/dev/null; then pass
  else fail "$name: stderr should be one terminal-safe 'eggshade: error:' line matching /$pattern/, got: ${err:0:400}"; fi
}
# expect_first_error_line NAME PATTERN: the first line of stderr is the error matching PATTERN;
# what follows it (which program it was compiled for, a compiler log) is terminal-safe too.
expect_first_error_line() {
  local name=$1 pattern=$2 first; first=$(head -n 1 "$work/err")
  if [[ $first == "eggshade: error: "* && $first =~ $pattern ]] &&
    python3 -c 'import sys; t = open(sys.argv[1], "rb").read().decode(); assert all(c == "\n" or ord(c) >= 32 and not 127 <= ord(c) <= 159 for c in t)' "$work/err" 2>/dev/null
  then pass; else fail "$name: first stderr line should match /$pattern/, got: ${err:0:400}"; fi
}
# expect_one_error_line_containing NAME TEXT: as above, with TEXT as a literal part of the line.
expect_one_error_line_containing() {
  local name=$1 text=$2
  local lines; lines=$(printf '%s' "$err" | grep -c '')
  if [[ $lines == 1 && $err == "eggshade: error: "* && $err == *"$text"* ]] && terminal_safe "$work/err" 2>/dev/null; then pass
  else fail "$name: stderr should be one terminal-safe 'eggshade: error:' line containing '$text', got: ${err:0:400}"; fi
}
expect_no_leftovers() {  # no output file and no temporary file in DIR
  local name=$1 dir=$2 file=$3
  if [[ ! -e $file ]] && [[ -z $(ls -A "$dir" | grep -F '.tmp-') ]]; then pass
  else fail "$name: output or temporary file left behind: $(ls -A "$dir")"; fi
}

# --- help and version
expect_exit "--version" 0 "$EGGSHADE" --version
# "eggshade 0.1.0 (commit 27ed164d4a8b, 2026-12-15)" from a clone, "eggshade 0.1.0" otherwise
[[ $out =~ ^eggshade\ [0-9]+\.[0-9]+\.[0-9]+(\ \(commit\ [0-9a-f]{12},\ [0-9]{4}-[0-9]{2}-[0-9]{2}\))?$ ]] &&
  pass || fail "--version printed: $out"
expect_exit "--help" 0 "$EGGSHADE" --help
for word in render bench mesh scene view "left drag" "Exit status"; do
  [[ $out == *"$word"* ]] && pass || fail "--help lacks '$word'"
done
for sub in view render bench probe slice mesh scene; do
  expect_exit "$sub --help" 0 "$EGGSHADE" "$sub" --help
  [[ $out == *"$sub"* ]] && pass || fail "$sub --help does not describe $sub"
done
expect_exit "render --help lists common options" 0 "$EGGSHADE" render --help
for opt in --scene --width --height --shading --specular --subdivisions --samples --shaders --terms --output \
  --layout --left --right --diff-gain; do
  [[ $out == *"$opt"* ]] && pass || fail "render --help lacks $opt"
done

# --help fits 80 columns: the program's and every subcommand's (docs/command-line.md), counted
# in characters (Python's len of the decoded text), not bytes; but the example scenes' line,
# whose folder's path is as long as it is.
for sub in "" view render bench probe slice mesh scene; do
  expect_exit "${sub:-eggshade} --help" 0 "$EGGSHADE" $sub --help
  wide=$(printf '%s\n' "$out" | python3 -c 'import sys
for line in sys.stdin.read().splitlines():
    if len(line) > 80 and not line.startswith("Example scenes: "): print(len(line), line)')
  [[ -z $wide ]] && pass || fail "${sub:-eggshade} --help has lines over 80 columns: $wide"
done

# "Did you mean": a misspelled option or subcommand names the closest one, when one is close.
expect_exit "--shade" 2 "$EGGSHADE" --shade phong
expect_one_error_line "--shade" 'not expected: --shade; did you mean --shading\? \(see eggshade --help\)'
expect_exit "render --widht" 2 "$EGGSHADE" render --widht 64 -o "$work/x.png"
expect_one_error_line "render --widht" 'did you mean --width\? \(see eggshade render --help\)'
expect_exit "--frobnicate" 2 "$EGGSHADE" --frobnicate
expect_one_error_line "--frobnicate" 'not expected: --frobnicate \(see eggshade --help\)'
expect_exit "rendr" 2 "$EGGSHADE" rendr --output "$work/x.png"
expect_one_error_line "rendr" '^eggshade: error: rendr: no such subcommand or scene file; did you mean render\?'
expect_exit "veiw" 2 "$EGGSHADE" veiw
expect_one_error_line "veiw" 'veiw: no such subcommand or scene file; did you mean view\?'
expect_exit "compile" 2 "$EGGSHADE" compile
expect_one_error_line "compile" 'compile: no such subcommand or scene file \(subcommands: view \| render'
[[ ! -e $work/x.png ]] && pass || fail "a usage error wrote x.png"

# eggshade FILE.json is eggshade --scene FILE.json: a bad one with --frames (scripted) is exit 1
# and the scene's one line; both a file and --scene is a usage error.
printf '{"lights":[{"attenuation":{"linear":-1}}]}\n' >"$work/bad.json"
expect_exit "FILE.json --frames, bad" 1 "$EGGSHADE" "$work/bad.json" --frames 1
expect_one_error_line "FILE.json --frames, bad" "bad.json: lights\[0\]\.attenuation\.linear"
expect_exit "missing FILE.json --frames" 1 "$EGGSHADE" "$work/missing.json" --frames 1
expect_one_error_line "missing FILE.json --frames" "missing.json"
expect_exit "view --scene bad --frames" 1 "$EGGSHADE" view --scene "$work/bad.json" --frames 1
expect_one_error_line "view --scene bad --frames" "bad.json: lights\[0\]\.attenuation\.linear"
expect_exit "FILE.json and --scene" 2 "$EGGSHADE" "$work/bad.json" --scene "$work/bad.json"
expect_one_error_line "FILE.json and --scene" "give the scene once"

# --- scene: the defaults, which load back
expect_exit "scene" 0 "$EGGSHADE" scene
printf '%s\n' "$out" >"$work/default.json"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["format"]=="eggshade-scene" and len(d["lights"])==2 and d["material"]["shininess"]==20' "$work/default.json" \
  && pass || fail "scene output is not the default scene JSON"

# --- render
expect_exit "render default" 0 "$EGGSHADE" render --output "$work/default.png"
[[ $(identify -format '%w %h %z' "$work/default.png") == "1280 800 8" ]] && pass || fail "render: not a 1280x800 8-bit PNG"
expect_exit "render with options" 0 "$EGGSHADE" render --scene "$work/default.json" --width 320 --height 200 \
  --shading gouraud --specular phong --subdivisions 16 --samples 1 --output "$work/small.png"
[[ $(identify -format '%w %h' "$work/small.png") == "320 200" ]] && pass || fail "render: --width/--height not honoured"
expect_exit "render flat msaa" 0 "$EGGSHADE" render --width 64 --height 48 --shading flat --samples 4 -o "$work/flat.png"
# Command-line options override the scene file: the same scene with two shadings differs.
expect_exit "render phong" 0 "$EGGSHADE" render --scene "$work/default.json" --width 320 --height 200 --subdivisions 16 --samples 1 --output "$work/small-phong.png"
[[ $(compare -metric AE "$work/small.png" "$work/small-phong.png" null: 2>&1) -gt 100 ]] && pass \
  || fail "render: --shading on the command line did not override the scene"
expect_exit "render stdout is empty" 0 "$EGGSHADE" render --width 8 --height 8 -o "$work/tiny.png"
[[ -z $out && -z $err ]] && pass || fail "render printed something: $out $err"

# --- mesh: N = 8 has 2 + 6·8 = 50 vertices and 2·8·6 = 96 triangles
expect_exit "mesh" 0 "$EGGSHADE" mesh --subdivisions 8 --output "$work/egg.obj"
[[ $(grep -c '^v ' "$work/egg.obj") == 50 && $(grep -c '^vn ' "$work/egg.obj") == 50 && $(grep -c '^f ' "$work/egg.obj") == 96 ]] \
  && pass || fail "mesh: wrong counts in OBJ"
grep -qE '^f [0-9]+//[0-9]+ [0-9]+//[0-9]+ [0-9]+//[0-9]+$' "$work/egg.obj" && pass || fail "mesh: faces not in a//a form"
expect_exit "mesh default N" 0 "$EGGSHADE" mesh -o "$work/egg20.obj"
[[ $(grep -c '^f ' "$work/egg20.obj") == $((2 * 20 * 18)) ]] && pass || fail "mesh: default subdivisions not 20 (the scene's default)"

# --- bench: one JSON object with the contract's keys
expect_exit "bench" 0 "$EGGSHADE" bench --frames 5 --width 160 --height 100 --shading gouraud --subdivisions 32
python3 - "$out" <<'PY' && pass || fail "bench output: $out"
import json, sys
d = json.loads(sys.argv[1])
assert list(d) == ["frames","width","height","subdivisions","shading","triangles","ms_median","ms_p95","renderer"], list(d)
assert d["frames"] == 5 and d["width"] == 160 and d["height"] == 100 and d["subdivisions"] == 32
assert d["shading"] == "gouraud" and d["triangles"] == 2 * 32 * 30
assert 0 < d["ms_median"] <= d["ms_p95"] and d["renderer"]
PY

# --- probe: the JSON breakdown of the pixel that render makes with the same options
probe_opts=(--width 320 --height 200 --samples 1 --subdivisions 32)
expect_exit "render for probe" 0 "$EGGSHADE" render "${probe_opts[@]}" -o "$work/probe.png"
for xy in "160 100" "150 80" "175 120"; do
  set -- $xy
  expect_exit "probe $xy" 0 "$EGGSHADE" probe "${probe_opts[@]}" --x "$1" --y "$2"
  rendered=$(convert "$work/probe.png" -format "%[fx:int(255*p{$1,$2}.r)],%[fx:int(255*p{$1,$2}.g)],%[fx:int(255*p{$1,$2}.b)]" info:)
  python3 - "$out" "$rendered" <<'PY' && pass || fail "probe $xy: $out vs rendered $rendered"
import json, sys
d = json.loads(sys.argv[1])
rendered = [int(v) for v in sys.argv[2].split(",")]
assert d["hit"] is True and len(d["lights"]) == 2
for key in ["u", "v", "position", "normal", "total", "pixel"]:
    assert key in d, key
for l in d["lights"]:
    for key in ["index", "distance", "attenuation", "n_dot_l", "ambient", "diffuse", "specular"]:
        assert key in l, key
assert all(abs(a - b) <= 1 for a, b in zip(d["pixel"], rendered)), (d["pixel"], rendered)
# In Phong mode the breakdown explains the pixel within one 8-bit step.
assert all(abs(min(1, max(0, t)) * 255 - p) <= 1 for t, p in zip(d["total"], d["pixel"])), (d["total"], d["pixel"])
PY
done
expect_exit "probe background" 0 "$EGGSHADE" probe "${probe_opts[@]}" --x 2 --y 2
python3 -c 'import json,sys; d=json.loads(sys.argv[1]); assert d["hit"] is False and len(d["pixel"])==3' "$out" \
  && pass || fail "probe background: $out"
expect_exit "probe outside the image" 2 "$EGGSHADE" probe "${probe_opts[@]}" --x 320 --y 10
expect_one_error_line "probe outside the image" 'x 0-319'
expect_exit "render --terms specular" 0 "$EGGSHADE" render "${probe_opts[@]}" --terms specular -o "$work/spec.png"
[[ $(compare -metric AE "$work/spec.png" "$work/probe.png" null: 2>&1) -gt 1000 ]] && pass || fail "--terms specular changed nothing"
expect_exit "--terms bogus" 2 "$EGGSHADE" render --terms bogus -o "$work/x.png"

# --- every accepted value gives finite numbers (docs/robustness.md): a light touching the
# bottom pole with only a 1e-12 quadratic term made the GPU's floats overflow (inf * 0 = NaN,
# pixel 31 where 255 was expected); and colours and distances at the ranges' ends.
cat >"$work/pole.json" <<'JSON'
{"shading": "gouraud", "egg": {"subdivisions": 16}, "camera": {"elevation": -60, "distance": 25},
 "lights": [{"elevation": -90, "azimuth": 0, "distance": 5, "ambient": [0.1, 0.1, 0.1], "diffuse": [1, 0.5, 0.2],
             "attenuation": {"constant": 0, "linear": 0, "quadratic": 1e-12}}]}
JSON
cat >"$work/edges.json" <<'JSON'
{"material": {"diffuse": [1e6, 1e-6, 0], "specular": [1e6, 1e6, 1e6], "emission": [0, 0, 0.25], "shininess": 128},
 "ambient": [0, 0, 0],
 "lights": [{"distance": 1e6, "azimuth": 20, "ambient": [0, 0, 0], "diffuse": [1e6, 1e6, 0],
             "attenuation": {"constant": 0, "linear": 0, "quadratic": 1e-12}},
            {"distance": 1e-300, "ambient": [1e6, 0, 0], "attenuation": {"constant": 1e6, "linear": 1e6, "quadratic": 1e6}}]}
JSON
for spec in "pole.json gouraud 32 40" "pole.json gouraud 32 44" "pole.json phong 32 44" "edges.json phong 32 32" "edges.json gouraud 30 36"; do
  set -- $spec
  expect_exit "finite: $spec" 0 "$EGGSHADE" probe --scene "$work/$1" --shading "$2" --width 64 --height 64 --samples 1 --x "$3" --y "$4"
  python3 - "$out" <<'PY' && pass || fail "finite: $spec: $out"
import json, math, sys
d = json.loads(sys.argv[1], parse_constant=lambda c: float("nan"))
def numbers(v):
    if isinstance(v, dict): return [x for w in v.values() for x in numbers(w)]
    if isinstance(v, list): return [x for w in v for x in numbers(w)]
    return [v] if isinstance(v, (int, float)) and not isinstance(v, bool) else []
assert "null" not in sys.argv[1] and all(math.isfinite(x) for x in numbers(d)), "a non-finite number"
assert d["hit"] is True
# what the mode writes (Gouraud: the interpolated vertex colours) is what was drawn
assert all(abs(p - e) <= 1 for p, e in zip(d["pixel"], d["expected_pixel"])), (d["pixel"], d["expected_pixel"])
PY
done
# --- the comparison: layouts, sides, the difference's gain; probe on a side takes its shading
cmp_opts=(--width 320 --height 200 --samples 1)
expect_exit "render --layout side" 0 "$EGGSHADE" render "${cmp_opts[@]}" --layout side -o "$work/side.png"
expect_exit "render single gouraud half" 0 "$EGGSHADE" render --width 160 --height 200 --samples 1 --shading gouraud -o "$work/half-g.png"
expect_exit "render single phong half" 0 "$EGGSHADE" render --width 160 --height 200 --samples 1 --shading phong -o "$work/half-p.png"
convert "$work/half-g.png" "$work/half-p.png" +append "$work/halves.png"
[[ $(compare -metric AE -fuzz 0.5% "$work/side.png" "$work/halves.png" null: 2>&1) == 0 ]] && pass \
  || fail "render --layout side is not the two halves' single renders side by side"
# A side with its own specular model (docs/command-line.md): phong/blinn beside phong/phong is the
# single renders with --specular blinn and --specular phong side by side; probe names its vector.
expect_exit "render --left phong/blinn --right phong/phong" 0 "$EGGSHADE" render "${cmp_opts[@]}" --layout side --left phong/blinn --right phong/phong -o "$work/side-specular.png"
expect_exit "render single blinn half" 0 "$EGGSHADE" render --width 160 --height 200 --samples 1 --specular blinn -o "$work/half-b.png"
expect_exit "render single phong-specular half" 0 "$EGGSHADE" render --width 160 --height 200 --samples 1 --specular phong -o "$work/half-r.png"
convert "$work/half-b.png" "$work/half-r.png" +append "$work/halves-specular.png"
[[ $(compare -metric AE -fuzz 0.5% "$work/side-specular.png" "$work/halves-specular.png" null: 2>&1) == 0 ]] && pass \
  || fail "render --left phong/blinn --right phong/phong is not the single renders of the two specular models"
[[ $(compare -metric AE "$work/half-b.png" "$work/half-r.png" null: 2>&1) -gt 100 ]] && pass || fail "the two specular models drew the same egg"
out=$("$EGGSHADE" probe "${cmp_opts[@]}" --layout side --left phong/blinn --right phong/phong --x 250 --y 100)
python3 -c 'import json,sys; d=json.loads(sys.argv[1]); assert d["hit"] and "r_dot_v" in d["lights"][0], d' "$out" \
  && pass || fail "probe on the phong/phong side does not explain Phong's R.V: $out"
expect_exit "--right phong/gouraud" 2 "$EGGSHADE" render --right phong/gouraud -o "$work/x.png"
expect_one_error_line "--right phong/gouraud" 'optionally followed by /blinn or /phong'
expect_exit "render --layout wipe --left flat --right reference" 0 "$EGGSHADE" render "${cmp_opts[@]}" --layout wipe --left flat --right reference -o "$work/wipe.png"
expect_exit "render --layout diff --diff-gain 32" 0 "$EGGSHADE" render "${cmp_opts[@]}" --layout diff --diff-gain 32 -o "$work/diff.png"
[[ $(compare -metric AE "$work/diff.png" "$work/side.png" null: 2>&1) -gt 1000 ]] && pass || fail "--layout diff drew no heat map"
expect_exit "--layout bogus" 2 "$EGGSHADE" render --layout split -o "$work/x.png"
expect_one_error_line "--layout bogus" 'layout'
expect_exit "--left bogus" 2 "$EGGSHADE" render --left toon -o "$work/x.png"
expect_one_error_line "--left bogus" 'left: must be one of gouraud, phong, flat, analytic, reference, custom, optionally'
expect_exit "--diff-gain 33" 2 "$EGGSHADE" render --diff-gain 33 -o "$work/x.png"
expect_one_error_line "--diff-gain 33" 'integer 1-32'
expect_exit "--diff-gain 0" 2 "$EGGSHADE" render --diff-gain 0 -o "$work/x.png"
for side in "60 100 gouraud" "250 100 phong"; do
  set -- $side
  expect_exit "probe --layout side at $1 $2" 0 "$EGGSHADE" probe "${cmp_opts[@]}" --layout side --x "$1" --y "$2"
  python3 -c 'import json,sys; d=json.loads(sys.argv[1]); assert d["hit"] is True and d["shading"]==sys.argv[2], d' "$out" "$3" \
    && pass || fail "probe on the side-by-side image at $1 $2: want $3, got $out"
done
# The lessons' count as the program says it (src/app/state/lessons.cpp's table), never written here.
lessons=$("$EGGSHADE" view --help | sed -n 's/.*--lesson K .*(1-\([0-9]*\)).*/\1/p')
[[ $lessons =~ ^[0-9]+$ ]] && pass || fail "view --help states no lesson range"
expect_exit "view --lesson $((lessons + 1))" 2 "$EGGSHADE" view --lesson $((lessons + 1))
expect_one_error_line "view --lesson $((lessons + 1))" "integer 1-$lessons"
expect_exit "view --lang de" 2 "$EGGSHADE" view --lang de
expect_one_error_line "view --lang de" 'lang'

# --- --shaders DIR: the same files from disk give the same image; a broken one fails with the log
SHADERS=$(cd "$(dirname "$0")/../../shaders" && pwd)
cp -r "$SHADERS" "$work/shaders"
expect_exit "render --shaders" 0 "$EGGSHADE" render "${probe_opts[@]}" --shaders "$work/shaders" -o "$work/disk.png"
cmp -s "$work/disk.png" "$work/probe.png" && pass || fail "--shaders with unchanged files rendered a different image"
printf 'this is not GLSL;\n' >>"$work/shaders/lighting.glsl"
expect_exit "render --shaders broken" 1 "$EGGSHADE" render "${probe_opts[@]}" --shaders "$work/shaders" -o "$work/broken.png"
[[ $(printf '%s' "$err" | grep -v '^eggshade: GL debug' | head -n 1) =~ ^eggshade:\ error:\ .*shaders/gouraud.vert:\ GLSL\ compile\ error ]] && pass \
  || fail "broken shader: first line should name the file: $err"
[[ $err == *"lighting.glsl"* && $(printf '%s' "$err" | grep -c '') -ge 2 ]] && pass || fail "broken shader: no compiler log: $err"
[[ ! -e $work/broken.png ]] && pass || fail "broken shader: output written"

# --shaders DIR reads only the files programs use, each bounded (docs/robustness.md).
cp -r "$SHADERS" "$work/bounded"
truncate -s 300M "$work/bounded/video.mp4"        # unrelated, large (sparse: no disk used)
printf 'swap' >"$work/bounded/.phong.frag.swp" && chmod 000 "$work/bounded/.phong.frag.swp"
mkfifo "$work/bounded/notes.glsl"                 # a FIFO that nobody writes
if strace -o /dev/null -e trace=none true 2>/dev/null; then
  # (LeakSanitizer cannot run under ptrace: off for this run of a sanitizer build.)
  expect_exit "--shaders with unrelated files" 0 env ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
    strace -f -e trace=open,openat -o "$work/opens.txt" \
    "$EGGSHADE" render "${probe_opts[@]}" --shaders "$work/bounded" -o "$work/bounded.png"
  cmp -s "$work/bounded.png" "$work/probe.png" && pass || fail "--shaders with unrelated files: another image"
  ! grep -q 'video.mp4\|phong.frag.swp\|notes.glsl' "$work/opens.txt" && pass \
    || fail "--shaders opened files no program uses: $(grep -o '"[^"]*\(video.mp4\|swp\|notes.glsl\)"' "$work/opens.txt" | sort -u)"
else
  echo "SKIP: --shaders reads only what it needs: strace cannot trace here (ptrace not permitted)"
fi
rm -f "$work/bounded/video.mp4" "$work/bounded/.phong.frag.swp" "$work/bounded/notes.glsl"
cp "$SHADERS/lighting.glsl" "$work/bounded/lighting.glsl" && head -c 300000 /dev/zero | tr '\0' '/' >>"$work/bounded/lighting.glsl"
expect_exit "--shaders file over 256 KiB" 1 "$EGGSHADE" render "${probe_opts[@]}" --shaders "$work/bounded" -o "$work/x.png"
expect_one_error_line "--shaders file over 256 KiB" 'lighting\.glsl: cannot read shader file: is larger than 256 KiB'
{ cat "$SHADERS/lighting.glsl"; printf 'float hidden;\0 vec3 garbage(\n'; } >"$work/bounded/lighting.glsl"
expect_exit "--shaders NUL byte" 1 "$EGGSHADE" render "${probe_opts[@]}" --shaders "$work/bounded" -o "$work/x.png"
expect_one_error_line "--shaders NUL byte" "lighting\.glsl:$(($(grep -c '' "$SHADERS/lighting.glsl") + 1)): contains a NUL byte"
# Tiny files, each including the next three times: 81 inclusions, more than the bound of 64
# (unbounded, such a fan-out grows as a power of its width: 36 s and 5 GB for three files).
{ cat "$SHADERS/lighting.glsl"; printf '#include "a.glsl"\n'; } >"$work/bounded/lighting.glsl"
printf '#include "b.glsl"\n#include "b.glsl"\n#include "b.glsl"\n' >"$work/bounded/a.glsl"
printf '#include "c.glsl"\n#include "c.glsl"\n#include "c.glsl"\n' >"$work/bounded/b.glsl"
printf '#include "d.glsl"\n#include "d.glsl"\n#include "d.glsl"\n' >"$work/bounded/c.glsl"
printf '#include "e.glsl"\n#include "e.glsl"\n#include "e.glsl"\n' >"$work/bounded/d.glsl"
printf '// e\n' >"$work/bounded/e.glsl"
expect_exit "--shaders include fan-out" 1 timeout 60 "$EGGSHADE" render "${probe_opts[@]}" --shaders "$work/bounded" -o "$work/x.png"
# Every error is one line with its reason, the program it was compiled for on that line too.
expect_one_error_line "--shaders include fan-out" 'more than 64 #includes in one shader \(compiled for '
printf '#include "a.glsl"\n' >"$work/bounded/c.glsl"
expect_exit "--shaders include cycle" 1 timeout 60 "$EGGSHADE" render "${probe_opts[@]}" --shaders "$work/bounded" -o "$work/x.png"
expect_one_error_line "--shaders include cycle" '#include cycle \(gouraud\.vert -> lighting\.glsl -> a\.glsl -> b\.glsl -> c\.glsl -> a\.glsl\) \(compiled for'
# A missing file (included, or one a program needs): one line, with errno's text.
{ cat "$SHADERS/lighting.glsl"; printf '#include "missing.glsl"\n'; } >"$work/bounded/lighting.glsl"
expect_exit "--shaders missing include" 1 "$EGGSHADE" render "${probe_opts[@]}" --shaders "$work/bounded" -o "$work/x.png"
expect_one_error_line "--shaders missing include" 'missing\.glsl: cannot read shader file: No such file or directory \(compiled for'
cp "$SHADERS/lighting.glsl" "$work/bounded/lighting.glsl"
mv "$work/bounded/phong.frag" "$work/bounded/phong.frag.away"
expect_exit "--shaders missing program file" 1 "$EGGSHADE" render "${probe_opts[@]}" --shaders "$work/bounded" -o "$work/x.png"
expect_one_error_line "--shaders missing program file" 'phong\.frag: cannot read shader file: No such file or directory \(compiled for phong\.frag program'
mv "$work/bounded/phong.frag.away" "$work/bounded/phong.frag"
{ cat "$SHADERS/lighting.glsl"; printf '#include "../../etc/passwd"\n'; } >"$work/bounded/lighting.glsl"
expect_exit "--shaders include outside DIR" 1 "$EGGSHADE" render "${probe_opts[@]}" --shaders "$work/bounded" -o "$work/x.png"
expect_one_error_line "--shaders include outside DIR" 'must name a file in the shader directory'
cp "$SHADERS/lighting.glsl" "$work/bounded/lighting.glsl"
ln -s phong.frag "$work/bounded/phong-frag.png"  # output names end in .png: through a link
expect_exit "--output over a --shaders file" 1 "$EGGSHADE" render "${probe_opts[@]}" --shaders "$work/bounded" -o "$work/bounded/./phong-frag.png"
expect_one_error_line "--output over a --shaders file" 'is the shader file .*phong\.frag that --shaders reads'
cmp -s "$work/bounded/phong.frag" "$SHADERS/phong.frag" && pass || fail "--output over a --shaders file changed it"
expect_no_leftovers "--shaders bounds" "$work" "$work/x.png"

# A GL error fails the command in every run, not only under EGGSHADE_GL_DEBUG (docs/robustness.md,
# "Robustness rules"): u_globalAmbient declared a float makes the renderer's glUniform3fv fail.
cp -r "$SHADERS" "$work/glerror-shaders"
sed -i 's/^uniform vec3 u_globalAmbient;/uniform float u_globalAmbient;/' "$work/glerror-shaders/lighting.glsl"
grep -q 'uniform float u_globalAmbient;' "$work/glerror-shaders/lighting.glsl" || fail "the GL-error shader edit did not apply"
for sub in render probe slice bench; do
  case $sub in
    render) args=(-o "$work/glerror.png") ;;
    probe) args=(--x 160 --y 100) ;;
    slice) args=(--from 0,100 --to 319,100) ;;
    bench) args=(--frames 2) ;;
  esac
  expect_exit "GL error in $sub without EGGSHADE_GL_DEBUG" 1 env -u EGGSHADE_GL_DEBUG "$EGGSHADE" "$sub" "${probe_opts[@]}" \
    --shaders "$work/glerror-shaders" "${args[@]}"
  expect_one_error_line "GL error in $sub without EGGSHADE_GL_DEBUG" '^eggshade: error: GL error: .*u_globalAmbient'
  [[ -z $out ]] && pass || fail "GL error in $sub: printed $out"
done
[[ ! -e $work/glerror.png ]] && pass || fail "GL error in render: the image was written"

# --- usage errors: exit 2, one line
expect_exit "unknown flag" 2 "$EGGSHADE" render --bogus -o "$work/x.png"
expect_one_error_line "unknown flag" 'bogus'
expect_exit "unknown subcommand" 2 "$EGGSHADE" paint
expect_one_error_line "unknown subcommand" 'paint'
expect_exit "--width 0" 2 "$EGGSHADE" render --width 0 -o "$work/x.png"
expect_one_error_line "--width 0" '--width'
expect_exit "--width 100000" 2 "$EGGSHADE" render --width 100000 -o "$work/x.png"
expect_one_error_line "--width 100000" '--width.*16384'
expect_exit "--width abc" 2 "$EGGSHADE" render --width abc -o "$work/x.png"
expect_exit "--subdivisions 7" 2 "$EGGSHADE" render --subdivisions 7 -o "$work/x.png"
expect_one_error_line "--subdivisions 7" 'even integer 4-2048'
expect_exit "--subdivisions 4096" 2 "$EGGSHADE" mesh --subdivisions 4096 -o "$work/x.obj"
expect_exit "--samples 3" 2 "$EGGSHADE" render --samples 3 -o "$work/x.png"
expect_exit "--samples 64" 2 "$EGGSHADE" render --samples 64 -o "$work/x.png"
expect_exit "--shading toon" 2 "$EGGSHADE" render --shading toon -o "$work/x.png"
expect_one_error_line "--shading toon" 'shading: toon not in \{gouraud,phong,flat,analytic\}'
expect_exit "--shading analytic" 0 "$EGGSHADE" render --width 64 --height 48 --shading analytic --samples 1 -o "$work/analytic.png"
expect_exit "--specular cook" 2 "$EGGSHADE" render --specular cook -o "$work/x.png"
expect_exit "render without --output" 2 "$EGGSHADE" render
expect_one_error_line "render without --output" 'output'
expect_exit "--shaders missing dir" 2 "$EGGSHADE" render --shaders "$work/nope" -o "$work/x.png"
expect_no_leftovers "usage errors" "$work" "$work/x.png"

# --- output names say what is written: .png for images, .obj for meshes (exit 2 naming the option)
expect_exit "render -o x.jpg" 2 "$EGGSHADE" render --width 16 --height 16 -o "$work/x.jpg"
expect_one_error_line "render -o x.jpg" '--output: .*\.png.*x\.jpg'
[[ ! -e $work/x.jpg ]] && pass || fail "render -o x.jpg wrote a file"
expect_exit "mesh -o x.png" 2 "$EGGSHADE" mesh -o "$work/x.png"
expect_one_error_line "mesh -o x.png" '--output: .*\.obj'
expect_exit "view --screenshot x.bmp" 2 "$EGGSHADE" view --frames 1 --screenshot "$work/x.bmp"
expect_one_error_line "view --screenshot x.bmp" '--screenshot: .*\.png'
expect_exit "render -o .png" 2 "$EGGSHADE" render -o .png
# A name that is only an extension is refused in any folder and by every output option.
mkdir -p "$work/outdir"
expect_exit "render -o dir/.png" 2 "$EGGSHADE" render --width 16 --height 16 -o "$work/outdir/.png"
expect_one_error_line "render -o dir/.png" '--output: must be a file name ending in \.png'
expect_exit "render -o dir/.PNG" 2 "$EGGSHADE" render --width 16 --height 16 -o "$work/outdir/.PNG"
expect_exit "mesh -o dir/.obj" 2 "$EGGSHADE" mesh -o "$work/outdir/.obj"
expect_one_error_line "mesh -o dir/.obj" '--output: must be a file name ending in \.obj'
expect_exit "mesh -o .obj" 2 "$EGGSHADE" mesh -o .obj
expect_exit "view --screenshot dir/.png" 2 "$EGGSHADE" view --frames 1 --screenshot "$work/outdir/.png"
expect_one_error_line "view --screenshot dir/.png" '--screenshot: must be a file name ending in \.png'
expect_exit "render -o dir/a.png" 0 "$EGGSHADE" render --width 16 --height 16 -o "$work/outdir/a.png"
[[ -z $(ls -A "$work/outdir" | grep -v '^a\.png$') ]] && pass || fail "an extension-only output left a file: $(ls -A "$work/outdir")"
rm -rf "$work/outdir"
expect_exit "render -o X.PNG" 0 "$EGGSHADE" render --width 16 --height 16 -o "$work/X.PNG"
expect_no_leftovers "wrong output names" "$work" "$work/x.png"

# --- options without a subcommand are the viewer's (eggshade --scene F = eggshade view --scene F)
printf '{"lights": [{"distance": 0}]}' >"$work/zero.json"
expect_exit "eggshade --scene F" 1 env -u DISPLAY -u WAYLAND_DISPLAY "$EGGSHADE" --scene "$work/zero.json" --frames 1
expect_one_error_line "eggshade --scene F" 'zero\.json: lights\[0\]\.distance'  # read as view reads it
# Without --frames a person gets the viewer on the defaults with the error shown in it
# (tests/window/cases/command_line.sh); with no display either, both are said, the scene's first.
expect_exit "eggshade F, no display" 1 env -u DISPLAY -u WAYLAND_DISPLAY "$EGGSHADE" "$work/zero.json"
expect_first_error_line "eggshade F, no display" 'zero\.json: lights\[0\]\.distance'
[[ $(sed -n 2p "$work/err") == "eggshade: error: cannot open a window: no display server"* ]] && pass ||
  fail "eggshade F, no display: the second line is not the display's: $err"
expect_exit "eggshade --width --height" 1 env -u DISPLAY -u WAYLAND_DISPLAY "$EGGSHADE" --width 900 --height 600
expect_one_error_line "eggshade --width --height" 'display.*eggshade render'  # the viewer, not a usage error
expect_exit "eggshade --width 0" 2 "$EGGSHADE" --width 0
expect_one_error_line "eggshade --width 0" '--width'
expect_exit "options before a subcommand" 2 "$EGGSHADE" --width 64 render -o "$work/x.png"
expect_one_error_line "options before a subcommand" '--width: options go after the subcommand \(eggshade render --width'
expect_exit "extra arguments in order" 2 "$EGGSHADE" view one two
[[ $err != *"two one"* ]] && pass || fail "extra arguments listed backwards: $err"

# --- no -0 in scene or OBJ files
expect_exit "mesh N=8" 0 "$EGGSHADE" mesh --subdivisions 8 -o "$work/zero.obj"
! grep -qE '(^| )-0( |$)' "$work/zero.obj" && pass || fail "the OBJ file has -0: $(grep -m1 -E '(^| )-0( |$)' "$work/zero.obj")"
expect_exit "scene" 0 "$EGGSHADE" scene
[[ $out != *"-0.0"* && $out != *"-0,"* ]] && pass || fail "the scene has -0: $out"

# --- other failures: exit 1, one line naming file and field; nothing left behind
printf '{"lights": [{}, {"attenuation": {"linear": -1}}]}' >"$work/bad.json"
expect_exit "invalid scene" 1 "$EGGSHADE" render --scene "$work/bad.json" -o "$work/x.png"
expect_one_error_line "invalid scene" "bad\.json: lights\[1\]\.attenuation\.linear: .*>= 0"
expect_no_leftovers "invalid scene" "$work" "$work/x.png"
printf '{"shading": "phong",,}' >"$work/syntax.json"
expect_exit "syntax error" 1 "$EGGSHADE" render --scene "$work/syntax.json" -o "$work/x.png"
expect_one_error_line "syntax error" 'syntax\.json: line 1, column [0-9]+: invalid JSON'
expect_exit "missing scene" 1 "$EGGSHADE" render --scene "$work/none.json" -o "$work/x.png"
expect_one_error_line "missing scene" 'none\.json: \(file\): cannot be read'
expect_exit "output in missing directory" 1 "$EGGSHADE" render --width 16 --height 16 -o "$work/no/such/dir/x.png"
expect_one_error_line "output in missing directory" 'no/such/dir/x\.png'
expect_exit "mesh output in missing directory" 1 "$EGGSHADE" mesh -o "$work/no/such/x.obj"
expect_one_error_line "mesh output in missing directory" 'x\.obj'
# A failed run never damages an existing output.
cp "$work/small.png" "$work/keep.png"
expect_exit "failure keeps existing output" 1 "$EGGSHADE" render --scene "$work/bad.json" -o "$work/keep.png"
cmp -s "$work/small.png" "$work/keep.png" && pass || fail "an existing output was changed by a failed run"
if [[ $(id -u) != 0 ]]; then  # root ignores directory permissions
  mkdir "$work/ro" && chmod 555 "$work/ro"
  expect_exit "read-only directory" 1 "$EGGSHADE" render --width 16 --height 16 -o "$work/ro/x.png"
  expect_no_leftovers "read-only directory" "$work/ro" "$work/ro/x.png"
fi
[[ -z $(ls -A "$work" | grep -F '.tmp-') ]] && pass || fail "temporary files left: $(ls -A "$work")"

# --- every write to stdout is checked: a full device or a closed stdout is exit 1, one line
for args in "scene" "--help" "--version" "render --help" "probe --width 64 --height 64 --x 32 --y 32" \
  "bench --frames 1 --width 16 --height 16 --subdivisions 8"; do
  "$EGGSHADE" $args >/dev/full 2>"$work/err"
  rc=$? err=$(cat "$work/err")
  [[ $rc == 1 ]] && pass || fail "$args >/dev/full: exit $rc"
  expect_one_error_line "$args >/dev/full" 'standard output: write failed: No space left on device'
  "$EGGSHADE" $args >&- 2>"$work/err"
  rc=$? err=$(cat "$work/err")
  [[ $rc == 1 ]] && pass || fail "$args with stdout closed: exit $rc"
  expect_one_error_line "$args with stdout closed" 'standard output: write failed: Bad file descriptor'
done

# --- integers are decimal only, and no option takes an empty value (docs/robustness.md)
expect_exit "--width 064" 0 "$EGGSHADE" render --width 064 --height 010 --samples 04 -o "$work/octal.png"
[[ $(identify -format '%w %h' "$work/octal.png") == "64 10" ]] && pass || fail "--width 064 --height 010 is not 64x10: $(identify -format '%w %h' "$work/octal.png")"
expect_exit "bench --frames 010" 0 "$EGGSHADE" bench --frames 010 --width 16 --height 16 --subdivisions 8
python3 -c 'import json,sys; assert json.loads(sys.argv[1])["frames"] == 10' "$out" && pass || fail "bench --frames 010: $out"
expect_exit "probe --x 160" 0 "$EGGSHADE" probe "${probe_opts[@]}" --x 160 --y 100
decimal=$out
expect_exit "probe --x 0160" 0 "$EGGSHADE" probe "${probe_opts[@]}" --x 0160 --y 0100
[[ $out == "$decimal" ]] && pass || fail "probe --x 0160 --y 0100 is not the pixel (160, 100)"
expect_exit "mesh --subdivisions 010" 0 "$EGGSHADE" mesh --subdivisions 010 -o "$work/octal.obj"
[[ $(grep -c '^f ' "$work/octal.obj") == $((2 * 10 * 8)) ]] && pass || fail "mesh --subdivisions 010 is not N = 10"
for value in 0x40 0X40 ' 64' '64 ' 6_4 1e2 64.0 ++64 99999999999999999999; do
  expect_exit "--width '$value'" 2 "$EGGSHADE" render --width "$value" -o "$work/x.png"
  expect_one_error_line "--width '$value'" '--width: must be an integer 1-16384'
done
expect_exit "--subdivisions 0x10" 2 "$EGGSHADE" render --subdivisions 0x10 -o "$work/x.png"
expect_exit "--frames 0x10" 2 "$EGGSHADE" bench --frames 0x10
expect_exit "--x ' 5'" 2 "$EGGSHADE" probe --x ' 5' --y 5
expect_exit "--samples 0x4" 2 "$EGGSHADE" render --samples 0x4 -o "$work/x.png"
expect_exit "--diff-gain 0x10" 2 "$EGGSHADE" render --layout diff --diff-gain 0x10 -o "$work/x.png"
expect_one_error_line "--diff-gain 0x10" '--diff-gain: must be an integer 1-32 \(got 0x10\)'
expect_exit "--diff-gain 010" 0 "$EGGSHADE" render --layout diff --diff-gain 010 --width 64 --height 48 --samples 1 -o "$work/gain-octal.png"
expect_exit "--diff-gain 10" 0 "$EGGSHADE" render --layout diff --diff-gain 10 --width 64 --height 48 --samples 1 -o "$work/gain-decimal.png"
[[ $(compare -metric AE "$work/gain-octal.png" "$work/gain-decimal.png" null: 2>&1) == 0 ]] && pass || fail "--diff-gain 010 is not gain 10"
rm -f "$work/gain-octal.png" "$work/gain-decimal.png"
expect_exit "view --lesson 0x1" 2 "$EGGSHADE" view --lesson 0x1
expect_one_error_line "view --lesson 0x1" "--lesson: must be an integer 1-$lessons \\(got 0x1\\)"
for option in --width --height --subdivisions --samples --scene --shading --specular --terms --shaders --output \
              --layout --left --right --diff-gain; do
  expect_exit "render $option ''" 2 "$EGGSHADE" render -o "$work/x.png" "$option" ''
  expect_one_error_line "render $option ''" "$option: must "
done
for args in "bench --frames" "probe --x" "probe --y" "mesh --subdivisions" "mesh --output" "view --frames" \
            "view --screenshot" "view --timings" "view --lesson" "view --lang" "view --progressive" \
            "view --frame-budget"; do
  set -- $args
  expect_exit "$args ''" 2 "$EGGSHADE" "$1" "$2" ''
  expect_one_error_line "$args ''" "$2: must "
done
# Progressive frames' options (docs/performance.md "Progressive frames").
expect_exit "view --progressive maybe" 2 "$EGGSHADE" view --progressive maybe
expect_one_error_line "view --progressive maybe" '--progressive: maybe not in \{on,off\}'
expect_exit "view --frame-budget 4" 2 "$EGGSHADE" view --frame-budget 4
expect_one_error_line "view --frame-budget 4" '--frame-budget: must be an integer 5-1000 \(got 4\)'
expect_no_leftovers "integer and empty-value errors" "$work" "$work/x.png"

# --- user text in messages is escaped and bounded (docs/robustness.md)
expect_exit "escape sequence in a value" 2 "$EGGSHADE" render --shading $'\e]0;owned\a' -o "$work/x.png"
expect_one_error_line_containing "escape sequence in a value" '\x1b]0;owned\x07'
expect_exit "newline in a number" 2 "$EGGSHADE" render --width $'12\neggshade: error: forged' -o "$work/x.png"
expect_one_error_line_containing "newline in a number" '(got 12\neggshade: error: forged)'
expect_exit "C1 control in a value" 2 "$EGGSHADE" render --terms $'\xc2\x9b31m' -o "$work/x.png"
expect_one_error_line_containing "C1 control in a value" '\u009b31m'
expect_exit "invalid UTF-8 in a value" 2 "$EGGSHADE" render --specular $'\xff\xfe' -o "$work/x.png"
expect_one_error_line_containing "invalid UTF-8 in a value" '\xff\xfe'
expect_exit "a 100 kB value" 2 "$EGGSHADE" render --subdivisions "$(head -c 100000 /dev/zero | tr '\0' 7)" -o "$work/x.png"
expect_one_error_line "a 100 kB value" 'subdivisions.*777\.\.\.'
expect_exit "escape sequence in a scene name" 1 "$EGGSHADE" render --scene "$work/"$'\e[2J.json' -o "$work/x.png"
expect_one_error_line_containing "escape sequence in a scene name" "$work/\x1b[2J.json: (file): cannot be read"
expect_exit "escape sequence in an output name" 1 "$EGGSHADE" mesh --subdivisions 4 -o "$work/none/"$'\e[2J.obj'
expect_one_error_line_containing "escape sequence in an output name" "$work/none/\x1b[2J.obj"

# --- JSON is valid UTF-8 whatever a name holds; a scene name that is not UTF-8 ends nothing
bad_name="$work/"$'\xff\xfe-scene.json'
"$EGGSHADE" scene >"$bad_name"
expect_exit "probe of a scene named in bytes that are not UTF-8" 0 "$EGGSHADE" probe "${probe_opts[@]}" \
  --scene "$bad_name" --x 160 --y 100
python3 -c 'import json, sys; json.loads(sys.argv[1].encode("utf-8", "surrogateescape").decode("utf-8"))' "$out" &&
  pass || fail "probe of a non-UTF-8 scene name: not UTF-8 JSON: $out"
expect_exit "bench of a scene named in bytes that are not UTF-8" 0 "$EGGSHADE" bench --frames 2 \
  --width 64 --height 64 --scene "$bad_name"
expect_exit "a missing scene named in bytes that are not UTF-8" 1 "$EGGSHADE" probe "${probe_opts[@]}" \
  --scene "$work/"$'\xff-missing.json' --x 1 --y 1
expect_one_error_line_containing "a missing scene named in bytes that are not UTF-8" '\xff-missing.json'

# --- --equation FILE.glsl (docs/equation.md): the shipped text as one's own is the shipped image
# byte for byte; a mistake is one line at its line of the file, with nothing written; a scene
# file keeps the equation.
cp "$SHADERS/equation.glsl" "$work/same.glsl"
expect_exit "render --equation (the shipped text)" 0 "$EGGSHADE" render "${probe_opts[@]}" --equation "$work/same.glsl" -o "$work/same.png"
cmp -s "$work/same.png" "$work/probe.png" && pass || fail "--equation with the shipped text rendered another image"
expect_exit "side by side phong | custom" 0 "$EGGSHADE" render "${probe_opts[@]}" --equation "$work/same.glsl" --layout diff --left phong --right custom -o "$work/same-diff.png"
expect_exit "the same, without custom" 0 "$EGGSHADE" render "${probe_opts[@]}" --layout diff --left phong --right phong -o "$work/phong-diff.png"
cmp -s "$work/same-diff.png" "$work/phong-diff.png" && pass || fail "the shipped text as custom differs from phong"
sed 's/max(nDotL, 0.0)/max(nDotL 0.0)/' "$SHADERS/equation.glsl" >"$work/broken.glsl"
line=$(grep -n 'max(nDotL 0.0)' "$work/broken.glsl" | cut -d: -f1)
expect_exit "render --equation with a syntax error" 1 "$EGGSHADE" render "${probe_opts[@]}" --equation "$work/broken.glsl" -o "$work/eq-broken.png"
# The test's debug context (EGGSHADE_GL_DEBUG) reports the compiler's log as well: left out here.
grep -v '^eggshade: GL debug' "$work/err" >"$work/err.own"; mv "$work/err.own" "$work/err"; err=$(cat "$work/err")
expect_one_error_line "a syntax error" "broken.glsl:$line: syntax error"
expect_no_leftovers "a syntax error" "$work" eq-broken.png
printf 'uniform float k;\n' >"$work/noslider.glsl"
expect_exit "a uniform without a slider" 1 "$EGGSHADE" render --equation "$work/noslider.glsl" -o "$work/x.png"
expect_one_error_line "a uniform without a slider" 'noslider.glsl:1: `k` needs a slider comment'
expect_exit "a missing equation file" 1 "$EGGSHADE" render --equation "$work/missing.glsl" -o "$work/x.png"
expect_one_error_line "a missing equation file" 'missing.glsl: '
expect_exit "--right custom without an equation" 1 "$EGGSHADE" render --layout side --right custom -o "$work/x.png"
expect_one_error_line "--right custom without an equation" 'custom draws your equation, and there is none'
expect_exit "view --equation with a mistake" 1 "$EGGSHADE" view --equation "$work/noslider.glsl"
expect_one_error_line "view --equation with a mistake" 'noslider.glsl:1: '
printf '{"equation": {"source": "uniform float k; // slider 0 1 0.5\\n", "parameters": {"k": 3}}}' >"$work/eq-scene.json"
expect_exit "a scene's parameter out of its range" 1 "$EGGSHADE" render --scene "$work/eq-scene.json" -o "$work/x.png"
expect_one_error_line "a scene's parameter out of its range" 'equation.parameters.k: must be a number 0.0 to 1.0'

echo "cli: $passed passed, $failed failed"
[[ $failed == 0 ]]
