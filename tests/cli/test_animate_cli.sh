#!/bin/bash
# `eggshade render --animate` as a script calls it (docs/command-line.md, "Animations"): a GIF's
# and an APNG's frame count, size, delay and loop, read back by tests/cli/animation_files.py (a
# decoder of its own, Python's standard library only); each kind's frames are the scenes they
# promise, checked against `render` of that scene (an APNG exactly; a GIF within the quantiser's
# error: every pixel's largest channel difference at most 24/255, their mean at most 1/255); the
# comparison layouts; the usage errors (one line, exit 2, no file) and a failed run (no file).
# Small images and few frames: the whole test takes a few seconds.
# Usage: test_animate_cli.sh PATH/TO/eggshade
source "$(dirname "$0")/cli_helpers.sh"
reader=$(dirname "$0")/animation_files.py
opts=(--width 160 --height 120 --samples 1)
# info FILE: the file's frames, size, delays and loop as JSON in $info.
info() { info=$(python3 "$reader" info "$1") || fail "cannot read $1"; }
# same FILE K PNG NAME: frame K of FILE has exactly the pixels of PNG.
same() {
  local d; d=$(python3 "$reader" compare "$1" "$2" "$3")
  [[ $d == '{"max": 0, "mean": 0.0,'* ]] && pass || fail "$4: frame $2 of $(basename "$1") is not $(basename "$3"): $d"
}
# scene_with PYTHON OUT: the default scene, changed by the PYTHON statement on `s`, into OUT.
scene_with() {
  "$EGGSHADE" scene | python3 -c 'import json, sys; s = json.load(sys.stdin); exec(sys.argv[1]); print(json.dumps(s))' "$1" >"$2"
}

# --- a 16-frame turntable, as a GIF and an APNG
expect_exit "turntable GIF" 0 "$EGGSHADE" render "${opts[@]}" --animate turntable --frames 16 -o "$work/turn.gif"
expect_exit "turntable APNG" 0 "$EGGSHADE" render "${opts[@]}" --animate turntable --frames 16 --fps 25 -o "$work/turn.png"
expect_exit "the same camera, one image" 0 "$EGGSHADE" render "${opts[@]}" -o "$work/frame0.png"
info "$work/turn.gif"
python3 - "$info" <<'PY' && pass || fail "turntable GIF: $info"
import json, sys
d = json.loads(sys.argv[1])
assert (d["format"], d["width"], d["height"], d["frames"], d["loop"]) == ("gif", 160, 120, 16, 0), d
assert d["delays_cs"] == [4] * 16, d["delays_cs"]  # 25 fps (the default): 4/100 s
PY
info "$work/turn.png"
python3 - "$info" <<'PY' && pass || fail "turntable APNG: $info"
import json, sys
d = json.loads(sys.argv[1])
assert (d["format"], d["width"], d["height"], d["frames"], d["loop"]) == ("apng", 160, 120, 16, 0), d
assert d["delays"] == [1 / 25] * 16, d["delays"]
PY
same "$work/turn.png" 0 "$work/frame0.png" "APNG frame 0"
gif0=$(python3 "$reader" compare "$work/turn.gif" 0 "$work/frame0.png")
python3 -c 'import json, sys; d = json.loads(sys.argv[1]); assert d["max"] <= 24 and d["mean"] <= 1.0, d' "$gif0" &&
  pass || fail "GIF frame 0 is not render's image within the quantiser's error (max 24, mean 1): $gif0"
# Frame 8 of 16 is the camera half way round: render of azimuth 180 (and not frame 0's image).
scene_with 's["camera"]["azimuth"] = 180' "$work/behind.json"
expect_exit "the camera behind" 0 "$EGGSHADE" render "${opts[@]}" --scene "$work/behind.json" -o "$work/behind.png"
same "$work/turn.png" 8 "$work/behind.png" "turntable half way"
far=$(python3 "$reader" compare "$work/turn.png" 8 "$work/frame0.png")
python3 -c 'import json, sys; assert json.loads(sys.argv[1])["max"] > 50' "$far" && pass || fail "frame 8 looks like frame 0: $far"

# --- side by side: both eggs turn with the camera
expect_exit "side by side turntable" 0 "$EGGSHADE" render --width 320 --height 120 --samples 1 --layout side \
  --animate turntable --frames 4 -o "$work/side.png"
expect_exit "side by side, one image" 0 "$EGGSHADE" render --width 320 --height 120 --samples 1 --layout side \
  --scene "$work/behind.json" -o "$work/side-behind.png"
same "$work/side.png" 2 "$work/side-behind.png" "side by side turntable"

# --- the lights: frame 1 of 4 is each light 45 degrees further round (sin 90 = 1)
expect_exit "lights" 0 "$EGGSHADE" render "${opts[@]}" --animate lights --frames 4 -o "$work/lights.png"
same "$work/lights.png" 0 "$work/frame0.png" "lights frame 0"
scene_with 's["lights"][0]["azimuth"] = 0; s["lights"][1]["azimuth"] = 90' "$work/swept.json"
expect_exit "the lights swept" 0 "$EGGSHADE" render "${opts[@]}" --scene "$work/swept.json" -o "$work/swept.png"
same "$work/lights.png" 1 "$work/swept.png" "lights swept"

