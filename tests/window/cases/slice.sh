# Window tests of the intensity slice (app/panel/panel_slice.cpp, docs/viewer.md "Teaching tools"): a
# Shift+drag across an egg draws the line on both eggs and the Slice window's plot of the two
# sides and the reference; a Shift+click elsewhere gives another line and another plot.

case_slice_drawn() {
  start_viewer --subdivisions 8
  read_layout
  local x0 y0 x1 y1
  read -r x0 y0 <<<"$(egg_point 0.05 0.45 egg0)"
  read -r x1 y1 <<<"$(egg_point 0.95 0.5 egg0)"
  xdotool keydown shift
  drag 1 "$x0" "$y0" "$x1" "$y1"
  xdotool keyup shift
  read -r px py pw ph <<<"$(wait_widget slice.plot)"
  wait_settled || fail "unstable after drawing the slice"
  local first n
  first=$(capture slice-first)
  # The plot: the left side (Gouraud, orange), the right (Phong, blue), the reference (white).
  for colour in "255 150 40 left" "70 170 255 right" "235 235 235 reference"; do
    set -- $colour
    n=$("$CHECK" colour "$first" "$1" "$2" "$3" "$px" "$py" "$pw" "$ph")
    [ "$n" -ge 40 ] || fail "the slice plot shows $n pixels of the $4 curve's colour"
  done
  # The line, yellow, over each egg.
  for egg in egg0 egg1; do
    read -r ex ey ew eh <<<"$(where "$egg")"
    n=$("$CHECK" colour "$first" 255 255 90 "$ex" "$ey" "$ew" "$eh")
    [ "$n" -ge 60 ] || fail "the slice's line shows $n yellow pixels on $egg"
  done
  # The rest of the window never shows it: none in the panel.
  read -r ax ay aw ah <<<"$PANEL"
  n=$("$CHECK" colour "$first" 255 255 90 "$ax" "$ay" "$aw" "$ah")
  [ "$n" -le 5 ] || fail "the slice's yellow shows in the panel ($n pixels)"
  # A Shift+click low on the egg: the row through it, another plot.
  read -r x0 y0 <<<"$(egg_point 0.5 0.75 egg0)"
  xdotool mousemove --window "$WID" "$x0" "$y0" keydown shift click 1 keyup shift
  wait_differ "$first" 0.02 "$px $py $pw $ph" >/dev/null || fail "a Shift+click left the slice's plot as it was"
  quit_viewer
}
