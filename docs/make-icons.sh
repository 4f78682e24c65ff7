#!/bin/bash
# Makes eggshade's icons in assets/icons/ from the egg itself, rendered by `eggshade render`
# (headless): PNGs of the hicolor theme's sizes and an SVG that wraps the 512-pixel one.
# The egg is rendered twice, over black and over white; where the two differ the egg only partly
# covers the pixel (anti-aliased edge), which gives the alpha channel exactly:
# black = a·egg, white = a·egg + (1 − a), so a = 1 − (white − black) and egg = black / a.
# Usage: docs/make-icons.sh [PATH/TO/eggshade]   (default: build/eggshade; needs ImageMagick)
set -euo pipefail
cd "$(dirname "$0")/.."
eggshade=${1:-build/eggshade}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
out=assets/icons
# The front page's egg: the report's material, its red and blue lights; a narrow field of view and a
# camera that frames the egg in the square.
scene='"egg": {"subdivisions": 256}, "camera": {"azimuth": 0, "elevation": 12, "distance": 21.5, "fov": 30}'
echo "{$scene, \"background\": [0, 0, 0]}" >"$tmp/black.json"
echo "{$scene, \"background\": [1, 1, 1]}" >"$tmp/white.json"
side=1024
for bg in black white; do
  "$eggshade" render --scene "$tmp/$bg.json" --width $side --height $side --samples 4 --output "$tmp/$bg.png"
done
convert "$tmp/black.png" "$tmp/white.png" -fx '1 - ((v.r - u.r) + (v.g - u.g) + (v.b - u.b)) / 3' \
  -colorspace gray "$tmp/alpha.png"
convert "$tmp/black.png" "$tmp/alpha.png" -fx 'v.r > 0 ? min(1, u / v.r) : 0' "$tmp/colour.png"
convert "$tmp/colour.png" "$tmp/alpha.png" -alpha off -compose CopyOpacity -composite "$tmp/egg.png"
# -strip: no timestamps or other metadata, so that the same render gives the same files.
for size in 16 22 24 32 48 64 128 256 512; do
  convert "$tmp/egg.png" -resize ${size}x${size} -strip "PNG32:$out/eggshade-$size.png"
done
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<!-- eggshade: the lit egg as rendered by eggshade render (docs/make-icons.sh), 512x512 -->'
  echo '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"'
  echo '     width="512" height="512" viewBox="0 0 512 512">'
  echo '  <title>eggshade</title>'
  printf '  <image width="512" height="512" xlink:href="data:image/png;base64,'
  base64 -w0 "$out/eggshade-512.png"
  echo '"/>'
  echo '</svg>'
} >"$out/eggshade.svg"
echo "wrote $(ls $out | wc -l) files in $out"
