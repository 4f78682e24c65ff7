# Window tests of the first things a user does: the window opens and draws, the shading keys,
# orbit, zoom and a light's drag, and the screenshot option.

case_opens() {
  start_viewer --layout single
  local first=$STABLE
  # The egg: lit pixels in the middle, red on the left and blue on the right.
  local cover
  cover=$("$CHECK" coverage "$first" $EGG)
  [ "$cover" -gt 40000 ] || fail "no egg in the middle of the window ($cover lit pixels)"
  read -r redx bluex < <("$CHECK" centroid "$first" $EGG)
  awk -v r="$redx" -v b="$bluex" 'BEGIN { exit !(r > 0 && b > 0 && r < b) }' ||
    fail "red light not left of blue light (red x $redx, blue x $bluex)"
  # The panel: the ImGui window covers its box with its own (non-background) colours.
  [ -n "$PANEL" ] || fail "the viewer says it shows no panel"
  panel_shown "$first" 0.3 || fail "no panel where the viewer says it is ($PANEL)"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] ||
    fail "title is '$(xdotool getwindowname "$WID")'"
  # F12: the program's own screenshot is what the window shows (panel included, full size).
  [ -z "$(ls -A "$WORK/cwd")" ] || fail "the viewer wrote into the working directory: $(ls "$WORK/cwd")"
  key F12
  local deadline=$((SECONDS + TIMEOUT)) shot=""
  while [ -z "$shot" ]; do
    [ $SECONDS -gt $deadline ] && fail "F12 wrote no screenshot"
    shot=$(ls "$WORK/cwd"/eggshade-*.png 2>/dev/null | head -1)
    sleep 0.2
  done
  # F12 says so in a toast (the panel's Scene section is closed), which then goes.
  wait_toast "screenshot saved: $WORK/cwd/eggshade-"
  wait_no_toasts
  local now
  now=$(wait_stable) || fail "unstable after F12"
  [ "$("$CHECK" size "$shot")" = "$WIDTH $HEIGHT" ] || fail "screenshot size $("$CHECK" size "$shot")"
  "$CHECK" same "$shot" "$now" 0 0 $WIDTH $HEIGHT 0.01 || fail "F12 screenshot differs from the window"
  quit_viewer
  [ -f "$WORK/config/eggshade/imgui.ini" ] || fail "no imgui.ini in the XDG config directory"
  [ "$(ls "$WORK/cwd")" = "$(basename "$shot")" ] || fail "unexpected files in the working directory"
}

case_shading_keys() {
  # A coarse mesh, as in the lab: Gouraud's highlights then differ clearly from Phong's.
  start_viewer --layout single --subdivisions 16
  local phong=$STABLE gouraud back flat analytic
  key g
  gouraud=$(wait_changed "$phong" 0.003) || fail "G did not change the egg"
  # The shading mode is the view: saved with the scene, no unsaved mark (docs/viewer.md "What counts as unsaved").
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] || fail "G marked the scene unsaved"
  key p
  back=$(wait_changed "$gouraud" 0.003) || fail "P did not change the egg back"
  "$CHECK" same "$phong" "$back" $EGG 0.001 || fail "P did not restore the Phong image"
  key f
  flat=$(wait_changed "$back" 0.01) || fail "F did not change the egg"
  # A: the exact normal, smooth again: the facets gone, within 16 steps of Phong's image almost
  # everywhere at N = 16 (image tests: both within 16 of the reference there).
  key a
  analytic=$(wait_changed "$flat" 0.01) || fail "A did not change the flat egg"
  "$CHECK" same "$phong" "$analytic" $EGG 0.002 || fail "A's egg is not smooth like Phong's"
  quit_viewer
}

case_drag() {
  start_viewer --layout single --subdivisions 16
  local start=$STABLE after_panel after_scene after_key
  # A drag that starts on the panel (on a label, not a widget) must leave the scene alone,
  # even though it ends over the scene.
  drag 1 $(panel_point 112 332) $(egg_point 1.3 1.0)
  after_panel=$(wait_stable) || fail "unstable after the panel drag"
  "$CHECK" same "$start" "$after_panel" $SCENE 0.0005 || fail "a drag starting on the panel moved the view"
  # ... and the shortcuts still work after a click on the panel.
  key g
  after_key=$(wait_changed "$after_panel" 0.003) || fail "G ignored after a click on the panel"
  key p
  after_panel=$(wait_changed "$after_key" 0.003) || fail "P ignored after a click on the panel"
  # A drag on the scene orbits the camera.
  drag 1 $(egg_point 0.5 0.4) $(egg_point 1.0 0.6)
  after_scene=$(wait_changed "$after_panel" 0.05) || fail "a left drag on the scene did not change the view"
  quit_viewer
}

