#!/usr/bin/env bash
# Window tests: drives the real viewer under Xvfb with xdotool and checks its captured images.
# Usage (with DISPLAY set to a fresh Xvfb, see run_window_test.sh): window_cases.sh CASE EGGSHADE CHECKER WORKDIR
# Waits poll for a condition (a changed or a stable image) instead of sleeping a fixed time, so
# a slow machine (2 cores, llvmpipe) only makes the tests slower, not flaky.
set -u -o pipefail

CASE=$1 EGGSHADE=$2 CHECK=$3 WORK=$4
SHADERS_SRC=$(cd "$(dirname "$0")/../../shaders" && pwd)
rm -rf "$WORK" && mkdir -p "$WORK/cwd" "$WORK/shots" "$WORK/config" "$WORK/home"
SHOTS=$WORK/shots
WIDTH=1000 HEIGHT=700
# Where things are in a 1000x700 window with the default layout: the panel is at the left
# (x 8..368), the egg in the middle (about x 375..625, y 180..520).
EGG="380 170 240 360"      # X Y W H: the egg and a margin, clear of the panel
SCENE="372 0 628 700"      # everything right of the panel (x 8..368)
TIMEOUT=${EGGSHADE_WINDOW_TEST_TIMEOUT:-60}
PID="" WID=""

fail() {
  echo "FAIL ($CASE): $*" >&2
  [ -s "$WORK/stderr" ] && { echo "--- viewer stderr:" >&2; tail -20 "$WORK/stderr" >&2; }
  echo "captures kept in $SHOTS" >&2
  [ -n "$PID" ] && kill "$PID" 2>/dev/null
  exit 1
}

# The X server answers (xvfb-run may hand over a display a moment before it accepts clients).
wait_display() {
  local deadline=$((SECONDS + TIMEOUT))
  until xdotool getdisplaygeometry >/dev/null 2>&1; do
    [ $SECONDS -gt $deadline ] && fail "the X server on $DISPLAY never answered"
    sleep 0.2
  done
}

start_viewer() {
  wait_display
  # A fresh config directory and HOME: the test also checks where the viewer writes.
  (cd "$WORK/cwd" && exec env XDG_CONFIG_HOME="$WORK/config" HOME="$WORK/home" EGGSHADE_GL_DEBUG=1 \
     "$EGGSHADE" view --width $WIDTH --height $HEIGHT "$@" 2>"$WORK/stderr") &
  PID=$!
  local deadline=$((SECONDS + TIMEOUT))
  while [ -z "$WID" ]; do
    kill -0 "$PID" 2>/dev/null || fail "the viewer exited before its window appeared"
    [ $SECONDS -gt $deadline ] && fail "no window after ${TIMEOUT}s"
    WID=$(xdotool search --pid "$PID" --name '^eggshade' 2>/dev/null | head -1)
    [ -z "$WID" ] && sleep 0.2
  done
  # No window manager runs under Xvfb: give the window the focus ourselves, as a click would.
  xdotool windowfocus --sync "$WID" 2>/dev/null || true
  STABLE=$(wait_stable) || fail "the window never showed a stable image"
}

# Captures the window into a new PNG and prints its path. A window that is not yet mapped
# cannot be captured: retried until the deadline.
capture() {
  local out deadline=$((SECONDS + TIMEOUT))
  # Names sort in capture order (captures run in subshells, so no counter survives).
  out="$SHOTS/$(date +%s%N)-${1:-capture}.png"
  until import -window "$WID" "PNG24:$out" 2>/dev/null; do
    [ $SECONDS -gt $deadline ] && return 1
    sleep 0.2
  done
  echo "$out"
}

