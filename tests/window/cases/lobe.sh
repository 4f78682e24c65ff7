# Window tests of the specular lobe in the Probe window (app/panel/panel_lobe.cpp): the plots are
# drawn for the probed point, and follow the light selected.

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
  quit_viewer
}
