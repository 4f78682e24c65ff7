#!/bin/bash
# Makes assets/probe.png, docs/viewer.md's screenshot of the lighting probe, assets/lobe.png,
# README.md's figure of the specular lobe at the probe, and assets/slice.png, its figure of the
# intensity slice, with the viewer itself: a private Xvfb, a Ctrl+click (or a Shift+drag) on the
# egg driven by xdotool, and the viewer's own F12 screenshot.
# Usage: docs/make-probe-figure.sh [PATH/TO/eggshade]   (default: build/eggshade; needs Xvfb, xdotool)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
eggshade=$(realpath "${1:-build/eggshade}")
tmp=$(mktemp -d)
viewer="" xvfb=""
cleanup() {
  [ -n "$viewer" ] && kill "$viewer" 2>/dev/null || true
  [ -n "$xvfb" ] && kill "$xvfb" 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$tmp/display" 2>/dev/null &
xvfb=$!
until [ -s "$tmp/display" ]; do sleep 0.1; done
export DISPLAY=":$(head -1 "$tmp/display")"

# A value of the viewer's layout log: a Python expression over `d`, the log's JSON.
layout() {
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); v=($1); print(*v) if isinstance(v, tuple) else print(v)" \
    "$tmp/run/layout.json"
}

# The viewer's own screenshot (F12) as FILE, the pointer on the panel's title: off the egg and
# its arrows, and the egg framed beside the Probe window (as it is once the pointer leaves the scene).
screenshot() {
  rm -f "$tmp/run/cwd"/eggshade-*.png
  xdotool mousemove --window "$wid" 120 18
  sleep 1  # the frames after the last input
  xdotool key F12
  until ls "$tmp/run/cwd"/eggshade-*.png >/dev/null 2>&1; do sleep 0.2; done
  sleep 0.5  # renamed into place complete
  cp "$(ls "$tmp/run/cwd"/eggshade-*.png | head -1)" "$1"
}

# egg_point FX FY: the point at fractions FX FY of the first region's egg box (window points).
egg_point() {
  layout "int(d['regions'][0]['egg'][0] + $1 * d['regions'][0]['egg'][2]), \
int(d['regions'][0]['egg'][1] + $2 * d['regions'][0]['egg'][3])"
}

# start SCENE.json [VIEW OPTIONS]: the viewer on SCENE, once it has drawn; leaves it running, its
# window in $wid.
start() {
  local scene=$1
  shift
  rm -rf "$tmp/run" && mkdir -p "$tmp/run/cwd" "$tmp/run/config"
  (cd "$tmp/run/cwd" && exec env XDG_CONFIG_HOME="$tmp/run/config" EGGSHADE_PROBE_LOG="$tmp/run/probe.json" \
     EGGSHADE_LAYOUT_LOG="$tmp/run/layout.json" \
     "$eggshade" view --scene "$scene" --width 1280 --height 800 "$@" 2>"$tmp/run/stderr") &
  viewer=$!
  wid=""
  until [ -n "$wid" ]; do
    kill -0 "$viewer" 2>/dev/null || { cat "$tmp/run/stderr"; exit 1; }
    wid=$(xdotool search --pid "$viewer" --name '^eggshade' 2>/dev/null | head -1) || true
    sleep 0.2
  done
  xdotool windowfocus --sync "$wid" 2>/dev/null || true
  sleep 2  # the first frames (llvmpipe)
  until [ -s "$tmp/run/layout.json" ]; do sleep 0.2; done
}

# probe SCENE.json FX FY [VIEW OPTIONS]: the viewer on SCENE, probed at fractions FX FY of the
# egg's box (the first region's); leaves it running.
probe() {
  local scene=$1 fx=$2 fy=$3
  shift 3
  start "$scene" "$@"
  read -r px py < <(egg_point "$fx" "$fy")
  xdotool mousemove --window "$wid" "$px" "$py"
  sleep 0.2
  xdotool keydown ctrl click 1 keyup ctrl
  until [ -s "$tmp/run/probe.json" ]; do sleep 0.2; done
}

quit() {
  xdotool key ctrl+q
  wait "$viewer" || true
  viewer=""
}

# 1. The probe: the camera turned a little to the left and up, so the arrows at the probed point
# stand out from the surface instead of pointing at the viewer; a coarse mesh, as in the lab; a
# point on the red-lit side, near the highlights, where both lights reach.
echo '{"camera": {"azimuth": -35, "elevation": 25, "distance": 22}, "egg": {"subdivisions": 24}}' >"$tmp/scene.json"
probe "$tmp/scene.json" 0.3 0.4 --layout single --shading phong
screenshot "$root/assets/probe.png"
echo "wrote assets/probe.png ($(head -c 60 "$tmp/run/probe.json")...)"
quit

# 2. The lobe: Gouraud at N = 8, probed inside the red light's highlight as Phong would draw it
# (the egg's upper left), where the highlight falls between the triangle's corners. The Probe
# window scrolled to its end, and its lobe (the chooser, the plots and their legend) cut out.
echo '{"egg": {"subdivisions": 8}}' >"$tmp/lobe.json"
probe "$tmp/lobe.json" 0.32 0.33 --layout single --shading gouraud
read -r wx wy ww wh < <(layout "tuple(int(v) for v in d['probe_window'])")
xdotool mousemove --window "$wid" $((wx + ww / 2)) $((wy + wh / 2))
xdotool click --repeat 12 --delay 50 5
sleep 1
screenshot "$tmp/lobe-window.png"
read -r top bottom < <(layout "int(d['widgets']['probe.lobe.auto'][1]) - 24, \
min($wy + $wh - 4, int(d['widgets']['probe.lobe'][1] + d['widgets']['probe.lobe'][3]) + 88)")
convert "$tmp/lobe-window.png" -crop "$((ww - 16))x$((bottom - top))+$((wx + 4))+$top" +repage -strip \
  "$root/assets/lobe.png"
echo "wrote assets/lobe.png ($(head -c 60 "$tmp/run/probe.json")...)"
quit

# 3. The slice: Gouraud beside Phong at N = 8, a Shift+drag across the left egg through the two
# highlights' row; the whole window: the line on both eggs, the Slice window's plot.
echo '{"egg": {"subdivisions": 8}}' >"$tmp/slice.json"
start "$tmp/slice.json"
read -r x0 y0 < <(egg_point 0.03 0.4)
read -r x1 y1 < <(egg_point 0.97 0.4)
xdotool mousemove --window "$wid" "$x0" "$y0" keydown shift mousedown 1
for k in 1 2 3 4 5 6 7 8 9 10; do
  xdotool mousemove --window "$wid" $((x0 + (x1 - x0) * k / 10)) "$y0"
  sleep 0.05
done
xdotool mouseup 1 keyup shift
until [ -n "$(layout "d['widgets'].get('slice.plot', '')")" ]; do sleep 0.2; done
sleep 2  # the slice is computed after the frame that showed the line
screenshot "$root/assets/slice.png"
echo "wrote assets/slice.png"
quit