# Prints the path of a capture once two captures in a row are alike (the viewer has finished
# drawing the previous input) and it differs from the background-only start.
wait_stable() {
  local deadline=$((SECONDS + TIMEOUT)) prev cur
  prev=$(capture stable) || return 1
  while [ $SECONDS -le $deadline ]; do
    sleep 0.3
    cur=$(capture stable) || return 1
    # The viewer's background in a free corner of the scene proves it has drawn: before the first
    # swap an X window shows whatever the server left there (white, under load), which is stable
    # too and would pass for an egg.
    if "$CHECK" same "$prev" "$cur" 0 0 $WIDTH $HEIGHT 0 >/dev/null &&
       [ "$("$CHECK" coverage "$cur" 380 $((HEIGHT - 20)) 16 16)" -eq 0 ] &&
       [ "$("$CHECK" coverage "$cur" $EGG)" -gt 20000 ]; then
      echo "$cur"
      return 0
    fi
    prev=$cur
  done
  return 1
}

# Waits until the egg region differs from REFERENCE by at least MIN_SHARE; prints the capture.
wait_changed() {
  local reference=$1 min_share=$2 region=${3:-$EGG} deadline=$((SECONDS + TIMEOUT)) cur
  while [ $SECONDS -le $deadline ]; do
    cur=$(capture changed) || return 1
    if "$CHECK" differ "$reference" "$cur" $region "$min_share" >/dev/null; then
      # Let it settle so the next step starts from the final image.
      wait_stable
      return $?
    fi
    sleep 0.2
  done
  "$CHECK" differ "$reference" "$cur" $region "$min_share" >&2
  return 1
}

# As wait_changed, without waiting for a stable image after: while a text field is being edited
# its cursor blinks, so no two captures need be alike.
wait_differ() {
  local reference=$1 min_share=$2 region=$3 deadline=$((SECONDS + TIMEOUT)) cur
  while [ $SECONDS -le $deadline ]; do
    cur=$(capture differ) || return 1
    if "$CHECK" differ "$reference" "$cur" $region "$min_share" >/dev/null; then
      echo "$cur"
      return 0
    fi
    sleep 0.2
  done
  return 1
}

drag() {  # BUTTON X0 Y0 X1 Y1: press, move in steps, release (window coordinates)
  local button=$1 x0=$2 y0=$3 x1=$4 y1=$5 k
  xdotool mousemove --window "$WID" "$x0" "$y0"
  sleep 0.1
  xdotool mousedown "$button"
  for k in 1 2 3 4 5 6 7 8 9 10; do
    xdotool mousemove --window "$WID" $((x0 + (x1 - x0) * k / 10)) $((y0 + (y1 - y0) * k / 10))
    sleep 0.05
  done
  xdotool mouseup "$button"
}

key() { xdotool key --clearmodifiers "$@"; }

quit_viewer() {
  # With unsaved changes the first Esc only warns; Esc again quits (a viewer already gone
  # after the first one never sees the second).
  key Escape
  local deadline=$((SECONDS + TIMEOUT)) pressed=1
  while kill -0 "$PID" 2>/dev/null; do
    [ $SECONDS -gt $deadline ] && fail "Esc did not close the viewer"
    sleep 0.3
    if [ $pressed -lt 2 ] && kill -0 "$PID" 2>/dev/null; then key Escape; pressed=2; fi
  done
  wait "$PID"
  local rc=$?
  PID=""
  [ $rc -eq 0 ] || fail "the viewer exited with $rc after Esc"
  # A case that breaks a shader on purpose allows the compiler's own messages (KHR_debug reports
  # them, but they are not GL errors: EGGSHADE_GL_DEBUG=1 would have made the exit status 1).
  if grep -v -E "${ALLOWED_STDERR:-^\$}" "$WORK/stderr" | grep -q "error"; then fail "the viewer reported an error"; fi
}

