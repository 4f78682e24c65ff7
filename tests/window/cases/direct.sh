# Window cases of direct manipulation and overlays (docs/viewer.md): who owns a press, a
# light's marker grabbed with the left button, the arrows for lights out of view, the Probe window
# that does not move the egg. Sourced by window_cases.sh (its helpers).

# One value of the layout log (a JSON pointer), waiting until the viewer has written it.
layout_value() {
  local deadline=$((SECONDS + TIMEOUT)) value
  until value=$("$CHECK" json "$LAYOUT" "$1" 2>/dev/null); do
    [ $SECONDS -gt $deadline ] && fail "the layout log has no $1"
    sleep 0.2
  done
  echo "$value"
}

# Waits until the layout value at POINTER differs from OLD; prints the new one.
wait_layout_changed() {
  local deadline=$((SECONDS + TIMEOUT)) value
  while value=$("$CHECK" json "$LAYOUT" "$1" 2>/dev/null) && [ "$value" = "$2" ]; do
    [ $SECONDS -gt $deadline ] && fail "$1 stayed $2"
    sleep 0.2
  done
  echo "$value"
}

# A drag with no pause at all between the move, the press, the steps and the release: xdotool's
# events reach the viewer before it draws a frame, so the owner of the press can only come from
# the press's own position (docs/robustness.md).
quick_drag() {  # X0 Y0 X1 Y1
  xdotool mousemove --window "$WID" "$1" "$2" mousedown 1 \
    mousemove --window "$WID" $(((3 * $1 + $3) / 4)) $(((3 * $2 + $4) / 4)) \
    mousemove --window "$WID" $((($1 + $3) / 2)) $((($2 + $4) / 2)) \
    mousemove --window "$WID" "$3" "$4" mouseup 1
}

case_drag_no_delay() {
  start_viewer --layout single --subdivisions 16
  local start=$STABLE after k
  # From the scene onto a label of the panel and straight back: the press on the panel, the drag
  # ending over the egg. Several times, so that a frame falling between the events by chance
  # cannot make it pass.
  for k in 1 2 3; do
    xdotool mousemove --window "$WID" $(egg_point 0.5 0.5)
    quick_drag $(panel_point 112 332) $(egg_point 1.3 1.0)
  done
  after=$(wait_stable) || fail "unstable after the quick drags from the panel"
  "$CHECK" same "$start" "$after" $SCENE 0.0005 || fail "a drag starting on the panel moved the view (no delay)"
  # The other way: from the panel onto the egg and pressed at once: that press is the scene's.
  xdotool mousemove --window "$WID" $(panel_point 112 332)
  quick_drag $(egg_point 0.5 0.4) $(egg_point 1.0 0.6)
  wait_changed "$after" 0.05 >/dev/null || fail "a drag pressed on the egg right after the panel did not orbit"
  quit_viewer
}

case_marker_drag() {
  start_viewer --layout single --subdivisions 16
  local x y az0 el0 other0 az1 before hover
  # Light 0's marker, as the viewer says it drew it.
  [ "$(layout_value /markers/0/light)" = 0 ] || fail "the first marker is not light 0's: $(cat "$LAYOUT")"
  x=$(layout_value /markers/0/x) y=$(layout_value /markers/0/y)
  x=${x%.*} y=${y%.*}
  az0=$(layout_value /lights/0/azimuth) el0=$(layout_value /lights/0/elevation)
  other0=$(layout_value /lights/1/azimuth)
  # The marker under the pointer lights up (its rim): the pixels around it change.
  before=$(capture before-hover)
  xdotool mousemove --window "$WID" "$x" "$y"
  hover=$(wait_changed "$before" 0.05 "$((x - 12)) $((y - 12)) 24 24") || fail "the marker under the pointer did not highlight"
  # A left drag from the marker moves that light (and only it), not the camera, and the marker
  # stays under the pointer.
  drag 1 "$x" "$y" $((x + 200)) $((y - 60))
  wait_layout_changed /lights/0/azimuth "$az0" >/dev/null
  wait_settled || fail "unstable after the marker drag"
  az1=$(layout_value /lights/0/azimuth)
  awk -v a="$az0" -v b="$az1" 'BEGIN { exit !(b > a + 20) }' || fail "dragging light 0's marker right: azimuth $az0 -> $az1"
  [ "$(layout_value /lights/0/elevation)" != "$el0" ] || fail "dragging light 0's marker up left its elevation at $el0"
  [ "$(layout_value /lights/1/azimuth)" = "$other0" ] || fail "dragging light 0's marker moved light 1"
  local mx my
  mx=$(layout_value /markers/0/x) my=$(layout_value /markers/0/y)
  awk -v mx="$mx" -v my="$my" -v x=$((x + 200)) -v y=$((y - 60)) \
    'BEGIN { exit !((mx - x) ^ 2 + (my - y) ^ 2 < 4 * 4) }' ||
    fail "the marker ($mx, $my) did not stay under the pointer ($((x + 200)), $((y - 60)))"
  # A left drag elsewhere still orbits, and moves no light.
  local lit
  lit=$(wait_stable) || fail "unstable after the marker drag"
  [ "$(layout_value /lights/0/azimuth)" = "$az1" ] || fail "light 0 still moving after the drag"
  drag 1 $(egg_point 0.5 0.5) $(egg_point 0.9 0.6)
  wait_changed "$lit" 0.05 >/dev/null || fail "a left drag on the egg did not orbit"
  [ "$(layout_value /lights/0/azimuth)" = "$az1" ] || fail "a left drag on the egg moved light 0"
  quit_viewer
}

