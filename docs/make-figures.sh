#!/bin/bash
# Regenerates the docs' figures in assets/ with eggshade itself (headless, no display needed).
# Usage: docs/make-figures.sh [PATH/TO/eggshade]   (default: build/eggshade)
set -euo pipefail
cd "$(dirname "$0")/.."
eggshade=${1:-build/eggshade}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The first thing a newcomer sees: the default scene side by side (Gouraud | Phong) and their
# difference, exactly as `eggshade render --layout side|diff` draws them at the defaults.
"$eggshade" render --layout side --output "$tmp/side.png"
convert "$tmp/side.png" -strip assets/gouraud-vs-phong.png
echo "wrote assets/gouraud-vs-phong.png"
"$eggshade" render --layout diff --output "$tmp/diff.png"
convert "$tmp/diff.png" -strip assets/difference.png
echo "wrote assets/difference.png"

# The report's Figures 1-3: the diffuse term alone, the specular term alone, the full model, close up.
echo '{"camera": {"distance": 15}}' >"$tmp/closeup.json"
terms=(--scene "$tmp/closeup.json" --width 420 --height 480 --samples 4)
for t in diffuse specular all; do
  "$eggshade" render "${terms[@]}" --terms "$t" --output "$tmp/terms-$t.png"
done
convert "$tmp/terms-diffuse.png" "$tmp/terms-specular.png" "$tmp/terms-all.png" +append -strip assets/terms.png
echo "wrote assets/terms.png"

# The exact normal (README.md): at N = 8, close up, Phong (left) and Analytic (right), Phong with
# the egg's exact normal per pixel, and under each its difference from the reference (Phong at
# N = 1024) as `render --layout diff` draws it.
echo '{"camera": {"distance": 14}, "egg": {"subdivisions": 8}}' >"$tmp/coarse.json"
for s in phong analytic; do
  "$eggshade" render --scene "$tmp/coarse.json" --shading "$s" --width 400 --height 420 --output "$tmp/$s.png"
  "$eggshade" render --scene "$tmp/coarse.json" --layout diff --left "$s" --right reference --width 400 \
    --height 420 --output "$tmp/$s-diff.png"
done
convert \( "$tmp/phong.png" "$tmp/analytic.png" +append \) \( "$tmp/phong-diff.png" "$tmp/analytic-diff.png" +append \) \
  -append -strip assets/analytic.png
echo "wrote assets/analytic.png"

# The animation (README.md): Gouraud beside Phong at N = 12, close up, the camera orbiting once
# in 30 frames at 10 fps, as `render --animate turntable` writes it (small, for the front page).
echo '{"camera": {"distance": 15}, "egg": {"subdivisions": 12}}' >"$tmp/turntable.json"
"$eggshade" render --scene "$tmp/turntable.json" --width 320 --height 180 --layout side \
  --animate turntable --frames 30 --fps 10 --output assets/turntable.gif
echo "wrote assets/turntable.gif"
