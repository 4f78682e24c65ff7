#!/bin/sh
# Issue 14's large-N experiment: does handing the rasteriser one attribute fewer per vertex (the
# position made in the fragment shader from gl_FragCoord instead of interpolated) make N = 1024
# cheaper on llvmpipe? The shipped shaders against a --shaders directory that is them with
# phong.vert, phong.frag and flat.frag of position-from-depth/ (a cost proxy), alternately.
#   sh bench/experiments/position-from-depth.sh [build/eggshade]
# Measured here (2 cores, llvmpipe; ms a frame, medians of 3 rounds of 15 frames):
#   4x MSAA: shipped 335, 338, 280 / position from depth 343, 453, 326  (slower)
#   1 sample: shipped 104, 120, 106 / position from depth 216, 207, 221 (about 2x slower)
# So it was not adopted: at N = 1024 the rasteriser's per-triangle work is not in the varyings.
set -eu
eggshade=${1:-build/eggshade}
here=$(dirname "$0")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$here/../../shaders/"* "$dir/"
cp "$here/position-from-depth/"* "$dir/"
for samples in 4 1; do
  for round in 1 2 3; do
    for shaders in "$here/../../shaders" "$dir"; do
      printf '%s samples, round %s, %s: ' "$samples" "$round" "$shaders"
      "$eggshade" bench --subdivisions 1024 --frames 15 --samples $samples --shaders "$shaders" |
        sed 's/.*"ms_median":\([0-9.]*\).*/\1 ms/'
    done
  done
done
