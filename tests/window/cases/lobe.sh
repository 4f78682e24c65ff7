# Window tests of the specular lobe in the Probe window (app/panel/panel_lobe.cpp): the plots are
# drawn for the probed point, follow the light selected, and show the light chosen in the window.

case_probe_lobe() {
  start_viewer --layout single
  read_layout
  read -r ex ey _ <<<"$(egg_point 0.55 0.35)"
  probe_click "$ex" "$ey"
  read -r lx ly lw lh <<<"$(wait_widget probe.lobe)"
  wait_settled || fail "unstable after the probe"
  local first second
  first=$(capture lobe-light1)
  # Phong's curve (orange), Blinn's (light blue) and the corners Gouraud lit (magenta) are drawn.
  for colour in "255 160 60 Phong" "90 200 255 Blinn" "255 80 255 corners"; do
    set -- $colour
    n=$("$CHECK" colour "$first" "$1" "$2" "$3" "$lx" "$ly" "$lw" "$lh")
    [ "$n" -ge 20 ] || fail "the lobe plot shows $n pixels of $4's colour"
  done
  # Light 2 selected: its lobe, lit from the other side, is another plot.
  xdotool mousemove --window "$WID" "$ex" "$ey"
  key 2
  second=$(wait_differ "$first" 0.01 "$lx $ly $lw $lh") || fail "selecting light 2 left the lobe as it was"
  n=$("$CHECK" colour "$second" 90 200 255 "$lx" "$ly" "$lw" "$lh")
  [ "$n" -ge 20 ] || fail "light 2's lobe shows $n pixels of Blinn's colour"
  # The Probe window's chooser: light 1 chosen while light 2 is selected plots light 1's lobe again;
  # auto goes back to the selected light's.
  wait_settled || fail "unstable after selecting light 2"
  second=$(capture lobe-light2)
  point_widget probe.lobe.light.1 click
  wait_differ "$second" 0.01 "$lx $ly $lw $lh" >/dev/null || fail "choosing light 1 left light 2's lobe"
  wait_settled || fail "unstable after choosing light 1"
  "$CHECK" same "$first" "$(capture lobe-chosen1)" $lx $ly $lw $lh 0.002 ||
    fail "light 1 chosen in the Probe window does not plot light 1's lobe"
  point_widget probe.lobe.auto click
  # The pointer leaves auto (its tooltip covers the plot) only once the click's frames are drawn:
  # Dear ImGui takes a release as a click only over the button, and a slow frame (the sanitized
  # viewer's) would otherwise see the release and the move away together.
  wait_settled || fail "unstable after clicking auto"
  xdotool mousemove --window "$WID" "$ex" "$ey"
  wait_differ "$first" 0.01 "$lx $ly $lw $lh" >/dev/null || fail "auto did not go back to the selected light's lobe"
  wait_settled || fail "unstable after choosing auto"
  "$CHECK" same "$second" "$(capture lobe-auto)" $lx $ly $lw $lh 0.002 ||
    fail "auto does not plot the selected light's (2) lobe"
  quit_viewer
}