case_opens() {
  start_viewer
  local first=$STABLE
  # The egg: lit pixels in the middle, red on the left and blue on the right.
  local cover
  cover=$("$CHECK" coverage "$first" $EGG)
  [ "$cover" -gt 40000 ] || fail "no egg in the middle of the window ($cover lit pixels)"
  read -r redx bluex < <("$CHECK" centroid "$first" $EGG)
  awk -v r="$redx" -v b="$bluex" 'BEGIN { exit !(r > 0 && b > 0 && r < b) }' ||
    fail "red light not left of blue light (red x $redx, blue x $bluex)"
  # The panel: the ImGui window covers the top-left corner with its own (non-background) colours.
  local panel
  panel=$("$CHECK" coverage "$first" 10 30 330 400)
  [ "$panel" -gt 45000 ] || fail "no panel at the top left ($panel non-background pixels)"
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
  sleep 0.5  # the file is renamed into place complete, the capture must show the same frame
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
  start_viewer --subdivisions 16
  local phong=$STABLE gouraud back flat
  key g
  gouraud=$(wait_changed "$phong" 0.003) || fail "G did not change the egg"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene *" ] || fail "no unsaved mark after G"
  key p
  back=$(wait_changed "$gouraud" 0.003) || fail "P did not change the egg back"
  "$CHECK" same "$phong" "$back" $EGG 0.001 || fail "P did not restore the Phong image"
  key f
  flat=$(wait_changed "$back" 0.01) || fail "F did not change the egg"
  quit_viewer
}

case_drag() {
  start_viewer --subdivisions 16
  local start=$STABLE after_panel after_scene after_key
  # A drag that starts on the panel (on a label, not a widget) must leave the scene alone,
  # even though it ends over the scene.
  drag 1 120 340 700 520
  after_panel=$(wait_stable) || fail "unstable after the panel drag"
  "$CHECK" same "$start" "$after_panel" $SCENE 0.0005 || fail "a drag starting on the panel moved the view"
  # ... and the shortcuts still work after a click on the panel.
  key g
  after_key=$(wait_changed "$after_panel" 0.003) || fail "G ignored after a click on the panel"
  key p
  after_panel=$(wait_changed "$after_key" 0.003) || fail "P ignored after a click on the panel"
  # A drag on the scene orbits the camera.
  drag 1 700 300 820 360
  after_scene=$(wait_changed "$after_panel" 0.05) || fail "a left drag on the scene did not change the view"
  quit_viewer
}

case_scroll() {
  start_viewer
  local start=$STABLE zoomed before after
  before=$("$CHECK" coverage "$start" $SCENE)
  xdotool mousemove --window "$WID" 700 350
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
  start_viewer
  local start=$STABLE moved
  read -r red0 _ < <("$CHECK" centroid "$start" $EGG)
  key 1   # the red light (selected by default anyway)
  # Right drag to the right by 300 points: azimuth -45 -> about +75, the red light goes right.
  drag 3 600 350 900 350
  moved=$(wait_changed "$start" 0.05) || fail "a right drag did not change the lighting"
  read -r red1 _ < <("$CHECK" centroid "$moved" $EGG)
  awk -v a="$red0" -v b="$red1" 'BEGIN { exit !(b > a + 40) }' ||
    fail "the red-lit side did not move right (red centroid x $red0 -> $red1)"
  quit_viewer
}

