#!/bin/bash
# Remakes assets/viewer.png: the real viewer under Xvfb at 1280x800 on the default scene as it
# starts (Gouraud beside Phong), saved by the viewer itself after a few frames.
# Usage: docs/make-viewer-figure.sh [PATH/TO/eggshade]   (default: build/eggshade)
set -euo pipefail
cd "$(dirname "$0")/.."
eggshade=$(realpath "${1:-build/eggshade}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
XDG_CONFIG_HOME="$tmp/config" xvfb-run -a -s "-screen 0 1280x800x24" \
  "$eggshade" view --width 1280 --height 800 --frames 4 --screenshot "$tmp/viewer.png"
convert "$tmp/viewer.png" -strip assets/viewer.png
echo "wrote assets/viewer.png"
