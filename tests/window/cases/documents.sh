# Window cases: the user's scene and a lesson are different documents, and the view does not mark
# the scene unsaved (docs/viewer.md "Your scene and the lessons", "What counts as unsaved").

# Waits until the window's title contains TEXT.
wait_title_has() {
  local deadline=$((SECONDS + TIMEOUT))
  until xdotool getwindowname "$WID" 2>/dev/null | grep -qF -- "$1"; do
    [ $SECONDS -gt $deadline ] && fail "the title is '$(xdotool getwindowname "$WID")', want it to contain '$1'"
    sleep 0.2
  done
}

# The viewer's pid has gone, without ever showing the unsaved-changes dialog.
wait_exit_without_dialog() {
  local deadline=$((SECONDS + TIMEOUT))
  while kill -0 "$PID" 2>/dev/null; do
    where dialog >/dev/null 2>&1 && fail "the unsaved-changes dialog was shown"
    [ $SECONDS -gt $deadline ] && fail "the viewer did not quit"
    sleep 0.2
  done
  wait_exit
}

case_lesson_save_keeps_mine() {
  "$EGGSHADE" scene >"$WORK/cwd/mine.json"
  cp "$WORK/cwd/mine.json" "$WORK/mine.orig"
  start_viewer --scene mine.json
  point_widget lesson.4 click
  wait_title_has "lesson 4"
  wait_stable >/dev/null || fail "unstable after starting lesson 4"
  # Ctrl+S in a lesson: the browser, to save a copy under a new name; mine.json untouched.
  key ctrl+s
  wait_widget browser.accept >/dev/null
  capture lesson-copy-browser >/dev/null
  cmp -s "$WORK/cwd/mine.json" "$WORK/mine.orig" || fail "Ctrl+S in a lesson changed mine.json"
  # Choosing mine.json itself is refused inside the dialog, which stays open.
  point_widget browser.mine.json click
  point_widget browser.accept click
  sleep 1
  where w:browser.accept >/dev/null || fail "the browser closed on mine.json"
  capture lesson-copy-refused >/dev/null
  cmp -s "$WORK/cwd/mine.json" "$WORK/mine.orig" || fail "the lesson's copy was written over mine.json"
  point_widget browser.cancel click
  wait_widget_gone browser.accept
  # Again, with the name proposed: lesson-4.json holds the lesson's scene (N = 8).
  key ctrl+s
  point_widget browser.accept click
  wait_toast "saved a copy of the lesson's scene"
  [ "$("$CHECK" json "$WORK/cwd/lesson-4.json" /egg/subdivisions)" = 8 ] ||
    fail "lesson-4.json is not lesson 4's scene: $(head -c 300 "$WORK/cwd/lesson-4.json")"
  cmp -s "$WORK/cwd/mine.json" "$WORK/mine.orig" || fail "saving the lesson's copy changed mine.json"
  wait_title_has "eggshade - mine.json - lesson 4"
  quit_viewer
  cmp -s "$WORK/cwd/mine.json" "$WORK/mine.orig" || fail "mine.json changed by the end"
}

case_lesson_quit_saves_mine() {
  "$EGGSHADE" scene >"$WORK/cwd/mine.json"
  start_viewer --layout single --scene mine.json
  local start=$STABLE moved
  # The user's edit: F (the view, saved with it) and a light moved (the work: now unsaved).
  xdotool mousemove --window "$WID" $(egg_point 0.5 0.5)
  key f
  drag 3 $(egg_point 0.3 0.5) $(egg_point 0.7 0.3)
  wait_title "eggshade - mine.json *"
  moved=$(wait_changed "$start" 0.01) || fail "the light drag did not change the egg"
  point_widget lesson.1 click
  wait_title_has "lesson 1"
  wait_stable >/dev/null || fail "unstable after starting lesson 1"
  key ctrl+q
  wait_widget dialog.save >/dev/null
  wait_settled || fail "the dialog never settled"
  capture lesson-quit-dialog >/dev/null
  point_widget dialog.save click
  wait_exit
  # mine.json holds the user's edit, not lesson 1's scene.
  local shading azimuth
  shading=$("$CHECK" json "$WORK/cwd/mine.json" /shading)
  azimuth=$("$CHECK" json "$WORK/cwd/mine.json" /lights/0/azimuth)
  [ "$shading" = flat ] || fail "mine.json's shading is $shading, not the user's flat"
  [ "$azimuth" != -45 ] || fail "mine.json's light 0 is not where the user moved it"
  "$EGGSHADE" scene >"$WORK/default.json"
  for field in /egg/subdivisions /material/shininess /lights/1/azimuth /camera/distance; do
    [ "$("$CHECK" json "$WORK/cwd/mine.json" $field)" = "$("$CHECK" json "$WORK/default.json" $field)" ] ||
      fail "mine.json's $field is not the user's scene's"
  done
}

case_orbit_quits_without_dialog() {
  start_viewer --layout single
  local start=$STABLE
  drag 1 $(egg_point 0.3 0.5) $(egg_point 0.7 0.6)
  wait_changed "$start" 0.01 >/dev/null || fail "the orbit did not change the view"
  xdotool mousemove --window "$WID" $(egg_point 0.5 0.5)
  key g
  scroll_up=4
  xdotool click --repeat 2 $scroll_up
  sleep 1
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] ||
    fail "the view marked the scene unsaved: $(xdotool getwindowname "$WID")"
  key ctrl+q
  wait_exit_without_dialog
}