case_screenshot_option() {
  local out=$WORK/shots/frames.png
  wait_display
  (cd "$WORK/cwd" && env XDG_CONFIG_HOME="$WORK/config" HOME="$WORK/home" EGGSHADE_GL_DEBUG=1 \
     timeout $TIMEOUT "$EGGSHADE" view --width $WIDTH --height $HEIGHT --frames 3 --screenshot "$out" \
     2>"$WORK/stderr")
  local rc=$?
  [ $rc -eq 0 ] || fail "view --frames 3 --screenshot exited with $rc"
  [ -f "$out" ] || fail "no screenshot written"
  [ "$("$CHECK" size "$out")" = "$WIDTH $HEIGHT" ] || fail "screenshot size $("$CHECK" size "$out"), want $WIDTH $HEIGHT"
  [ "$("$CHECK" coverage "$out" $EGG)" -gt 40000 ] || fail "no egg in the screenshot"
  [ "$("$CHECK" coverage "$out" 10 30 330 400)" -gt 45000 ] || fail "no panel in the screenshot"
  [ -z "$(ls -A "$WORK/cwd")" ] || fail "files left in the working directory: $(ls "$WORK/cwd")"
  # The same window, captured by the X server while it runs: the screenshot is what it shows.
  start_viewer
  "$CHECK" same "$out" "$STABLE" 0 0 $WIDTH $HEIGHT 0.01 || fail "the --screenshot image differs from the window"
  quit_viewer
  # A failed write: exit 1, one error line, no file left behind.
  (cd "$WORK/cwd" && env XDG_CONFIG_HOME="$WORK/config" HOME="$WORK/home" \
     timeout $TIMEOUT "$EGGSHADE" view --frames 1 --screenshot /nonexistent-dir/x.png 2>"$WORK/stderr")
  rc=$?
  [ $rc -eq 1 ] || fail "unwritable --screenshot exited with $rc, want 1"
  [ "$(wc -l <"$WORK/stderr")" -eq 1 ] && grep -q '^eggshade: error: .*/nonexistent-dir/x.png' "$WORK/stderr" ||
    fail "unwritable --screenshot: want one error line naming the file, got: $(cat "$WORK/stderr")"
  # A GL error fails the session without EGGSHADE_GL_DEBUG too (README, "Robustness rules"):
  # a --shaders lighting.glsl whose u_sceneAmbient is a float makes glUniform3fv fail.
  cp -r "$SHADERS_SRC" "$WORK/glerror-shaders"
  sed -i 's/^uniform vec3 u_sceneAmbient;/uniform float u_sceneAmbient;/' "$WORK/glerror-shaders/lighting.glsl"
  (cd "$WORK/cwd" && env -u EGGSHADE_GL_DEBUG XDG_CONFIG_HOME="$WORK/config" HOME="$WORK/home" \
     timeout $TIMEOUT "$EGGSHADE" view --frames 1 --screenshot "$WORK/glerror.png" --shaders "$WORK/glerror-shaders" \
     2>"$WORK/stderr")
  rc=$?
  [ $rc -eq 1 ] && grep -q '^eggshade: error: GL error during the session: .*u_sceneAmbient' "$WORK/stderr" ||
    fail "a GL error without EGGSHADE_GL_DEBUG: exit $rc, $(cat "$WORK/stderr")"
  # The recent-files list is read only when it is of the size 8 names can have: a 1 MB one is not
  # even opened (strace shows every open).
  mkdir -p "$WORK/config/eggshade"
  seq -f "/scenes/scene-%g.json" 100000 >"$WORK/config/eggshade/recent-scenes.txt"
  (cd "$WORK/cwd" && env XDG_CONFIG_HOME="$WORK/config" HOME="$WORK/home" EGGSHADE_GL_DEBUG=1 \
     ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" timeout $TIMEOUT strace -f -e trace=open,openat -o "$WORK/opens.txt" \
     "$EGGSHADE" view --frames 1 --screenshot "$WORK/recent.png" 2>"$WORK/stderr")
  rc=$?
  [ $rc -eq 0 ] || fail "view with a 1 MB recent-files list: exit $rc, $(cat "$WORK/stderr")"
  grep -q 'openat(.*eggshade/imgui.ini' "$WORK/opens.txt" || fail "strace did not see the viewer's opens: $(head -3 "$WORK/opens.txt")"
  ! grep -q 'recent-scenes.txt' "$WORK/opens.txt" || fail "the 1 MB recent-files list was opened: $(grep recent-scenes "$WORK/opens.txt")"
  rm -f "$WORK/config/eggshade/recent-scenes.txt"
}

# Ctrl+click at X Y (window coordinates): the lighting probe.
probe_click() {
  xdotool mousemove --window "$WID" "$1" "$2"
  sleep 0.1
  xdotool keydown ctrl
  xdotool click 1
  xdotool keyup ctrl
}

# Waits until FILE exists and differs from the copy OLD (which may be missing); prints nothing.
wait_file_changed() {
  local file=$1 old=$2 deadline=$((SECONDS + TIMEOUT))
  while [ $SECONDS -le $deadline ]; do
    if [ -s "$file" ] && ! cmp -s "$file" "$old"; then return 0; fi
    sleep 0.2
  done
  return 1
}

case_terms_solo_normals() {
  start_viewer --subdivisions 16
  local all=$STABLE prev=$STABLE cur name
  # T cycles ambient, diffuse, specular, all: each a different egg, the last the first again.
  for name in ambient diffuse specular; do
    key t
    cur=$(wait_changed "$prev" 0.01) || fail "T (to $name) did not change the egg"
    prev=$cur
  done
  local red blue r g b
  key t
  cur=$(wait_changed "$prev" 0.01) || fail "T (back to all) did not change the egg"
  "$CHECK" same "$all" "$cur" $EGG 0.001 || fail "four T presses did not come back to all terms"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] || fail "terms marked the scene unsaved"
  # Shift+2: the blue light alone; no red anywhere, and the scene is not marked changed.
  key shift+2
  cur=$(wait_changed "$all" 0.01) || fail "Shift+2 did not change the egg"
  read -r red blue < <("$CHECK" centroid "$cur" $EGG)
  [ "$red" = "-1.0" ] && awk -v b="$blue" 'BEGIN { exit !(b > 0) }' ||
    fail "solo light 2: want blue only (red centroid $red, blue $blue)"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] || fail "solo marked the scene unsaved"
  key shift+2
  cur=$(wait_changed "$cur" 0.01) || fail "Shift+2 again did not change the egg"
  "$CHECK" same "$all" "$cur" $EGG 0.001 || fail "Shift+2 twice did not bring back both lights"
  # V: the normals as colours. The egg's middle faces the camera (elevation 15): N about
  # (0, 0.26, 0.97), i.e. RGB about (128, 160, 251).
  key v
  cur=$(wait_changed "$all" 0.05) || fail "V did not change the egg"
  read -r r g b < <("$CHECK" pixel "$cur" 500 350)
  [ "$r" -ge 100 ] && [ "$r" -le 156 ] && [ "$g" -ge 130 ] && [ "$g" -le 190 ] && [ "$b" -ge 230 ] ||
    fail "normals view at the egg's middle: want about (128,160,251), got ($r,$g,$b)"
  key v
  cur=$(wait_changed "$cur" 0.05) || fail "V again did not change the egg"
  "$CHECK" same "$all" "$cur" $EGG 0.001 || fail "V twice did not bring back the lit egg"
  quit_viewer
}

