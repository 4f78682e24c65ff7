# Window cases: the command line as a person types it (docs/command-line.md): `eggshade FILE.json`,
# and a scene file that cannot be opened shown in the window, not only on stderr.

case_scene_argument() {
  printf '{"lights":[{"diffuse":[0,1,0]}]}\n' >"$WORK/cwd/green.json"
  SUBCOMMAND="" start_viewer --layout single green.json
  [ "$(xdotool getwindowname "$WID")" = "eggshade - green.json" ] ||
    fail "eggshade FILE.json: title $(xdotool getwindowname "$WID")"
  local r g b
  read -r r g b < <("$CHECK" pixel "$STABLE" $(egg_point 0.35 0.45))
  [ "$g" -gt $((r + 40)) ] && [ "$g" -gt $((b + 40)) ] || fail "the file's green light is not shown ($r,$g,$b)"
  quit_viewer
}

case_bad_scene_argument() {
  printf '{"lights":[{"attenuation":{"linear":-1}}]}\n' >"$WORK/cwd/bad.json"
  # As a launcher or a file manager starts it: no --frames, no terminal to read.
  SUBCOMMAND="" start_viewer --layout single "$WORK/cwd/bad.json"
  wait_toast "bad.json: lights[0].attenuation.linear"
  grep -q "^eggshade: error: .*bad.json: lights\[0\]\.attenuation\.linear" "$WORK/stderr" ||
    fail "the error is not on stderr: $(cat "$WORK/stderr")"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] ||
    fail "the viewer did not open on the defaults: $(xdotool getwindowname "$WID")"
  # The toast lasts: still there well after an error toast's 7 s (a check that it stays, not a wait).
  sleep 9
  "$CHECK" json "$LAYOUT" /toasts | grep -qF "bad.json" || fail "the error toast went by itself"
  capture bad-scene-toast >/dev/null
  key Escape
  wait_no_toasts
  kill -0 "$PID" 2>/dev/null || fail "Esc on the error toast quit the viewer"
  ALLOWED_STDERR="bad.json: lights\[0\]" quit_viewer
  cmp -s "$WORK/cwd/bad.json" <(printf '{"lights":[{"attenuation":{"linear":-1}}]}\n') ||
    fail "the broken file was changed"
}