case_wipe_arrows() {
  # Both default lights are in view: a wipe shows their markers and no arrow in either half.
  start_viewer --layout wipe
  [ -z "$(layout_value /arrows)" ] || fail "the wipe draws arrows for lights in view: $(layout_value /arrows)"
  [ "$(layout_value /markers | wc -l)" -eq 2 ] || fail "the wipe shows $(layout_value /markers | wc -l) markers, want 2"
  quit_viewer
  # A red light behind the camera, up and to the left (eye space x < 0, y > 0): its arrow points
  # up and left, towards it, not down and right where the perspective divide mirrors it.
  printf '{"lights":[{"diffuse":[1,0,0],"azimuth":-10,"elevation":25,"distance":60},{"diffuse":[0,0,1]}]}\n' \
    >"$WORK/cwd/behind.json"
  start_viewer --layout single --scene behind.json
  [ "$(layout_value /arrows/0/light)" = 0 ] || fail "no arrow for the light behind the camera: $(cat "$LAYOUT")"
  local dx dy x y
  dx=$(layout_value /arrows/0/dx) dy=$(layout_value /arrows/0/dy)
  x=$(layout_value /arrows/0/x) y=$(layout_value /arrows/0/y)
  awk -v dx="$dx" -v dy="$dy" 'BEGIN { exit !(dx < -0.2 && dy < -0.2) }' ||
    fail "the arrow for a light behind and up-left points ($dx, $dy), want up and left"
  # Drawn where it says: the arrow's red pixels near its tip, in the upper left of the scene.
  local scene_x scene_y scene_w scene_h
  read -r scene_x scene_y scene_w scene_h <<<"$SCENE"
  awk -v x="$x" -v y="$y" -v sx="$scene_x" -v sw="$scene_w" -v h=$HEIGHT \
    'BEGIN { exit !(x < sx + sw / 2 && y < h / 2) }' || fail "the arrow's tip ($x, $y) is not in the upper left"
  [ "$(layout_value /markers | wc -l)" -eq 1 ] || fail "want one marker (the blue light's): $(layout_value /markers)"
  quit_viewer
}

case_probe_keeps_egg() {
  start_viewer --layout single --subdivisions 16
  local egg_before egg_after pt deadline
  egg_before=$(where egg)
  pt=$(egg_point 0.6 0.4)
  probe_click $pt
  deadline=$((SECONDS + TIMEOUT))
  until where probe_window >/dev/null; do
    [ $SECONDS -gt $deadline ] && fail "the probe click at $pt showed no Probe window"
    sleep 0.2
  done
  wait_settled || fail "unstable after the probe opened"
  egg_after=$(where egg)
  [ "$egg_before" = "$egg_after" ] || fail "opening the Probe window moved the egg ($egg_before -> $egg_after)"
  # Once the pointer is over the panel, the egg is framed beside the Probe window.
  xdotool mousemove --window "$WID" $(panel_point 112 10)
  local probe_x x y w h
  probe_x=$("$CHECK" json "$LAYOUT" /probe_window/0)
  deadline=$((SECONDS + TIMEOUT))
  while read -r x y w h <<<"$(where egg)" && awk -v r=$((x + w)) -v p="$probe_x" 'BEGIN { exit !(r > p) }'; do
    [ $SECONDS -gt $deadline ] && fail "the egg ($(where egg)) was not framed beside the Probe window (x $probe_x)"
    sleep 0.2
  done
  quit_viewer
}
