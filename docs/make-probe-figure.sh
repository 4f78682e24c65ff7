#!/bin/bash
# Makes assets/probe.png, docs/viewer.md's screenshot of the lighting probe, with the viewer itself:
# a private Xvfb, a Ctrl+click on the egg driven by xdotool, and the viewer's own F12 screenshot.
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

# The camera turned a little to the left and up, so the arrows at the probed point stand out
# from the surface instead of pointing at the viewer; a coarse mesh, as in the lab.
echo '{"camera": {"azimuth": -35, "elevation": 25, "distance": 22}, "egg": {"subdivisions": 24}}' >"$tmp/scene.json"
mkdir -p "$tmp/cwd" "$tmp/config"
(cd "$tmp/cwd" && exec env XDG_CONFIG_HOME="$tmp/config" EGGSHADE_PROBE_LOG="$tmp/probe.json" \
   EGGSHADE_LAYOUT_LOG="$tmp/layout.json" \
   "$eggshade" view --scene "$tmp/scene.json" --width 1280 --height 800 2>"$tmp/stderr") &
viewer=$!
wid=""
until [ -n "$wid" ]; do
  kill -0 "$viewer" 2>/dev/null || { cat "$tmp/stderr"; exit 1; }
  wid=$(xdotool search --pid "$viewer" --name '^eggshade' 2>/dev/null | head -1) || true
  sleep 0.2
done
xdotool windowfocus --sync "$wid" 2>/dev/null || true
sleep 2  # the first frames (llvmpipe)
# A point on the red-lit side, near the highlights: both lights reach it.
until [ -s "$tmp/layout.json" ]; do sleep 0.2; done
# A point on the red-lit side of the egg, from where the viewer says the egg is.
read -r px py < <(python3 -c 'import json,sys; e=json.load(open(sys.argv[1]))["regions"][0]["egg"]; print(int(e[0]+0.3*e[2]), int(e[1]+0.4*e[3]))' "$tmp/layout.json")
xdotool mousemove --window "$wid" "$px" "$py"
sleep 0.2
xdotool keydown ctrl click 1 keyup ctrl
until [ -s "$tmp/probe.json" ]; do sleep 0.2; done
sleep 1  # the frame after the probe shows its numbers in the panel
xdotool mousemove --window "$wid" 1270 790  # the pointer off the egg and the windows
xdotool key F12
until ls "$tmp/cwd"/eggshade-*.png >/dev/null 2>&1; do sleep 0.2; done
sleep 0.5  # renamed into place complete
cp "$(ls "$tmp/cwd"/eggshade-*.png | head -1)" "$root/assets/probe.png"
xdotool key Escape
wait "$viewer" || true
viewer=""
echo "wrote assets/probe.png ($(cat "$tmp/probe.json" | head -c 60)...)"
