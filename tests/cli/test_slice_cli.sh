#!/bin/bash
# `eggshade slice` as a script calls it (docs/command-line.md): the JSON's shape and what it
# promises (a row through the brightest highlight by default, the silhouette at both ends, each
# curve named as --left and --right spell it), the plot, and the usage errors: one line, exit 2,
# no file written.
# Usage: test_slice_cli.sh PATH/TO/eggshade
source "$(dirname "$0")/cli_helpers.sh"
opts=(--width 320 --height 200 --samples 1 --subdivisions 8)

expect_exit "slice default" 0 "$EGGSHADE" slice "${opts[@]}" -o "$work/plot.png"
python3 - "$out" <<'PY' && pass || fail "slice default: $out"
import json, sys
d = json.loads(sys.argv[1])
assert (d["layout"], d["region"], d["view"], d["subdivisions"]) == ("single", 0, [0, 0, 320, 200], 8), d
assert d["from"][1] == d["to"][1] and d["from"][0] == 0 and d["to"][0] == 319, "a row across the image"
n = len(d["t"])
assert n == 320 and len(d["pixels"]) == n and d["t"][0] == 0 and d["t"][-1] == 1
for side, shading in (("left", "gouraud"), ("right", "phong"), ("reference", "phong")):
    c = d[side]
    assert c["shading"] == shading and len(c["values"]) == n and len(c["on_egg"]) == n, side
assert d["left"]["side"] == "gouraud" and d["right"]["side"] == "phong" and d["reference"]["subdivisions"] == 1024
x = d["crossings"]
assert len(x) >= 4 and x[0]["silhouette"] and x[-1]["silhouette"], x[:2]
assert all(a["t"] < b["t"] for a, b in zip(x, x[1:]))
assert all(0 <= c["along"] <= 1 and len(c["vertex_colours"]) == 2 for c in x)
# the row is the reference's brightest: its peak is on this row and above Gouraud's at N = 8
lum = lambda v: 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2]
assert max(map(lum, d["reference"]["values"])) > max(map(lum, d["left"]["values"])) + 10
PY
[[ $(identify -format "%w %h" "$work/plot.png" 2>/dev/null) == "800 400" ]] && pass || fail "the plot is not an 800x400 PNG"

expect_exit "slice a column, other sides" 0 "$EGGSHADE" slice "${opts[@]}" --from 160,0 --to 160,199 --left reference --right analytic/phong
python3 - "$out" <<'PY' && pass || fail "slice a column: $out"
import json, sys
d = json.loads(sys.argv[1])
assert d["from"] == [160, 0] and d["to"] == [160, 199] and len(d["t"]) == 200
assert d["left"]["side"] == "reference" and d["left"]["subdivisions"] == 1024
assert d["right"]["side"] == "analytic/phong" and d["right"]["shading"] == "analytic" and d["right"]["specular"] == "phong"
PY
expect_exit "slice one point" 0 "$EGGSHADE" slice "${opts[@]}" --from 160,100 --to 160,100 --channel red -o "$work/point.png"
[[ $out == *'"t":[0.0]'* && -s $work/point.png ]] && pass || fail "slice one point: ${out:0:200}"

expect_usage_error "--from alone" '^eggshade: error: --from: the line needs both --from and --to, or neither' "$EGGSHADE" slice "${opts[@]}" --from 1,2
expect_usage_error "--to alone" '^eggshade: error: --to: the line needs both' "$EGGSHADE" slice "${opts[@]}" --to 1,2
expect_usage_error "--to outside" '--to 320,10: the pixel must lie in the 320x200 image \(x 0-319, y 0-199\)' "$EGGSHADE" slice "${opts[@]}" --from 0,0 --to 320,10
for bad in "1,2,3" "0x1,2" " 1,2" "1;2" "-1,2" "1," "16384,0"; do
  expect_usage_error "--from '$bad'" 'must be X,Y: two integers 0-16383' "$EGGSHADE" slice "${opts[@]}" --from "$bad" --to 1,1
done
expect_usage_error "--channel bogus" '--channel: alpha not in \{luminance,red,green,blue\}' "$EGGSHADE" slice "${opts[@]}" --channel alpha
expect_usage_error "--output .jpg" 'must be a file name ending in .png' "$EGGSHADE" slice "${opts[@]}" -o "$work/x.jpg"
# A layout: the line lies in the image `render` would make; the egg's view it starts in is sliced
# with that view's shadings, and the JSON speaks of the image's pixels.
expect_exit "slice --layout side" 0 "$EGGSHADE" slice "${opts[@]}" --layout side --left flat --from 170,100 --to 310,100
python3 - "$out" <<'PY' && pass || fail "slice --layout side: $out"
import json, sys
d = json.loads(sys.argv[1])
assert d["layout"] == "side" and d["region"] == 1 and d["view"] == [160, 0, 160, 200], d["view"]
assert d["from"] == [170, 100] and d["pixels"][0] == [170, 100] and d["pixels"][-1] == [310, 100]
assert d["left"]["shading"] == "flat" and d["right"]["shading"] == "phong"
assert all(160 <= c["at"][0] <= 310 for c in d["crossings"])
PY
expect_usage_error "a line across both eggs" \
  '--from 10,100 --to 310,100: the line must lie in one egg.s view of the side layout \(the one it starts in: x 0-159, y 0-199\)' \
  "$EGGSHADE" slice "${opts[@]}" --layout side --from 10,100 --to 310,100
expect_exit "slice --layout diff" 0 "$EGGSHADE" slice "${opts[@]}" --layout diff --right flat
[[ $out == *'"layout":"diff"'* && $out == *'"shading":"flat"'* ]] && pass || fail "slice --layout diff: ${out:0:200}"
expect_exit "a missing scene" 1 "$EGGSHADE" slice "${opts[@]}" --scene "$work/none.json" -o "$work/none.png"
[[ ! -e $work/none.png ]] && pass || fail "a failed slice left its plot behind"
expect_exit "--output over the scene" 1 "$EGGSHADE" slice "${opts[@]}" --scene "$work/s.png" -o "$work/s.png"
[[ $(help_text=$("$EGGSHADE" slice --help); echo "$help_text" | grep -c -- '--from') -ge 1 ]] && pass || fail "slice --help names --from"

echo "cli_slice: $passed passed, $failed failed"
[[ $failed == 0 ]]
