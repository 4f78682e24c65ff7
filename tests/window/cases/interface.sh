# Window tests of the panel as a desktop tool's: opaque popups, and the whole interface in Polish.
# Sourced by window_cases.sh (its helpers: start_viewer, point_widget, capture, ...).

# The largest difference of two captures over X Y W H (0: the same pixels).
largest_difference() {
  "$CHECK" same "$1" "$2" $3 $4 $5 $6 1 | sed -n 's/.*max = \([0-9]*\).*/\1/p'
}

# A box shrunk by N points on every side: X Y W H N.
inset() { echo $(($1 + $5)) $(($2 + $5)) $(($3 - 2 * $5)) $(($4 - 2 * $5)); }

case_opaque_popups() {
  start_viewer
  local box open_a open_b closed_a closed_b out
  # The File menu over the panel as it starts...
  point_widget menu.file click
  wait_widget menu.file.popup >/dev/null
  # (A popup's first frame has no size yet: its box is read once the window is stable.)
  wait_settled || fail "unstable with the File menu open"
  box=$(inset $(where w:menu.file.popup) 1)
  open_a=$(capture file-menu)
  key Escape
  wait_widget_gone menu.file.popup
  wait_settled || fail "unstable after closing the File menu"
  closed_a=$(capture closed)
  # ...and over the panel with every section collapsed: other text under the same place.
  point_widget menu.view click
  point_widget menu.collapse_all_sections click
  wait_widget_gone menu.collapse_all_sections
  wait_settled || fail "unstable after Collapse all"
  closed_b=$(capture collapsed)
  # Else the test could not tell an opaque menu from a see-through one.
  "$CHECK" differ "$closed_a" "$closed_b" $box 0.005 >/dev/null ||
    fail "collapsing the sections changed nothing under the File menu ($box)"
  point_widget menu.file click
  wait_widget menu.file.popup >/dev/null
  wait_settled || fail "unstable with the File menu open again"
  [ "$(inset $(where w:menu.file.popup) 1)" = "$box" ] || fail "the File menu moved"
  open_b=$(capture file-menu-collapsed)
  out=$(largest_difference "$open_a" "$open_b" $box)
  [ "$out" = 0 ] || fail "the panel's text shows through the File menu (pixels differ by up to $out over $box)"
  key Escape
  wait_widget_gone menu.file.popup
  quit_viewer
}

case_polish_panel() {
  start_viewer --lang pl --subdivisions 16
  local menu layout missing
  # Every menu open in turn, then every section, the Probe window and a solo banner, and each
  # layout: all that the panel shows goes through the message table.
  for menu in file edit view; do
    point_widget menu.$menu click
    wait_widget menu.$menu.popup >/dev/null
    sleep 0.3
    key Escape
    wait_widget_gone menu.$menu.popup
  done
  show_everything
  for layout in "layout.wipe (a divider)" "layout.difference (D)" "layout.single view"; do
    point_widget "$layout" click
    wait_settled || fail "unstable after $layout"
  done
  cp "$(capture polish)" "$WORK/polish.png"
  "$CHECK" json "$LAYOUT" /untranslated >/dev/null || fail "the layout log lists no untranslated strings"
  missing=$("$CHECK" json "$LAYOUT" /untranslated)
  [ -z "$missing" ] || fail "shown in English in the Polish panel (no entry in src/app/state/messages_pl.cpp): $missing"
  # The menus' titles are Polish on screen: the File menu is "Plik", wider than "File" is not enough
  # to tell, so the layout's title box is compared with English's in a second run below.
  local polish_title english_title
  polish_title=$(where w:menu.edit)
  quit_viewer
  start_viewer --subdivisions 16
  english_title=$(where w:menu.edit)
  [ "$polish_title" != "$english_title" ] || fail "the Edit menu's title is the same in Polish and English"
  quit_viewer
}

case_refusal_forgotten() {
  start_viewer
  # A refused value says so under its widget...
  point_widget value:egg.subdivisions click
  xdotool mousemove --window "$WID" $((WIDTH - 20)) $((HEIGHT - 20))
  xdotool type --delay 80 5000
  key Return
  wait_widget refusal >/dev/null
  # ...about the scene it was typed into: a lesson's new scene drops it.
  point_widget lesson.1 click
  wait_widget_gone refusal
  quit_viewer
}