case_scroll() {
  start_viewer --layout single
  local start=$STABLE zoomed before after
  before=$("$CHECK" coverage "$start" $SCENE)
  xdotool mousemove --window "$WID" $(egg_point 0.5 0.5)
  xdotool click --repeat 5 --delay 60 4   # wheel away from the user: zoom in
  zoomed=$(wait_changed "$start" 0.05 "$SCENE") || fail "scrolling did not change the view"
  after=$("$CHECK" coverage "$zoomed" $SCENE)
  awk -v a="$after" -v b="$before" 'BEGIN { exit !(a > 1.3 * b) }' ||
    fail "the egg did not grow on screen when zooming in ($before -> $after lit pixels)"
  xdotool click --repeat 10 --delay 60 5  # and out again, past the start
  local out
  out=$(wait_changed "$zoomed" 0.05 "$SCENE") || fail "scrolling back did not change the view"
  local small
  small=$("$CHECK" coverage "$out" $SCENE)
  awk -v s="$small" -v b="$before" 'BEGIN { exit !(s < b) }' ||
    fail "the egg did not shrink when zooming out ($before -> $small lit pixels)"
  quit_viewer
}

case_light_drag() {
  start_viewer --layout single
  local start=$STABLE moved
  read -r red0 _ < <("$CHECK" centroid "$start" $EGG)
  key 1   # the red light (selected by default anyway)
  # Right drag to the right by 300 points: azimuth -45 -> about +75, the red light goes right.
  read -r cx cy <<<"$(egg_point 0.5 0.5)"
  drag 3 "$cx" "$cy" $((cx + 300)) "$cy"
  moved=$(wait_changed "$start" 0.05) || fail "a right drag did not change the lighting"
  read -r red1 _ < <("$CHECK" centroid "$moved" $EGG)
  awk -v a="$red0" -v b="$red1" 'BEGIN { exit !(b > a + 40) }' ||
    fail "the red-lit side did not move right (red centroid x $red0 -> $red1)"
  quit_viewer
}