# --- subdivisions: N = 4, 6, 8, 12, 16, 22, 32, 46, 64, then back, over 16 frames
expect_exit "subdivisions" 0 "$EGGSHADE" render "${opts[@]}" --animate subdivisions --frames 16 -o "$work/n.png"
for frame_n in 0:4 4:16 8:64 12:16 15:6; do
  expect_exit "N = ${frame_n#*:}" 0 "$EGGSHADE" render "${opts[@]}" --subdivisions "${frame_n#*:}" -o "$work/n${frame_n#*:}.png"
  same "$work/n.png" "${frame_n%:*}" "$work/n${frame_n#*:}.png" "subdivisions frame ${frame_n%:*}"
done

# --- delays in 1/100 s: 60 fps is 2/100 s (50 fps), 30 fps 3/100 s, 1 fps 100/100 s
for fps_cs in 60:2 30:3 1:100; do
  expect_exit "--fps ${fps_cs%:*}" 0 "$EGGSHADE" render --width 16 --height 16 --samples 1 --animate lights --frames 2 \
    --fps "${fps_cs%:*}" -o "$work/fps.gif"
  info "$work/fps.gif"
  [[ $info == *"\"delays_cs\": [${fps_cs#*:}, ${fps_cs#*:}]"* ]] && pass || fail "--fps ${fps_cs%:*}: $info"
done

# --- usage errors: one line, exit 2, nothing written
a=(render "${opts[@]}")
expect_usage_error "--animate without --frames" '^eggshade: error: --animate turntable: needs --frames K, the frames of one loop \(2-720\)' \
  "$EGGSHADE" "${a[@]}" --animate turntable -o "$work/u.gif"
expect_usage_error "--frames without --animate" '^eggshade: error: --frames: is for an animation: give --animate turntable \| lights \| subdivisions' \
  "$EGGSHADE" "${a[@]}" --frames 4 -o "$work/u.png"
expect_usage_error "--fps without --animate" '^eggshade: error: --fps: is for an animation' "$EGGSHADE" "${a[@]}" --fps 4 -o "$work/u.png"
expect_usage_error "a GIF without --animate" '--output .*u.gif: a GIF is written only for an animation' "$EGGSHADE" "${a[@]}" -o "$work/u.gif"
expect_usage_error "an animation into .jpg" '--output: must be a file name ending in \.png \(or \.gif with --animate\)' \
  "$EGGSHADE" "${a[@]}" --animate lights --frames 4 -o "$work/u.jpg"
expect_usage_error "an animation into dir/.gif" '--output: must be a file name ending in \.png \(or \.gif with --animate\) \(got .*/\.gif\)' \
  "$EGGSHADE" "${a[@]}" --animate lights --frames 4 -o "$work/.gif"
expect_usage_error "an animation without --output" '--output.* is required' "$EGGSHADE" "${a[@]}" --animate lights --frames 4
expect_usage_error "--animate spin" '--animate: spin not in \{turntable,lights,subdivisions\}' \
  "$EGGSHADE" "${a[@]}" --animate spin --frames 4 -o "$work/u.gif"
expect_usage_error "--subdivisions with the subdivisions animation" \
  '^eggshade: error: --subdivisions 8: the subdivisions animation sets N itself \(4-64 and back\)' \
  "$EGGSHADE" "${a[@]}" --subdivisions 8 --animate subdivisions --frames 4 -o "$work/u.gif"
for bad in 1 721 0x10 ""; do
  expect_usage_error "--frames '$bad'" '--frames: must be an integer 2-720' "$EGGSHADE" "${a[@]}" --animate lights --frames "$bad" -o "$work/u.gif"
done
for bad in 0 61 2.5; do
  expect_usage_error "--fps '$bad'" '--fps: must be an integer 1-60' "$EGGSHADE" "${a[@]}" --animate lights --frames 2 --fps "$bad" -o "$work/u.gif"
done
[[ -z $(ls "$work" | grep '^u\.') ]] && pass || fail "a refused command wrote: $(ls "$work" | grep '^u\.')"

# --- a failed run leaves nothing, and never damages what was there
expect_exit "a missing scene" 1 "$EGGSHADE" "${a[@]}" --scene "$work/none.json" --animate lights --frames 2 -o "$work/none.gif"
[[ ! -e $work/none.gif && -z $(ls -A "$work" | grep -F '.tmp-') ]] && pass || fail "a failed animation left a file: $(ls -A "$work")"
cp "$work/turn.gif" "$work/kept.gif"
expect_exit "over its own scene" 1 "$EGGSHADE" "${a[@]}" --scene "$work/kept.gif" --animate lights --frames 2 -o "$work/kept.gif"
cmp -s "$work/turn.gif" "$work/kept.gif" && pass || fail "a failed animation damaged the file it would replace"
help=$("$EGGSHADE" render --help)
[[ $help == *--animate* && $help == *--fps* && $help == *"1/100 s"* ]] && pass || fail "render --help lacks --animate, --fps or the GIF's delay unit"

echo "cli_animate: $passed passed, $failed failed"
[[ $failed == 0 ]]
