#!/bin/bash
# Remakes assets/viewer.png: the real viewer under Xvfb, switched to the split Gouraud | Phong
# comparison with the C key, saved by the viewer itself (F12 writes into the working directory).
# Usage: docs/make-viewer-figure.sh [PATH/TO/eggshade]   (default: build/eggshade)
set -euo pipefail
cd "$(dirname "$0")/.."
eggshade=$(realpath "${1:-build/eggshade}")
out=$(pwd)/assets/viewer.png
tmp=$(mktemp -d)
trap 'kill $viewer 2>/dev/null || true; kill $xvfb 2>/dev/null || true; rm -rf "$tmp"' EXIT
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$tmp/display" 2>/dev/null &
xvfb=$!
for _ in $(seq 1 100); do [ -s "$tmp/display" ] && break; sleep 0.1; done
export DISPLAY=":$(head -1 "$tmp/display")" XDG_CONFIG_HOME="$tmp/config"
echo '{"egg": {"subdivisions": 16}}' >"$tmp/coarse.json"
(cd "$tmp" && exec "$eggshade" view --scene "$tmp/coarse.json" --width 1100 --height 640) &
viewer=$!
window=""
for _ in $(seq 1 100); do window=$(xdotool search --name eggshade 2>/dev/null | head -1) && [ -n "$window" ] && break; sleep 0.1; done
[ -n "$window" ] || { echo "no viewer window"; exit 1; }
sleep 1
xdotool windowfocus --sync "$window"
xdotool mousemove --window "$window" 800 320 key --window "$window" c
sleep 1
xdotool key --window "$window" F12
for _ in $(seq 1 50); do ls "$tmp"/eggshade-*.png >/dev/null 2>&1 && break; sleep 0.1; done
sleep 0.5
cp "$(ls "$tmp"/eggshade-*.png | head -1)" "$out"
echo "wrote $out"