case_screenshot_option() {
  local out=$WORK/shots/frames.png
  wait_display
  (cd "$WORK/cwd" && env XDG_CONFIG_HOME="$WORK/config" HOME="$WORK/home" EGGSHADE_GL_DEBUG=1 EGGSHADE_CHECK_DAMAGE=1 \
     timeout $TIMEOUT "$EGGSHADE" view --layout single --width $WIDTH --height $HEIGHT --frames 3 --screenshot "$out" \
     2>"$WORK/stderr")
  local rc=$?
  [ $rc -eq 0 ] || fail "view --frames 3 --screenshot exited with $rc"
  [ -f "$out" ] || fail "no screenshot written"
  [ "$("$CHECK" size "$out")" = "$WIDTH $HEIGHT" ] || fail "screenshot size $("$CHECK" size "$out"), want $WIDTH $HEIGHT"
  read_layout  # the --frames run wrote its layout too
  [ "$("$CHECK" coverage "$out" $EGG)" -gt 40000 ] || fail "no egg in the screenshot"
  panel_shown "$out" 0.3 || fail "no panel in the screenshot"
  [ -z "$(ls -A "$WORK/cwd")" ] || fail "files left in the working directory: $(ls "$WORK/cwd")"
  # The same window, captured by the X server while it runs: the screenshot is what it shows.
  start_viewer --layout single
  "$CHECK" same "$out" "$STABLE" 0 0 $WIDTH $HEIGHT 0.01 || fail "the --screenshot image differs from the window"
  quit_viewer
  # More samples than the GL has: exit 1, one line, as `render --samples` (docs/command-line.md).
  (cd "$WORK/cwd" && env XDG_CONFIG_HOME="$WORK/config" HOME="$WORK/home" \
     timeout $TIMEOUT "$EGGSHADE" view --samples 16 --frames 1 --screenshot "$WORK/shots/sixteen.png" 2>"$WORK/stderr")
  rc=$?
  [ $rc -eq 1 ] || fail "view --samples 16 exited with $rc, want 1"
  [ "$(wc -l <"$WORK/stderr")" -eq 1 ] && grep -q '^eggshade: error: --samples 16 is more than this GL supports' "$WORK/stderr" ||
    fail "view --samples 16: want one line naming --samples, got: $(cat "$WORK/stderr")"
  [ ! -e "$WORK/shots/sixteen.png" ] || fail "view --samples 16 wrote a screenshot"
  # An unknown EGGSHADE_PRESENT (docs/viewer.md "The viewer's frame"): exit 1, one line naming it.
  (cd "$WORK/cwd" && env XDG_CONFIG_HOME="$WORK/config" HOME="$WORK/home" EGGSHADE_PRESENT=flip \
     timeout $TIMEOUT "$EGGSHADE" view --frames 1 --screenshot "$WORK/shots/flip.png" 2>"$WORK/stderr")
  rc=$?
  [ $rc -eq 1 ] && [ "$(wc -l <"$WORK/stderr")" -eq 1 ] &&
    grep -q "^eggshade: error: EGGSHADE_PRESENT: 'flip' is not one of auto, regions, swap" "$WORK/stderr" ||
    fail "EGGSHADE_PRESENT=flip: want exit 1 and one line naming it, got $rc: $(cat "$WORK/stderr")"
  [ ! -e "$WORK/shots/flip.png" ] || fail "EGGSHADE_PRESENT=flip wrote a screenshot"
  # A failed write: exit 1, one error line, no file left behind.
  (cd "$WORK/cwd" && env XDG_CONFIG_HOME="$WORK/config" HOME="$WORK/home" \
     timeout $TIMEOUT "$EGGSHADE" view --frames 1 --screenshot /nonexistent-dir/x.png 2>"$WORK/stderr")
  rc=$?
  [ $rc -eq 1 ] || fail "unwritable --screenshot exited with $rc, want 1"
  [ "$(wc -l <"$WORK/stderr")" -eq 1 ] && grep -q '^eggshade: error: .*/nonexistent-dir/x.png' "$WORK/stderr" ||
    fail "unwritable --screenshot: want one error line naming the file, got: $(cat "$WORK/stderr")"
  # A GL error fails the session without EGGSHADE_GL_DEBUG too (docs/robustness.md):
  # a --shaders lighting.glsl whose u_globalAmbient is a float makes glUniform3fv fail.
  cp -r "$SHADERS_SRC" "$WORK/glerror-shaders"
  sed -i 's/^uniform vec3 u_globalAmbient;/uniform float u_globalAmbient;/' "$WORK/glerror-shaders/lighting.glsl"
  (cd "$WORK/cwd" && env -u EGGSHADE_GL_DEBUG XDG_CONFIG_HOME="$WORK/config" HOME="$WORK/home" \
     timeout $TIMEOUT "$EGGSHADE" view --frames 1 --screenshot "$WORK/glerror.png" --shaders "$WORK/glerror-shaders" \
     2>"$WORK/stderr")
  rc=$?
  [ $rc -eq 1 ] && grep -q '^eggshade: error: GL error during the session: .*u_globalAmbient' "$WORK/stderr" ||
    fail "a GL error without EGGSHADE_GL_DEBUG: exit $rc, $(cat "$WORK/stderr")"
  # The recent-files list is read only when it is of the size 8 names can have: a 1 MB one is not
  # even opened (strace shows every open).
  mkdir -p "$WORK/config/eggshade"
  seq -f "/scenes/scene-%g.json" 100000 >"$WORK/config/eggshade/recent-scenes.txt"
  (cd "$WORK/cwd" && env XDG_CONFIG_HOME="$WORK/config" HOME="$WORK/home" EGGSHADE_GL_DEBUG=1 EGGSHADE_CHECK_DAMAGE=1 \
     ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" timeout $TIMEOUT strace -f -e trace=open,openat -o "$WORK/opens.txt" \
     "$EGGSHADE" view --frames 1 --screenshot "$WORK/recent.png" 2>"$WORK/stderr")
  rc=$?
  [ $rc -eq 0 ] || fail "view with a 1 MB recent-files list: exit $rc, $(cat "$WORK/stderr")"
  grep -q 'openat(.*eggshade/imgui.ini' "$WORK/opens.txt" || fail "strace did not see the viewer's opens: $(head -3 "$WORK/opens.txt")"
  ! grep -q 'recent-scenes.txt' "$WORK/opens.txt" || fail "the 1 MB recent-files list was opened: $(grep recent-scenes "$WORK/opens.txt")"
  rm -f "$WORK/config/eggshade/recent-scenes.txt"
}
