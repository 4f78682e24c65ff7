# Window tests of opening scenes (a bad one keeps the old), a window that survives resizes, the
# egg's framing, and the comparison's layouts: side by side and the difference.

# open_by_path FROM NAME [MIN REGION]: opens NAME through the Scene section's path field (O, type,
# Enter) from the capture FROM; prints the capture once REGION (the panel) differs by MIN.
open_by_path() {
  local from=$1 name=$2 min=${3:-0.002} region=${4:-$PANEL} focused typed answered rc
  key o
  focused=$(wait_differ "$from" 0.0005 "$PANEL") || fail "O did not focus the path field"
  xdotool type --delay 40 "$name"
  typed=$(wait_differ "$focused" 0.0005 "$PANEL") || fail "typing $name showed nothing"
  # Dear ImGui 1.86 reads Enter as a key held during a frame: held until the panel answers.
  xdotool keydown Return
  answered=$(wait_differ "$typed" "$min" "$region")
  rc=$?
  xdotool keyup Return
  [ $rc -eq 0 ] || fail "opening $name showed nothing"
  echo "$answered"
}

case_open_bad_scene() {
  printf '{"lights":[{"attenuation":{"linear":-1}}]}\n' >"$WORK/cwd/bad.json"
  printf '{"lights":[{"diffuse":[0,1,0]}]}\n' >"$WORK/cwd/good.json"
  start_viewer --layout single
  local start=$STABLE failed opened
  # O opens the Scene section and focuses its path field (all selected: typing replaces it).
  failed=$(open_by_path "$start" bad.json) || exit 1
  "$CHECK" same "$start" "$failed" $EGG 0.001 || fail "a failed Open changed the scene"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] ||
    fail "a failed Open changed the title: $(xdotool getwindowname "$WID")"
  kill -0 "$PID" 2>/dev/null || fail "the viewer exited on a bad scene file"
  "$CHECK" differ "$start" "$failed" $PANEL 0.002 >/dev/null || fail "no message in the panel"
  # The same field opens a good file: the path works, so the bad file's refusal was the check.
  failed=$(wait_stable) || fail "unstable after the failed Open"  # the field is inactive again
  opened=$(open_by_path "$failed" good.json 0.05 "$EGG") || exit 1
  [ "$(xdotool getwindowname "$WID")" = "eggshade - good.json" ] ||
    fail "after opening good.json the title is $(xdotool getwindowname "$WID")"
  quit_viewer
}

case_window_survival() {
  start_viewer --layout single
  local start=$STABLE now size root
  # Rapid resizes, down to tiny and up past the start, with no pause between them.
  for size in "400 300" "1200 780" "220 160" "640 480" "1000 300" "300 700" "1100 760" "$WIDTH $HEIGHT"; do
    xdotool windowsize "$WID" $size
  done
  now=$(wait_stable) || fail "no stable image after the resizes"
  "$CHECK" same "$start" "$now" 0 0 $WIDTH $HEIGHT 0.01 || fail "after the resizes the window differs from the start"
  # Minimise and restore. Xvfb runs no window manager, so xdotool windowminimize (a request to
  # the WM) is a no-op here; unmapping the window is what iconifying does to it in X.
  # (Each --sync wait is bounded: xdotool's own gives up after 15 s, `timeout` after 30.)
  xdotool windowminimize "$WID" 2>/dev/null || true
  timeout 30 xdotool windowunmap --sync "$WID" || fail "xdotool windowunmap --sync did not return"
  timeout 30 xdotool windowmap --sync "$WID" || fail "xdotool windowmap --sync did not return"
  timeout 30 xdotool windowfocus --sync "$WID" 2>/dev/null || true
  now=$(wait_stable) || fail "no stable image after unmap/map"
  kill -0 "$PID" 2>/dev/null || fail "the viewer died on unmap/map"
  # Focus lost (to the root window) and regained: input works again.
  root=$(xdotool search --maxdepth 0 --name '' | head -1)
  timeout 30 xdotool windowfocus "$root" 2>/dev/null || true
  timeout 30 xdotool windowfocus --sync "$WID" 2>/dev/null || true
  local shaded
  shaded=$now
  key t  # terms: ambient only, a large change
  now=$(wait_changed "$shaded" 0.05) || fail "T ignored after the focus came back"
  quit_viewer
}

# The framing: the egg is centred in the area beside the panel and never drawn under it, at
# 1280x800 and 900x600, zoomed in too.
case_framing() {
  local size
  for size in "1280 800" "900 600"; do
    read -r WIDTH HEIGHT <<<"$size"
    rm -f "$LAYOUT"
    start_viewer --layout single
    local panel_right egg_left gap
    read -r px _ pw _ <<<"$(where panel)"
    read -r egg_left _ _ _ <<<"$(where egg)"
    panel_right=$((px + pw))
    [ "$egg_left" -ge "$panel_right" ] || fail "$size: the egg (from x $egg_left) reaches under the panel (to x $panel_right)"
    # Zoomed in, the egg is larger than the area: it is cut at the area's edge, not drawn on.
    xdotool mousemove --window "$WID" $(egg_point 0.5 0.5)
    xdotool click --repeat 8 --delay 60 4
    local zoomed
    zoomed=$(wait_changed "$STABLE" 0.05 "$SCENE") || fail "$size: zooming did not change the view"
    read -r sx _ _ _ <<<"$(where free)"
    # The gap between the panel and the scene area shows no egg pixel (only the background).
    gap=$("$CHECK" coverage "$zoomed" "$panel_right" 0 $((sx - panel_right > 2 ? sx - panel_right - 1 : 1)) "$HEIGHT")
    [ "$gap" -eq 0 ] || fail "$size: zoomed in, $gap egg pixels between the panel and the scene area"
    quit_viewer
    WID=""
  done
}