case_probe() {
  local log=$WORK/probe.json prev=$WORK/probe-prev.json out pt
  export EGGSHADE_PROBE_LOG=$log
  start_viewer --subdivisions 16
  # Phong: the colour written equals the breakdown's total within one 8-bit step.
  for pt in "470 330" "520 400" "560 290" "430 450"; do
    cp "$log" "$prev" 2>/dev/null || : >"$prev"
    probe_click $pt
    wait_file_changed "$log" "$prev" || fail "Ctrl+click at $pt wrote no probe"
    out=$("$CHECK" probe "$log" phong 1) || fail "Phong probe at $pt: pixel vs total (max step, expected step, mode): $out; $(cat "$log")"
  done
  wait_stable >/dev/null || fail "unstable after probing"
  # The probe follows its point while the light moves: re-probed, new numbers, same (u, v).
  local u0 u1
  read -r _ _ _ u0 <<<"$out"
  cp "$log" "$prev"
  drag 3 400 660 600 660  # below the egg, clear of the panel and the Probe window
  wait_file_changed "$log" "$prev" || fail "moving the light did not update the probe"
  wait_stable >/dev/null || fail "unstable after the light drag"
  out=$("$CHECK" probe "$log" phong 1) || fail "after the light moved: $out"
  read -r _ _ _ u1 <<<"$out"
  awk -v a="$u0" -v b="$u1" 'BEGIN { d = a - b; exit !(d < 0.01 && d > -0.01) }' ||
    fail "the probe did not stay on its point (u $u0 -> $u1)"
  # Gouraud: the pixel is the interpolated vertex colours (expected_pixel), not the total.
  key g
  wait_stable >/dev/null || fail "unstable after G"
  cp "$log" "$prev"
  probe_click 470 330
  wait_file_changed "$log" "$prev" || fail "Gouraud Ctrl+click wrote no probe"
  out=$("$CHECK" probe "$log" gouraud 255) || fail "Gouraud probe: $out"
  read -r _ expected _ <<<"$out"
  [ "$expected" -le 1 ] || fail "Gouraud: pixel differs from the interpolated vertex colours by $expected"
  # Split view: the probe takes the shading of the half under the pointer (Gouraud | Phong).
  key c
  wait_stable >/dev/null || fail "unstable after C"
  cp "$log" "$prev"
  probe_click 560 300
  wait_file_changed "$log" "$prev" || fail "split view: no probe on the right half"
  out=$("$CHECK" probe "$log" phong 1) || fail "split view, right half: want Phong within 1: $out"
  cp "$log" "$prev"
  probe_click 440 300
  wait_file_changed "$log" "$prev" || fail "split view: no probe on the left half"
  "$CHECK" probe "$log" gouraud 255 >/dev/null || fail "split view, left half: want Gouraud: $(cat "$log")"
  # A probe click on the background ends the probe (and logs a miss).
  cp "$log" "$prev"
  probe_click 390 670
  wait_file_changed "$log" "$prev" || fail "a background Ctrl+click wrote nothing"
  [ "$("$CHECK" probe "$log" phong 1)" = "no hit" ] || fail "background probe: $(cat "$log")"
  quit_viewer
  # An EGGSHADE_PROBE_LOG that cannot be written is a warning, and the viewer goes on (it used
  # to exit, losing unsaved work).
  export EGGSHADE_PROBE_LOG=/nonexistent-dir/probe.json
  WID=""  # a new viewer, a new window
  start_viewer --subdivisions 16
  probe_click 470 330
  local deadline=$((SECONDS + TIMEOUT))
  until grep -q '^eggshade: warning: EGGSHADE_PROBE_LOG: /nonexistent-dir/probe.json: .*no longer logged' "$WORK/stderr"; do
    kill -0 "$PID" 2>/dev/null || fail "the viewer exited when the probe log could not be written"
    [ $SECONDS -gt $deadline ] && fail "no warning about the unwritable probe log"
    sleep 0.2
  done
  probe_click 520 400  # probing goes on, logged no more
  wait_stable >/dev/null || fail "unstable after probing with an unwritable log"
  kill -0 "$PID" 2>/dev/null || fail "the viewer exited after the warning"
  quit_viewer
  unset EGGSHADE_PROBE_LOG
}

