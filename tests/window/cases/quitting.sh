# Window cases: Esc never quits, Ctrl+Q and File > Quit do (docs/viewer.md "Esc and quitting").

case_escape_never_quits() {
  start_viewer --layout single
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
