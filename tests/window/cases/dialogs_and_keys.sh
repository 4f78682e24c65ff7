# Window tests of popups and dialogs: Esc's order, the unsaved-changes dialog, the save keys,
# one undo step for an orbit, Tab's focus, no subcommand, a recent file opened from elsewhere.

case_escape_popups() {
  start_viewer --layout single
  local start=$STABLE open closed
  # A combo's list open: Esc closes it, and only it. The language's, at the panel's top: in a
  # 700-pixel window the Material section's combos are below the panel's fold.
  point_widget language click
  open=$(wait_changed "$start" 0.002 "$PANEL") || fail "clicking the language combo showed no list"
  key Escape
  closed=$(wait_changed "$open" 0.002 "$PANEL") || fail "Esc did not close the combo's list"
  kill -0 "$PID" 2>/dev/null || fail "Esc with a combo open quit the viewer"
  "$CHECK" same "$start" "$closed" $SCENE 0 || fail "closing the combo changed the scene"
  # A menu open: the same.
  point_widget menu.view click
  wait_widget menu.expand_all_sections >/dev/null
  key Escape
  wait_widget_gone menu.expand_all_sections
  sleep 0.5
  kill -0 "$PID" 2>/dev/null || fail "Esc with a menu open quit the viewer"
  # A text edit (the path field, O): Esc ends the edit first.
  key o
  wait_differ "$closed" 0.0005 "$PANEL" >/dev/null || fail "O did not focus the path field"
  key Escape
  sleep 1
  kill -0 "$PID" 2>/dev/null || fail "Esc in a text field quit the viewer"
  # Nothing open: Esc does nothing; Ctrl+Q (nothing unsaved) quits at once.
  key Escape
  sleep 1
  kill -0 "$PID" 2>/dev/null || fail "Esc with nothing open quit the viewer"
  key ctrl+q
  wait_exit
}

case_unsaved_dialog() {
  start_viewer --layout single --subdivisions 16
  local start=$STABLE edited hidden dialog cancelled
  drag 3 $(egg_point 0.3 0.5) $(egg_point 0.7 0.3)  # a light moved: the work, unsaved
  wait_title "eggshade - default scene *"
  edited=$(wait_changed "$start" 0.003) || fail "the light drag did not change the egg"
  key h  # the panel hidden: the dialog must show anyway
  hidden=$(wait_changed "$edited" 0.1 "$PANEL") || fail "H did not hide the panel"
  where panel >/dev/null && fail "the viewer says it still shows the panel"
  key ctrl+q
  # (wait_differ: a modal dialog dims the whole window, so the background is nowhere to be seen)
  dialog=$(wait_differ "$hidden" 0.01 "0 0 $WIDTH $HEIGHT") || fail "Ctrl+Q with unsaved changes showed nothing"
  where dialog >/dev/null || fail "the viewer says it shows no dialog"
  kill -0 "$PID" 2>/dev/null || fail "Ctrl+Q with unsaved changes quit the viewer"
  # Esc again is the dialog's Cancel: the dialog goes, the viewer stays, the scene is still unsaved.
  key Escape
  cancelled=$(wait_changed "$dialog" 0.01 "0 0 $WIDTH $HEIGHT") || fail "Esc did not close the dialog"
  "$CHECK" same "$hidden" "$cancelled" 0 0 $WIDTH $HEIGHT 0 || fail "cancelling left something on screen"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene *" ] || fail "cancelling changed the title"
  # The window's close button asks the same; "Quit without saving" quits.
  "$CLOSE" "$WID" || fail "could not send WM_DELETE_WINDOW"
  wait_differ "$cancelled" 0.01 "0 0 $WIDTH $HEIGHT" >/dev/null || fail "the close button showed no dialog"
  kill -0 "$PID" 2>/dev/null || fail "the close button quit with unsaved changes"
  point_widget dialog.discard click
  wait_exit
  [ -z "$(ls -A "$WORK/cwd")" ] || fail "quitting without saving wrote $(ls "$WORK/cwd")"
}

