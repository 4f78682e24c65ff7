# Window tests of files dropped on the window through XDND, as a file manager drops them
# (tests/window/xdnd_drop.cpp): only local file URIs open, decoded strictly.

DROP=$(dirname "$CHECK")/xdnd_drop

# drop URI: drops a one-line text/uri-list on the middle of the window.
drop() {
  "$DROP" "$WID" $((WIDTH / 2)) $((HEIGHT / 2)) "$1"$'\r\n' || fail "the drop of $1 did not complete"
}

case_drop_uris() {
  "$EGGSHADE" scene >"$WORK/cwd/good"  # what GLFW's decoding would open for good%00.json
  printf '{"lights":[{"diffuse":[0,1,0]}]}\n' >"$WORK/cwd/good.json"
  cp "$WORK/cwd/good.json" "$WORK/cwd/with space.json"
  start_viewer
  local title
  title=$(xdotool getwindowname "$WID")
  drop "file://$WORK/cwd/good%00.json"
  wait_toast "%00"
  drop "file://$WORK/cwd/good%zz.json"
  wait_toast "malformed percent-escape"
  drop "http://example.com$WORK/cwd/good.json"
  wait_toast "http: addresses cannot be opened"
  drop "file://otherhost$WORK/cwd/good.json"
  wait_toast "another computer"
  [ "$(xdotool getwindowname "$WID")" = "$title" ] || fail "a refused drop opened $(xdotool getwindowname "$WID")"
  # A local file URI with an escape, host localhost: opens.
  drop "file://localhost$WORK/cwd/with%20space.json"
  wait_title "eggshade - with space.json"
  quit_viewer
}