# C: two whole eggs of the same size, each with both lights' highlights; G over the left egg
# changes the left egg only.
case_side_by_side() {
  WIDTH=1280 HEIGHT=800
  start_viewer --layout single
  key c
  local side
  side=$(wait_changed "$STABLE" 0.05 "$SCENE") || fail "C did not change the view"
  read_layout
  local e0 e1 x0 y0 w0 h0 x1 y1 w1 h1
  e0=$(where egg0) && e1=$(where egg1) || fail "C: the viewer shows no two eggs: $(cat "$LAYOUT")"
  read -r x0 y0 w0 h0 <<<"$e0"
  read -r x1 y1 w1 h1 <<<"$e1"
  [ $((w0 - w1)) -ge -1 ] && [ $((w0 - w1)) -le 1 ] && [ $((h0 - h1)) -ge -1 ] && [ $((h0 - h1)) -le 1 ] ||
    fail "the two eggs differ in size: $e0 vs $e1"
  [ $((x0 + w0)) -le "$x1" ] || [ $((y0 + h0)) -le "$y1" ] || fail "the two eggs overlap: $e0 and $e1"
  local box red blue
  for box in "$e0" "$e1"; do
    read -r red blue < <("$CHECK" centroid "$side" $box)
    awk -v r="$red" -v b="$blue" 'BEGIN { exit !(r > 0 && b > 0 && r < b) }' ||
      fail "an egg ($box) without both lights, red left of blue (red x $red, blue x $blue)"
    [ "$("$CHECK" highlights "$side" $box)" -gt 30 ] || fail "no highlight in the egg at $box"
  done
  xdotool mousemove --window "$WID" $(egg_point 0.5 0.5 egg0)
  sleep 0.2
  key f
  local flat
  flat=$(wait_changed "$side" 0.01 "$e0") || fail "F over the left egg did not change it"
  "$CHECK" same "$side" "$flat" $e1 0.001 || fail "F over the left egg changed the right one"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] ||
    fail "a side's shading marked the scene unsaved: $(xdotool getwindowname "$WID")"
  quit_viewer
}

# D: the heat map of |left - right| and its numbers, against the difference of two `render` images.
case_difference() {
  start_viewer --layout single
  key d
  local heat
  heat=$(wait_changed "$STABLE" 0.05 "$SCENE") || fail "D did not change the view"
  read_layout
  local ax ay aw ah
  read -r ax ay aw ah <<<"$(python3 -c 'import json,sys; a=json.load(open(sys.argv[1]))["scene_area"]; print(*[round(v) for v in a])' "$LAYOUT")"
  local r=(--width "$aw" --height "$ah" --samples 4)
  "$EGGSHADE" render "${r[@]}" --shading gouraud -o "$WORK/left.png" &&
    "$EGGSHADE" render "${r[@]}" --shading phong -o "$WORK/right.png" &&
    printf '{"background":[0,0,0]}' >"$WORK/black.json" && printf '{"background":[1,1,1]}' >"$WORK/white.json" &&
    "$EGGSHADE" render "${r[@]}" --scene "$WORK/black.json" -o "$WORK/on-black.png" &&
    "$EGGSHADE" render "${r[@]}" --scene "$WORK/white.json" -o "$WORK/on-white.png" || fail "render failed"
  "$CHECK" heat "$WORK/left.png" "$WORK/right.png" 4 $WIDTH $HEIGHT "$ax" "$ay" "$WORK/heat.png"
  # The heat map shown is the documented scale of the two renders (overlays and labels aside:
  # compared over the egg's box).
  "$CHECK" same "$heat" "$WORK/heat.png" $EGGBOX 0.005 || fail "the heat map differs from |render left - render right|"
  local expected shown
  expected=$("$CHECK" diffstats "$WORK/left.png" "$WORK/right.png" "$WORK/on-black.png" "$WORK/on-white.png")
  shown=$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1]))["difference"]; print(d["egg_pixels"], d["mean"], d["max"], d["share_over_4"], d["share_over_16"])' "$LAYOUT")
  python3 - "$expected" "$shown" <<'PY' || fail "the numbers shown ($shown) differ from the renders' ($expected)"
import sys
e = [float(v) for v in sys.argv[1].split()]
s = [float(v) for v in sys.argv[2].split()]
ok = abs(e[0] - s[0]) <= 0.005 * e[0] and abs(e[1] - s[1]) <= 0.05 and e[2] == s[2] \
    and abs(e[3] - s[3]) <= 0.002 and abs(e[4] - s[4]) <= 0.002
print("expected", e, "shown", s)
sys.exit(0 if ok else 1)
PY
  quit_viewer
}
