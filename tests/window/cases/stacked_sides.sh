# Side by side in a tall window: the halves stand one above the other (core/frame_plan.cpp), and
# G, P and F change the egg under the pointer, found in the frame's plan as the probe and the
# light markers find theirs (FramePlan::regionAt), not by the pointer's x.
case_stacked_side_keys() {
  WIDTH=760 HEIGHT=1040
  start_viewer --layout side --left gouraud --right phong
  local e0 e1 x0 y0 w0 h0 x1 y1 w1 h1
  e0=$(where egg0) && e1=$(where egg1) || fail "the viewer shows no two eggs: $(cat "$LAYOUT")"
  read -r x0 y0 w0 h0 <<<"$e0"
  read -r x1 y1 w1 h1 <<<"$e1"
  [ $((y0 + h0)) -le "$y1" ] || fail "in a tall window the eggs are not one above the other: $e0 and $e1"
  # Left of the scene area's middle column, where the pointer's x alone would say "the left side".
  # (The X server delivers the motion before the key: the viewer handles them in that order.)
  xdotool mousemove --window "$WID" $(egg_point 0.3 0.5 egg1)
  key g
  local gouraud
  gouraud=$(wait_changed "$STABLE" 0.01 "$e1") || fail "G over the lower egg did not change it"
  "$CHECK" same "$STABLE" "$gouraud" $e0 0.001 || fail "G over the lower egg changed the upper one"
  # And the upper egg, right of the middle column.
  xdotool mousemove --window "$WID" $(egg_point 0.7 0.5 egg0)
  key f
  local flat
  flat=$(wait_changed "$gouraud" 0.01 "$e0") || fail "F over the upper egg did not change it"
  "$CHECK" same "$gouraud" "$flat" $e1 0.001 || fail "F over the upper egg changed the lower one"
  quit_viewer
}