case_save_keys() {
  "$EGGSHADE" scene >"$WORK/cwd/egg.json"
  start_viewer --layout single --scene egg.json
  [ "$(xdotool getwindowname "$WID")" = "eggshade - egg.json" ] || fail "title $(xdotool getwindowname "$WID")"
  key g  # the view: no mark, but saved with the scene
  drag 3 $(egg_point 0.3 0.5) $(egg_point 0.7 0.3)  # a light moved: the work
  wait_title "eggshade - egg.json *"
  key ctrl+s
  wait_title "eggshade - egg.json"
  grep -q '"shading": "gouraud"' "$WORK/cwd/egg.json" || fail "Ctrl+S did not write the shading: $(head -5 "$WORK/cwd/egg.json")"
  [ "$("$CHECK" json "$WORK/cwd/egg.json" /lights/0/azimuth)" != -45 ] || fail "Ctrl+S did not write the light's move"
  wait_toast "saved egg.json"
  # The unsaved mark follows undo and redo: back past the save, then forward to it.
  key ctrl+z
  wait_title "eggshade - egg.json *"
  key ctrl+shift+z
  wait_title "eggshade - egg.json"
  [ -z "$(ls -A "$WORK/cwd" | grep -v '^egg.json$')" ] || fail "files left beside the scene: $(ls -A "$WORK/cwd")"
  quit_viewer
}

case_undo_orbit() {
  start_viewer --layout single --subdivisions 16
  local first=$STABLE orbited undone redone
  drag 1 $(egg_point 0.5 0.4) $(egg_point 1.0 0.7)
  orbited=$(wait_changed "$first" 0.05) || fail "the orbit did not change the view"
  # The view is an undo step but no unsaved mark (docs/viewer.md "What counts as unsaved").
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] || fail "the orbit marked the scene unsaved"
  key ctrl+z
  wait_toast "undo: camera"
  wait_no_toasts
  undone=$(wait_stable) || fail "unstable after Ctrl+Z"
  # The same scene to the last bit: the same image, not one pixel differs.
  "$CHECK" same "$first" "$undone" $SCENE 0 || fail "Ctrl+Z after an orbit did not give back the first image"
  key ctrl+shift+z
  wait_toast "redo: camera"
  wait_no_toasts
  redone=$(wait_stable) || fail "unstable after Ctrl+Shift+Z"
  "$CHECK" same "$orbited" "$redone" $SCENE 0 || fail "Ctrl+Shift+Z did not give back the orbit"
  quit_viewer
}

case_tab_focus() {
  start_viewer --layout single --subdivisions 16
  local start=$STABLE wire flat
  # The pointer over the scene: Tab must not reach into the panel, so W and F still work.
  xdotool mousemove --window "$WID" $(egg_point 1.2 0.5)
  sleep 0.5
  key Tab
  sleep 0.5
  key w
  wire=$(wait_changed "$start" 0.01) || fail "W after Tab did not show the wireframe"
  key f
  flat=$(wait_changed "$wire" 0.003) || fail "F after Tab did not change the shading"
  quit_viewer
}

case_no_subcommand() {
  printf '{"lights":[{"diffuse":[0,1,0]}]}\n' >"$WORK/cwd/green.json"
  SUBCOMMAND="" start_viewer --layout single --scene green.json
  [ "$(xdotool getwindowname "$WID")" = "eggshade - green.json" ] || fail "eggshade --scene F: title $(xdotool getwindowname "$WID")"
  local r g b
  read -r r g b < <("$CHECK" pixel "$STABLE" $(egg_point 0.35 0.45))
  [ "$g" -gt $((r + 40)) ] && [ "$g" -gt $((b + 40)) ] || fail "the scene file's green light is not shown ($r,$g,$b)"
  quit_viewer
}

case_recent_elsewhere() {
  mkdir -p "$WORK/cwd/a" "$WORK/cwd/b"
  printf '{"lights":[{"diffuse":[0,1,0]}]}\n' >"$WORK/cwd/a/green.json"
  CWD=$WORK/cwd/a start_viewer --layout single --scene green.json  # a path relative to where it was started
  quit_viewer
  grep -qx "$WORK/cwd/a/green.json" "$WORK/config/eggshade/recent-scenes.txt" ||
    fail "the recent file is not kept as an absolute path: $(cat "$WORK/config/eggshade/recent-scenes.txt")"
  # From another working directory: File > Open Recent > the file, one click.
  CWD=$WORK/cwd/b start_viewer --layout single
  local start=$STABLE
  point_widget menu.file click
  point_widget menu.open_recent
  point_widget recent.0 click
  wait_title "eggshade - green.json"
  wait_changed "$start" 0.01 >/dev/null || fail "opening the recent file did not change the egg"
  quit_viewer
}
