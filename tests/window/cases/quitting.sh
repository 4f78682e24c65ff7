# Window cases: Esc never quits, Ctrl+Q and File > Quit do (README "Esc and quitting").

# Opens NAME through the Scene section's path field (O, type, Enter) from the capture FROM;
# prints the capture once the panel answered.
open_by_path() {
  local from=$1 name=$2 focused typed answered rc
  key o
  focused=$(wait_differ "$from" 0.0005 "$PANEL") || fail "O did not focus the path field"
  xdotool type --delay 40 "$name"
  typed=$(wait_differ "$focused" 0.0005 "$PANEL") || fail "typing $name showed nothing"
  # Dear ImGui 1.86 reads Enter as a key held during a frame: held until the panel answers.
  xdotool keydown Return
  answered=$(wait_differ "$typed" 0.002 "$PANEL")
  rc=$?
  xdotool keyup Return
  [ $rc -eq 0 ] || fail "opening $name showed nothing in the panel"
  echo "$answered"
}

case_escape_never_quits() {
  start_viewer
  local start=$STABLE after
  # An error toast, as a student meets one: Esc closes the toast and nothing else.
  open_by_path "$start" missing.json >/dev/null
  wait_toast "missing.json"
  key Escape
  wait_no_toasts
  after=$(wait_stable) || fail "unstable after Esc"
  kill -0 "$PID" 2>/dev/null || fail "Esc with a toast shown quit the viewer"
  "$CHECK" same "$start" "$after" $EGG 0 || fail "Esc changed the view"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] ||
    fail "Esc changed the title: $(xdotool getwindowname "$WID")"
  # Nothing open at all: Esc, twice, still does nothing.
  xdotool mousemove --window "$WID" $(egg_point 0.5 0.5)
  key Escape
  key Escape
  sleep 1
  kill -0 "$PID" 2>/dev/null || fail "Esc with nothing open quit the viewer"
  where dialog >/dev/null && fail "Esc with nothing open showed a dialog"
  # File > Quit quits (nothing is unsaved: no dialog).
  point_widget menu.file click
  point_widget menu.quit click
  wait_exit
}