case_shader_watch() {
  local dir=$WORK/shaders
  ALLOWED_STDERR='^eggshade: GL debug \(type 0x824c, id [0-9]+, severity 0x[0-9a-f]+\): [0-9]+:[0-9]+\([0-9]+\): (error|warning)'
  cp -r "$SHADERS_SRC" "$dir"
  start_viewer --subdivisions 16 --shaders "$dir"
  local orig=$STABLE edited broken fixed redx bluex
  local LOGAREA="10 30 350 160"  # the Shaders section at the top of the panel
  # An edit is picked up: red and blue swap sides.
  sed -i 's/lightingUnclamped(v_position, N, u_eye)/lightingUnclamped(v_position, N, u_eye).bgr/' "$dir/phong.frag"
  grep -q '\.bgr' "$dir/phong.frag" || fail "the test's edit did not apply"
  edited=$(wait_changed "$orig" 0.01) || fail "an edit of phong.frag was not picked up"
  read -r redx bluex < <("$CHECK" centroid "$edited" $EGG)
  awk -v r="$redx" -v b="$bluex" 'BEGIN { exit !(r > b) }' || fail "the edit's image: red x $redx, blue x $bluex"
  # A broken file: the log appears in the panel, the viewer keeps the last good program.
  printf 'this is not GLSL;\n' >>"$dir/phong.frag"
  broken=$(wait_changed "$edited" 0.01 "$LOGAREA") || fail "no compiler log in the panel after breaking phong.frag"
  kill -0 "$PID" 2>/dev/null || fail "the viewer exited on a broken shader"
  "$CHECK" same "$edited" "$broken" $EGG 0.001 || fail "the image changed with a broken shader"
  # Fixed (the original file back): the first image again, and the log is gone.
  cp "$SHADERS_SRC/phong.frag" "$dir/phong.frag"
  fixed=$(wait_changed "$broken" 0.01) || fail "fixing phong.frag was not picked up"
  "$CHECK" same "$orig" "$fixed" $EGG 0.001 || fail "the fixed shader does not give the first image"
  "$CHECK" same "$orig" "$fixed" $LOGAREA 0.002 || fail "the compiler log is still shown after the fix"
  quit_viewer
}

