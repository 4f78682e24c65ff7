#!/usr/bin/env bash
# Window tests: drives the real viewer under Xvfb with xdotool and checks its captured images.
# Usage (with DISPLAY set to a fresh Xvfb, see run_window_test.sh): window_cases.sh CASE EGGSHADE CHECKER WORKDIR
# Waits poll for a condition (a changed or a stable image) instead of sleeping a fixed time, so
# a slow machine (2 cores, llvmpipe) only makes the tests slower, not flaky.
set -u -o pipefail

CASE=$1 EGGSHADE=$2 CHECK=$3 WORK=$4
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
    if "$CHECK" same "$prev" "$cur" 0 0 $WIDTH $HEIGHT 0 >/dev/null &&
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
  key Escape
  local deadline=$((SECONDS + TIMEOUT))
  while kill -0 "$PID" 2>/dev/null; do
    [ $SECONDS -gt $deadline ] && fail "Esc did not close the viewer"
    sleep 0.2
  done
  wait "$PID"
  local rc=$?
  PID=""
  [ $rc -eq 0 ] || fail "the viewer exited with $rc after Esc"
  if grep -q "error" "$WORK/stderr"; then fail "the viewer reported an error"; fi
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
  [ "$panel" -gt 60000 ] || fail "no panel at the top left ($panel non-background pixels)"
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
  drag 1 120 455 700 520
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
  [ "$("$CHECK" coverage "$out" 10 30 330 400)" -gt 60000 ] || fail "no panel in the screenshot"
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
}

"case_$CASE"
echo "ok ($CASE)"
