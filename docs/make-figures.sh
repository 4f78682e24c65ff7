#!/bin/bash
# Regenerates the README's figures in assets/ with eggshade itself (headless, no display needed).
# Usage: docs/make-figures.sh [PATH/TO/eggshade]   (default: build/eggshade)
set -euo pipefail
cd "$(dirname "$0")/.."
eggshade=${1:-build/eggshade}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The lab's lesson: on a coarse mesh (N = 12) Gouraud loses the highlights that Phong keeps.
echo '{"camera": {"distance": 15}}' >"$tmp/closeup.json"
common=(--scene "$tmp/closeup.json" --subdivisions 12 --width 560 --height 480 --samples 4)
"$eggshade" render "${common[@]}" --shading gouraud --output "$tmp/gouraud.png"
"$eggshade" render "${common[@]}" --shading phong --output "$tmp/phong.png"
convert "$tmp/gouraud.png" "$tmp/phong.png" +append -strip assets/gouraud-vs-phong.png
echo "wrote assets/gouraud-vs-phong.png"

# The report's Figures 1-3: the diffuse term alone, the specular term alone, the full model.
terms=(--scene "$tmp/closeup.json" --width 420 --height 480 --samples 4)
for t in diffuse specular all; do
  "$eggshade" render "${terms[@]}" --terms "$t" --output "$tmp/terms-$t.png"
done
convert "$tmp/terms-diffuse.png" "$tmp/terms-specular.png" "$tmp/terms-all.png" +append -strip assets/terms.png
echo "wrote assets/terms.png"