case_open_bad_scene() {
  printf '{"lights":[{"attenuation":{"linear":-1}}]}\n' >"$WORK/cwd/bad.json"
  printf '{"lights":[{"diffuse":[0,1,0]}]}\n' >"$WORK/cwd/good.json"
  local PANEL="10 30 350 650"
  start_viewer
  local start=$STABLE focused failed opened
  # O opens the Scene section and focuses its path field (all selected: typing replaces it).
  key o
  focused=$(wait_differ "$start" 0.01 "$PANEL") || fail "O did not show the Scene section"
  xdotool type --delay 40 bad.json
  typed=$(wait_differ "$focused" 0.0005 "$PANEL") || fail "typing into the path field showed nothing"
  # Dear ImGui 1.86 reads Enter as a key held during a frame: held until the panel answers.
  xdotool keydown Return
  failed=$(wait_differ "$typed" 0.002 "$PANEL")
  local rc=$?
  xdotool keyup Return
  [ $rc -eq 0 ] || fail "opening bad.json showed nothing in the panel"
  "$CHECK" same "$start" "$failed" $EGG 0.001 || fail "a failed Open changed the scene"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] ||
    fail "a failed Open changed the title: $(xdotool getwindowname "$WID")"
  kill -0 "$PID" 2>/dev/null || fail "the viewer exited on a bad scene file"
  "$CHECK" differ "$start" "$failed" $PANEL 0.002 >/dev/null || fail "no message in the panel"
  # The same field opens a good file: the path works, so the bad file's refusal was the check.
  failed=$(wait_stable) || fail "unstable after the failed Open"  # the field is inactive again
  key o
  focused=$(wait_differ "$failed" 0.0005 "$PANEL") || fail "the second O did not focus the path field"
  xdotool type --delay 40 good.json
  typed=$(wait_differ "$focused" 0.0005 "$PANEL") || fail "typing good.json showed nothing"
  xdotool keydown Return
  opened=$(wait_differ "$typed" 0.05 "$EGG")
  rc=$?
  xdotool keyup Return
  [ $rc -eq 0 ] || fail "opening good.json did not change the scene"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - good.json" ] ||
    fail "after opening good.json the title is $(xdotool getwindowname "$WID")"
  quit_viewer
}

case_window_survival() {
  start_viewer
  local start=$STABLE now size root
  # Rapid resizes, down to tiny and up past the start, with no pause between them.
  for size in "400 300" "1200 780" "220 160" "640 480" "1000 300" "300 700" "1100 760" "$WIDTH $HEIGHT"; do
    xdotool windowsize "$WID" $size
  done
  now=$(wait_stable) || fail "no stable image after the resizes"
  "$CHECK" same "$start" "$now" 0 0 $WIDTH $HEIGHT 0.01 || fail "after the resizes the window differs from the start"
  # Minimise and restore. Xvfb runs no window manager, so xdotool windowminimize (a request to
  # the WM) is a no-op here; unmapping the window is what iconifying does to it in X.
  xdotool windowminimize "$WID" 2>/dev/null || true
  xdotool windowunmap --sync "$WID"
  xdotool windowmap --sync "$WID"
  xdotool windowfocus --sync "$WID" 2>/dev/null || true
  now=$(wait_stable) || fail "no stable image after unmap/map"
  kill -0 "$PID" 2>/dev/null || fail "the viewer died on unmap/map"
  # Focus lost (to the root window) and regained: input works again.
  root=$(xdotool search --maxdepth 0 --name '' | head -1)
  xdotool windowfocus "$root" 2>/dev/null || true
  xdotool windowfocus --sync "$WID" 2>/dev/null || true
  local shaded
  shaded=$now
  key t  # terms: ambient only, a large change
  now=$(wait_changed "$shaded" 0.05) || fail "T ignored after the focus came back"
  quit_viewer
}

"case_$CASE"
echo "ok ($CASE)"
