#!/bin/bash
# CLI test: every subcommand as a user or a script calls it, the exit codes and one-line errors
# of README "Command line", and atomic output (no file left behind by a failed run, none damaged).
# Usage: test_cli.sh PATH/TO/eggshade
set -u
EGGSHADE=$1
export EGGSHADE_GL_DEBUG=1  # a debug context: any GL error fails the command
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0

pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }

# expect_exit NAME RC CMD... : runs CMD, keeps its stdout/stderr in $out/$err.
expect_exit() {
  local name=$1 rc=$2; shift 2
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  out=$(cat "$work/out"); err=$(cat "$work/err")
  if [[ $got == "$rc" ]]; then pass; else fail "$name: exit $got, expected $rc; stderr: $err"; fi
}
# expect_one_error_line NAME PATTERN: stderr is exactly one line, "eggshade: error: ", matching PATTERN.
expect_one_error_line() {
  local name=$1 pattern=$2
  local lines; lines=$(printf '%s' "$err" | grep -c '')
  if [[ $lines == 1 && $err == "eggshade: error: "* && $err =~ $pattern ]]; then pass
  else fail "$name: stderr should be one 'eggshade: error:' line matching /$pattern/, got: $err"; fi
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
for sub in view render bench probe mesh scene; do
  expect_exit "$sub --help" 0 "$EGGSHADE" "$sub" --help
  [[ $out == *"$sub"* ]] && pass || fail "$sub --help does not describe $sub"
done
expect_exit "render --help lists common options" 0 "$EGGSHADE" render --help
for opt in --scene --width --height --shading --specular --subdivisions --samples --shaders --terms --output \
  --layout --left --right --diff-gain; do
  [[ $out == *"$opt"* ]] && pass || fail "render --help lacks $opt"
done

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

# --- the comparison: layouts, sides, the difference's gain; probe on a side takes its shading
cmp_opts=(--width 320 --height 200 --samples 1)
expect_exit "render --layout side" 0 "$EGGSHADE" render "${cmp_opts[@]}" --layout side -o "$work/side.png"
expect_exit "render single gouraud half" 0 "$EGGSHADE" render --width 160 --height 200 --samples 1 --shading gouraud -o "$work/half-g.png"
expect_exit "render single phong half" 0 "$EGGSHADE" render --width 160 --height 200 --samples 1 --shading phong -o "$work/half-p.png"
convert "$work/half-g.png" "$work/half-p.png" +append "$work/halves.png"
[[ $(compare -metric AE -fuzz 0.5% "$work/side.png" "$work/halves.png" null: 2>&1) == 0 ]] && pass \
  || fail "render --layout side is not the two halves' single renders side by side"
expect_exit "render --layout wipe --left flat --right reference" 0 "$EGGSHADE" render "${cmp_opts[@]}" --layout wipe --left flat --right reference -o "$work/wipe.png"
expect_exit "render --layout diff --diff-gain 32" 0 "$EGGSHADE" render "${cmp_opts[@]}" --layout diff --diff-gain 32 -o "$work/diff.png"
[[ $(compare -metric AE "$work/diff.png" "$work/side.png" null: 2>&1) -gt 1000 ]] && pass || fail "--layout diff drew no heat map"
expect_exit "--layout bogus" 2 "$EGGSHADE" render --layout split -o "$work/x.png"
expect_one_error_line "--layout bogus" 'layout'
expect_exit "--left bogus" 2 "$EGGSHADE" render --left toon -o "$work/x.png"
expect_one_error_line "--left bogus" 'left'
expect_exit "--diff-gain 33" 2 "$EGGSHADE" render --diff-gain 33 -o "$work/x.png"
expect_one_error_line "--diff-gain 33" 'integer 1-32'
expect_exit "--diff-gain 0" 2 "$EGGSHADE" render --diff-gain 0 -o "$work/x.png"
for side in "60 100 gouraud" "250 100 phong"; do
  set -- $side
  expect_exit "probe --layout side at $1 $2" 0 "$EGGSHADE" probe "${cmp_opts[@]}" --layout side --x "$1" --y "$2"
  python3 -c 'import json,sys; d=json.loads(sys.argv[1]); assert d["hit"] is True and d["shading"]==sys.argv[2], d' "$out" "$3" \
    && pass || fail "probe on the side-by-side image at $1 $2: want $3, got $out"
done
expect_exit "view --lesson 7" 2 "$EGGSHADE" view --lesson 7
expect_one_error_line "view --lesson 7" 'integer 1-6'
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
expect_one_error_line "--shading toon" 'shading'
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
expect_exit "render -o X.PNG" 0 "$EGGSHADE" render --width 16 --height 16 -o "$work/X.PNG"
expect_no_leftovers "wrong output names" "$work" "$work/x.png"

# --- options without a subcommand are the viewer's (eggshade --scene F = eggshade view --scene F)
printf '{"lights": [{"distance": 0}]}' >"$work/zero.json"
expect_exit "eggshade --scene F" 1 env -u DISPLAY -u WAYLAND_DISPLAY "$EGGSHADE" --scene "$work/zero.json"
expect_one_error_line "eggshade --scene F" 'zero\.json: lights\[0\]\.distance'  # read as view reads it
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

echo "cli: $passed passed, $failed failed"
[[ $failed == 0 ]]
