#!/usr/bin/env bash
# Window tests: drives the real viewer under Xvfb with xdotool and checks its captured images.
# Usage (with DISPLAY set to a fresh Xvfb, see run_window_test.sh): window_cases.sh CASE EGGSHADE CHECKER WORKDIR
# Waits poll for a condition (a changed or a stable image) instead of sleeping a fixed time, so
# a slow machine (2 cores, llvmpipe) only makes the tests slower, not flaky.
set -u -o pipefail

CASE=$1 EGGSHADE=$2 CHECK=$3 WORK=$4
CLOSE=$(dirname "$CHECK")/window_close  # the window manager's close button (WM_DELETE_WINDOW)
SHADERS_SRC=$(cd "$(dirname "$0")/../../shaders" && pwd)
rm -rf "$WORK" && mkdir -p "$WORK/cwd" "$WORK/shots" "$WORK/config" "$WORK/home"
SHOTS=$WORK/shots
WIDTH=1000 HEIGHT=700
TIMEOUT=${EGGSHADE_WINDOW_TEST_TIMEOUT:-60}
PID="" WID=""
# Where things are: the viewer says where it drew the panel and the egg (EGGSHADE_LAYOUT_LOG,
# docs/development.md "Tests"), and read_layout turns that into the boxes the cases look at, all X Y W H in
# window coordinates: EGG (the egg and a margin), EGGBOX (the egg's own box), SCENE (the window
# right of the panel), PANEL (inside the panel's frame).
LAYOUT=$WORK/layout.json
EGG="" EGGBOX="" SCENE="" PANEL=""
export EGGSHADE_LAYOUT_LOG=$LAYOUT

fail() {
  echo "FAIL ($CASE): $*" >&2
  [ -s "$WORK/stderr" ] && { echo "--- viewer stderr:" >&2; tail -20 "$WORK/stderr" >&2; }
  echo "captures kept in $SHOTS" >&2
  [ -n "$PID" ] && kill "$PID" 2>/dev/null
  exit 1
}

where() { "$CHECK" layout "$LAYOUT" "$@"; }

# Waits for the viewer's layout file and reads the boxes from it.
read_layout() {
  local deadline=$((SECONDS + TIMEOUT))
  until [ -s "$LAYOUT" ] && EGGBOX=$(where egg) && SCENE=$(where free); do
    [ $SECONDS -gt $deadline ] && fail "the viewer wrote no layout with an egg ($LAYOUT)"
    sleep 0.2
  done
  EGG=$(where egg 10)
  PANEL=$(where panel -4) || PANEL=""
}

# A point of the egg's box at fractions FX FY of its width and height (window coordinates); with
# a third argument eggN, of region N's egg (the left one is egg0).
egg_point() {
  local x y w h box=$EGGBOX
  [ -n "${3:-}" ] && box=$(where "$3")
  read -r x y w h <<<"$box"
  awk -v x="$x" -v y="$y" -v w="$w" -v h="$h" -v fx="$1" -v fy="$2" \
    'BEGIN { printf "%d %d\n", x + fx * w, y + fy * h }'
}

# A point OFFSET points below the egg (kept inside the window), at fraction FX of its width.
below_egg() {
  local x y w h
  read -r x y w h <<<"$EGGBOX"
  awk -v x="$x" -v y="$y" -v w="$w" -v h="$h" -v fx="$1" -v d="$2" -v H=$HEIGHT \
    'BEGIN { b = y + h + d; if (b > H - 10) b = H - 10; printf "%d %d\n", x + fx * w, b }'
}

# A point of the panel at OFFSET_X OFFSET_Y from its top-left corner.
panel_point() {
  local x y w h
  read -r x y w h <<<"$(where panel)"
  echo $((x + $1)) $((y + $2))
}

# The viewer has drawn the scene into a capture: the background in a free corner, and the egg
# where the viewer last said it is, at least a third of its box lit. (The difference view shows a
# heat map, black where the sides agree: nothing to check there but that the layout says so.)
scene_drawn() {
  local box x y w h cover
  grep -q '"difference":true' "$LAYOUT" 2>/dev/null && return 0
  [ "$("$CHECK" coverage "$1" $(free_corner))" -eq 0 ] || return 1
  box=$(where egg 2>/dev/null) || return 1
  read -r x y w h <<<"$box"
  cover=$("$CHECK" coverage "$1" $box)
  [ "$cover" -gt $((w * h / 3)) ]
}

# The non-background share of the panel's box in a capture is at least MIN (the panel shows).
panel_shown() {
  local x y w h cover
  read -r x y w h <<<"$PANEL"
  cover=$("$CHECK" coverage "$1" $PANEL)
  awk -v c="$cover" -v a=$((w * h)) -v m="$2" 'BEGIN { exit !(c >= m * a) }'
}

# The X server answers (xvfb-run may hand over a display a moment before it accepts clients).
wait_display() {
  local deadline=$((SECONDS + TIMEOUT))
  until xdotool getdisplaygeometry >/dev/null 2>&1; do
    [ $SECONDS -gt $deadline ] && fail "the X server on $DISPLAY never answered"
    sleep 0.2
  done
}

# start_viewer [ARGS]: `eggshade view --width W --height H ARGS` in $CWD (default $WORK/cwd);
# SUBCOMMAND= (empty) starts it without `view`; VIEWER_CONFIG and VIEWER_HOME replace its
# XDG_CONFIG_HOME and HOME (an empty XDG_CONFIG_HOME counts as unset).
start_viewer() {
  wait_display
  WID=""
  # A fresh config directory and HOME: the test also checks where the viewer writes.
  (cd "${CWD:-$WORK/cwd}" && exec env XDG_CONFIG_HOME="${VIEWER_CONFIG-$WORK/config}" HOME="${VIEWER_HOME-$WORK/home}" EGGSHADE_GL_DEBUG=1 EGGSHADE_CHECK_DAMAGE=1 \
     "$EGGSHADE" ${SUBCOMMAND-view} --width $WIDTH --height $HEIGHT "$@" 2>"$WORK/stderr") &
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
  read_layout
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
    if "$CHECK" same "$prev" "$cur" 0 0 $WIDTH $HEIGHT 0 >/dev/null && scene_drawn "$cur"; then
      echo "$cur"
      return 0
    fi
    prev=$cur
  done
  return 1
}

# A 16x16 square at the bottom left of the window's part right of the panel, clear of the egg, the
# Probe window and the toasts (bottom right): only the background shows there.
free_corner() {
  local x y w h
  read -r x y w h <<<"$(where free)"
  echo $((x + 10)) $((HEIGHT - 26)) 16 16
}

# Waits until two captures in a row are alike (the viewer has drawn its last input), whatever
# they show: when the panel and the Probe window cover the whole window no background is left.
wait_settled() {
  local deadline=$((SECONDS + TIMEOUT)) prev cur
  prev=$(capture settled) || return 1
  while [ $SECONDS -le $deadline ]; do
    sleep 0.4
    cur=$(capture settled) || return 1
    "$CHECK" same "$prev" "$cur" 0 0 $WIDTH $HEIGHT 0 >/dev/null && return 0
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

# Waits until the viewer says it draws the widget NAME (layout log) and prints its box.
wait_widget() {
  local deadline=$((SECONDS + TIMEOUT)) box
  until box=$(where "w:$1"); do
    [ $SECONDS -gt $deadline ] && fail "the viewer never showed the widget $1"
    sleep 0.2
  done
  echo "$box"
}

# Waits until the widget NAME is no longer drawn (a menu or popup closed).
wait_widget_gone() {
  local deadline=$((SECONDS + TIMEOUT))
  while where "w:$1" >/dev/null; do
    [ $SECONDS -gt $deadline ] && fail "the widget $1 is still shown"
    sleep 0.2
  done
}

# Moves the pointer to the middle of the widget NAME; with "click", clicks it.
point_widget() {
  local x y w h
  read -r x y w h <<<"$(wait_widget "$1")"
  xdotool mousemove --window "$WID" $((x + w / 2)) $((y + h / 2))
  sleep 0.2
  [ "${2:-}" = click ] && xdotool click 1
  return 0
}

wait_title() {
  local deadline=$((SECONDS + TIMEOUT))
  until [ "$(xdotool getwindowname "$WID" 2>/dev/null)" = "$1" ]; do
    [ $SECONDS -gt $deadline ] && fail "the title is '$(xdotool getwindowname "$WID")', want '$1'"
    sleep 0.2
  done
}

# Waits until no toast is shown (they go after a few seconds): whole-window comparisons after one.
wait_no_toasts() {
  local deadline=$((SECONDS + TIMEOUT))
  while [ -n "$("$CHECK" json "$LAYOUT" /toasts)" ]; do
    [ $SECONDS -gt $deadline ] && fail "toasts still shown: $("$CHECK" json "$LAYOUT" /toasts)"
    sleep 0.3
  done
}

# Waits until a toast containing TEXT is shown.
wait_toast() {
  local deadline=$((SECONDS + TIMEOUT))
  until "$CHECK" json "$LAYOUT" /toasts | grep -qF -- "$1"; do
    [ $SECONDS -gt $deadline ] && fail "no toast saying '$1' (shown: $("$CHECK" json "$LAYOUT" /toasts))"
    sleep 0.2
  done
}

quit_viewer() {
  # With unsaved changes Ctrl+Q opens the unsaved-changes dialog, whose D quits without saving.
  # (Esc never quits: docs/viewer.md "Esc and quitting".)
  key ctrl+q
  local deadline=$((SECONDS + TIMEOUT))
  while kill -0 "$PID" 2>/dev/null; do
    [ $SECONDS -gt $deadline ] && fail "Ctrl+Q did not close the viewer"
    sleep 0.3
    if where dialog >/dev/null 2>&1 && kill -0 "$PID" 2>/dev/null; then key d; fi
  done
  wait_exit
}

# The viewer has exited (or exits within the timeout) with status 0 and no error on stderr.
wait_exit() {
  local deadline=$((SECONDS + TIMEOUT))
  while kill -0 "$PID" 2>/dev/null; do
    [ $SECONDS -gt $deadline ] && fail "the viewer did not exit"
    sleep 0.2
  done
  wait "$PID"
  local rc=$?
  PID=""
  [ $rc -eq 0 ] || fail "the viewer exited with $rc"
  # A case that breaks a shader on purpose allows the compiler's own messages (KHR_debug reports
  # them, but they are not GL errors: EGGSHADE_GL_DEBUG=1 would have made the exit status 1).
  if grep -v -E "${ALLOWED_STDERR:-^\$}" "$WORK/stderr" | grep -q "error"; then fail "the viewer reported an error"; fi
}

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
  local phong=$STABLE gouraud back flat
  key g
  gouraud=$(wait_changed "$phong" 0.003) || fail "G did not change the egg"
  # The shading mode is the view: saved with the scene, no unsaved mark (docs/viewer.md "What counts as unsaved").
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] || fail "G marked the scene unsaved"
  key p
  back=$(wait_changed "$gouraud" 0.003) || fail "P did not change the egg back"
  "$CHECK" same "$phong" "$back" $EGG 0.001 || fail "P did not restore the Phong image"
  key f
  flat=$(wait_changed "$back" 0.01) || fail "F did not change the egg"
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
  start_viewer --layout single --subdivisions 16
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
  read -r r g b < <("$CHECK" pixel "$cur" $(egg_point 0.5 0.5))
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
  start_viewer --layout single --subdivisions 16
  # Phong: the colour written equals the breakdown's total within one 8-bit step.
  for pt in "0.38 0.44" "0.58 0.65" "0.74 0.32" "0.22 0.79"; do
    # The Probe window opens at the right edge after the first probe and the egg is framed beside
    # it once the pointer leaves the scene (over the panel's title): each point is taken from where
    # the viewer says the egg is now.
    xdotool mousemove --window "$WID" $(panel_point 112 10)
    wait_stable >/dev/null || fail "unstable before probing at $pt"
    read_layout
    pt=$(egg_point $pt)
    cp "$log" "$prev" 2>/dev/null || : >"$prev"
    probe_click $pt
    wait_file_changed "$log" "$prev" || fail "Ctrl+click at $pt wrote no probe"
    out=$("$CHECK" probe "$log" phong 1) || fail "Phong probe at $pt: pixel vs total (max step, expected step, mode): $out; $(cat "$log")"
  done
  read_layout
  wait_stable >/dev/null || fail "unstable after probing"
  # The probe follows its point while the light moves: re-probed, new numbers, same (u, v).
  local u0 u1
  read -r _ _ _ u0 <<<"$out"
  cp "$log" "$prev"
  read -r bx by <<<"$(below_egg 0.1 140)"  # below the egg, clear of the panel and the Probe window
  drag 3 "$bx" "$by" $((bx + 200)) "$by"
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
  probe_click $(egg_point 0.38 0.44)
  wait_file_changed "$log" "$prev" || fail "Gouraud Ctrl+click wrote no probe"
  out=$("$CHECK" probe "$log" gouraud 255) || fail "Gouraud probe: $out"
  read -r _ expected _ <<<"$out"
  [ "$expected" -le 1 ] || fail "Gouraud: pixel differs from the interpolated vertex colours by $expected"
  # Side by side (C): the probe takes the shading of the egg under the pointer (Gouraud | Phong).
  key c
  wait_stable >/dev/null || fail "unstable after C"
  read_layout
  cp "$log" "$prev"
  probe_click $(egg_point 0.6 0.4 egg1)
  wait_file_changed "$log" "$prev" || fail "side by side: no probe on the right egg"
  out=$("$CHECK" probe "$log" phong 1) || fail "side by side, right egg: want Phong within 1: $out"
  cp "$log" "$prev"
  probe_click $(egg_point 0.4 0.4 egg0)
  wait_file_changed "$log" "$prev" || fail "side by side: no probe on the left egg"
  "$CHECK" probe "$log" gouraud 255 >/dev/null || fail "side by side, left egg: want Gouraud: $(cat "$log")"
  # A probe click on the background ends the probe (and logs a miss).
  cp "$log" "$prev"
  probe_click $(below_egg 0.06 150)
  wait_file_changed "$log" "$prev" || fail "a background Ctrl+click wrote nothing"
  [ "$("$CHECK" probe "$log" phong 1)" = "no hit" ] || fail "background probe: $(cat "$log")"
  quit_viewer
  # An EGGSHADE_PROBE_LOG that cannot be written is a warning, and the viewer goes on (it used
  # to exit, losing unsaved work).
  export EGGSHADE_PROBE_LOG=/nonexistent-dir/probe.json
  WID=""  # a new viewer, a new window
  start_viewer --layout single --subdivisions 16
  probe_click 470 330
  local deadline=$((SECONDS + TIMEOUT))
  until grep -q '^eggshade: warning: EGGSHADE_PROBE_LOG: /nonexistent-dir/probe.json: .*the probe log is off' "$WORK/stderr"; do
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
  start_viewer --layout single --subdivisions 16 --shaders "$dir"
  local orig=$STABLE edited broken fixed redx bluex
  local px py pw ph
  read -r px py pw ph <<<"$PANEL"
  local LOGAREA="$px $py $pw 260"  # the Shaders section at the top of the panel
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

# open_by_path FROM NAME [MIN REGION]: opens NAME through the Scene section's path field (O, type,
# Enter) from the capture FROM; prints the capture once REGION (the panel) differs by MIN.
open_by_path() {
  local from=$1 name=$2 min=${3:-0.002} region=${4:-$PANEL} focused typed answered rc
  key o
  focused=$(wait_differ "$from" 0.0005 "$PANEL") || fail "O did not focus the path field"
  xdotool type --delay 40 "$name"
  typed=$(wait_differ "$focused" 0.0005 "$PANEL") || fail "typing $name showed nothing"
  # Dear ImGui 1.86 reads Enter as a key held during a frame: held until the panel answers.
  xdotool keydown Return
  answered=$(wait_differ "$typed" "$min" "$region")
  rc=$?
  xdotool keyup Return
  [ $rc -eq 0 ] || fail "opening $name showed nothing"
  echo "$answered"
}

case_open_bad_scene() {
  printf '{"lights":[{"attenuation":{"linear":-1}}]}\n' >"$WORK/cwd/bad.json"
  printf '{"lights":[{"diffuse":[0,1,0]}]}\n' >"$WORK/cwd/good.json"
  start_viewer --layout single
  local start=$STABLE failed opened
  # O opens the Scene section and focuses its path field (all selected: typing replaces it).
  failed=$(open_by_path "$start" bad.json) || exit 1
  "$CHECK" same "$start" "$failed" $EGG 0.001 || fail "a failed Open changed the scene"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] ||
    fail "a failed Open changed the title: $(xdotool getwindowname "$WID")"
  kill -0 "$PID" 2>/dev/null || fail "the viewer exited on a bad scene file"
  "$CHECK" differ "$start" "$failed" $PANEL 0.002 >/dev/null || fail "no message in the panel"
  # The same field opens a good file: the path works, so the bad file's refusal was the check.
  failed=$(wait_stable) || fail "unstable after the failed Open"  # the field is inactive again
  opened=$(open_by_path "$failed" good.json 0.05 "$EGG") || exit 1
  [ "$(xdotool getwindowname "$WID")" = "eggshade - good.json" ] ||
    fail "after opening good.json the title is $(xdotool getwindowname "$WID")"
  quit_viewer
}

case_window_survival() {
  start_viewer --layout single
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

# The framing: the egg is centred in the area beside the panel and never drawn under it, at
# 1280x800 and 900x600, zoomed in too.
case_framing() {
  local size
  for size in "1280 800" "900 600"; do
    read -r WIDTH HEIGHT <<<"$size"
    rm -f "$LAYOUT"
    start_viewer --layout single
    local panel_right egg_left gap
    read -r px _ pw _ <<<"$(where panel)"
    read -r egg_left _ _ _ <<<"$(where egg)"
    panel_right=$((px + pw))
    [ "$egg_left" -ge "$panel_right" ] || fail "$size: the egg (from x $egg_left) reaches under the panel (to x $panel_right)"
    # Zoomed in, the egg is larger than the area: it is cut at the area's edge, not drawn on.
    xdotool mousemove --window "$WID" $(egg_point 0.5 0.5)
    xdotool click --repeat 8 --delay 60 4
    local zoomed
    zoomed=$(wait_changed "$STABLE" 0.05 "$SCENE") || fail "$size: zooming did not change the view"
    read -r sx _ _ _ <<<"$(where free)"
    # The gap between the panel and the scene area shows no egg pixel (only the background).
    gap=$("$CHECK" coverage "$zoomed" "$panel_right" 0 $((sx - panel_right > 2 ? sx - panel_right - 1 : 1)) "$HEIGHT")
    [ "$gap" -eq 0 ] || fail "$size: zoomed in, $gap egg pixels between the panel and the scene area"
    quit_viewer
    WID=""
  done
}

# C: two whole eggs of the same size, each with both lights' highlights; G over the left egg
# changes the left egg only.
case_side_by_side() {
  WIDTH=1280 HEIGHT=800
  start_viewer --layout single
  key c
  local side
  side=$(wait_changed "$STABLE" 0.05 "$SCENE") || fail "C did not change the view"
  read_layout
  local e0 e1 x0 y0 w0 h0 x1 y1 w1 h1
  e0=$(where egg0) && e1=$(where egg1) || fail "C: the viewer shows no two eggs: $(cat "$LAYOUT")"
  read -r x0 y0 w0 h0 <<<"$e0"
  read -r x1 y1 w1 h1 <<<"$e1"
  [ $((w0 - w1)) -ge -1 ] && [ $((w0 - w1)) -le 1 ] && [ $((h0 - h1)) -ge -1 ] && [ $((h0 - h1)) -le 1 ] ||
    fail "the two eggs differ in size: $e0 vs $e1"
  [ $((x0 + w0)) -le "$x1" ] || [ $((y0 + h0)) -le "$y1" ] || fail "the two eggs overlap: $e0 and $e1"
  local box red blue
  for box in "$e0" "$e1"; do
    read -r red blue < <("$CHECK" centroid "$side" $box)
    awk -v r="$red" -v b="$blue" 'BEGIN { exit !(r > 0 && b > 0 && r < b) }' ||
      fail "an egg ($box) without both lights, red left of blue (red x $red, blue x $blue)"
    [ "$("$CHECK" highlights "$side" $box)" -gt 30 ] || fail "no highlight in the egg at $box"
  done
  xdotool mousemove --window "$WID" $(egg_point 0.5 0.5 egg0)
  sleep 0.2
  key f
  local flat
  flat=$(wait_changed "$side" 0.01 "$e0") || fail "F over the left egg did not change it"
  "$CHECK" same "$side" "$flat" $e1 0.001 || fail "F over the left egg changed the right one"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] ||
    fail "a side's shading marked the scene unsaved: $(xdotool getwindowname "$WID")"
  quit_viewer
}

# D: the heat map of |left - right| and its numbers, against the difference of two `render` images.
case_difference() {
  start_viewer --layout single
  key d
  local heat
  heat=$(wait_changed "$STABLE" 0.05 "$SCENE") || fail "D did not change the view"
  read_layout
  local ax ay aw ah
  read -r ax ay aw ah <<<"$(python3 -c 'import json,sys; a=json.load(open(sys.argv[1]))["scene_area"]; print(*[round(v) for v in a])' "$LAYOUT")"
  local r=(--width "$aw" --height "$ah" --samples 4)
  "$EGGSHADE" render "${r[@]}" --shading gouraud -o "$WORK/left.png" &&
    "$EGGSHADE" render "${r[@]}" --shading phong -o "$WORK/right.png" &&
    printf '{"background":[0,0,0]}' >"$WORK/black.json" && printf '{"background":[1,1,1]}' >"$WORK/white.json" &&
    "$EGGSHADE" render "${r[@]}" --scene "$WORK/black.json" -o "$WORK/on-black.png" &&
    "$EGGSHADE" render "${r[@]}" --scene "$WORK/white.json" -o "$WORK/on-white.png" || fail "render failed"
  "$CHECK" heat "$WORK/left.png" "$WORK/right.png" 4 $WIDTH $HEIGHT "$ax" "$ay" "$WORK/heat.png"
  # The heat map shown is the documented scale of the two renders (overlays and labels aside:
  # compared over the egg's box).
  "$CHECK" same "$heat" "$WORK/heat.png" $EGGBOX 0.005 || fail "the heat map differs from |render left - render right|"
  local expected shown
  expected=$("$CHECK" diffstats "$WORK/left.png" "$WORK/right.png" "$WORK/on-black.png" "$WORK/on-white.png")
  shown=$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1]))["difference"]; print(d["egg_pixels"], d["mean"], d["max"], d["share_over_4"], d["share_over_16"])' "$LAYOUT")
  python3 - "$expected" "$shown" <<'PY' || fail "the numbers shown ($shown) differ from the renders' ($expected)"
import sys
e = [float(v) for v in sys.argv[1].split()]
s = [float(v) for v in sys.argv[2].split()]
ok = abs(e[0] - s[0]) <= 0.005 * e[0] and abs(e[1] - s[1]) <= 0.05 and e[2] == s[2] \
    and abs(e[3] - s[3]) <= 0.002 and abs(e[4] - s[4]) <= 0.002
print("expected", e, "shown", s)
sys.exit(0 if ok else 1)
PY
  quit_viewer
}


# --- viewer polish (docs/viewer.md): Esc, the unsaved-changes dialog, files, undo, focus ---

case_escape_popups() {
  start_viewer --layout single
  local start=$STABLE open closed
  # A combo's list open: Esc closes it, and only it.
  point_widget "light rig" click
  open=$(wait_changed "$start" 0.002 "$PANEL") || fail "clicking the light rig combo showed no list"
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

# Every window's content within its right edge, as the viewer measures it (overflow 0).
no_text_cut() {
  local name value
  for name in panel probe_window; do
    value=$("$CHECK" json "$LAYOUT" "/overflow/$name") || fail "the viewer did not measure the $name"
    awk -v v="$value" 'BEGIN { exit !(v == 0) }' || fail "$1: text cut at the $name's edge ($value points past it)"
  done
}

# The panel with the most text it shows: every section open (View > Expand all), the Probe window,
# a solo banner.
show_everything() {
  point_widget menu.view click
  point_widget menu.expand_all_sections click
  wait_widget_gone menu.expand_all_sections
  # The egg is framed beside the panel: where it is now, not where it was when the viewer started.
  wait_settled || fail "unstable after Expand all"
  read_layout
  probe_click $(egg_point 0.4 0.4)
  local deadline=$((SECONDS + TIMEOUT))
  until where probe_window >/dev/null; do
    [ $SECONDS -gt $deadline ] && fail "the probe click at $(egg_point 0.4 0.4) showed no Probe window"
    sleep 0.2
  done
  key shift+1
  sleep 0.5
}

wait_ui_scale() {
  local deadline=$((SECONDS + TIMEOUT))
  until [ "$("$CHECK" json "$LAYOUT" /ui_scale)" = "$1" ]; do
    [ $SECONDS -gt $deadline ] && fail "UI scale $("$CHECK" json "$LAYOUT" /ui_scale), want $1"
    sleep 0.2
  done
}

case_legible_panel() {
  WIDTH=1920 HEIGHT=1080
  start_viewer --layout single --subdivisions 16
  show_everything
  key ctrl+equal
  key ctrl+equal
  wait_ui_scale 1.5
  wait_no_toasts
  wait_settled || fail "unstable at UI scale 1.5"
  no_text_cut "1920x1080 at UI scale 1.5"
  grep -qx 'ui-scale=1.500000' "$WORK/config/eggshade/settings.txt" || fail "the UI scale is not kept in the config"
  quit_viewer
  # The next run starts at the scale kept; the smaller windows at 1.5, then all three at 1.
  start_viewer --layout single --subdivisions 16
  wait_ui_scale 1.5
  show_everything
  local size scale
  for scale in 1.5 1.0; do
    [ $scale = 1.0 ] && { key ctrl+0; wait_ui_scale 1.0; }
    for size in "1280 800" "900 600" "1920 1080"; do
      xdotool windowsize "$WID" $size
      WIDTH=${size% *} HEIGHT=${size#* }
      sleep 1
      wait_settled || fail "unstable at $size"
      no_text_cut "$size at UI scale $scale"
    done
  done
  quit_viewer
}

# The pointer to the scene's bottom-left corner: no tooltip of the panel's over the egg.
away_from_panel() {
  xdotool mousemove --window "$WID" $(free_corner | awk '{ print $1, $2 }')
  sleep 0.2
}

case_typed_value() {
  start_viewer --layout single
  local start=$STABLE typed applied refused
  # Typing into the subdivisions box changes nothing until Enter: no "1" before the "16".
  point_widget value:egg.subdivisions click
  away_from_panel
  xdotool type --delay 80 16
  typed=$(wait_differ "$start" 0.0002 "$PANEL") || fail "typing showed nothing in the box"
  sleep 1
  "$CHECK" same "$start" "$(capture typing)" $EGG 0 || fail "the mesh changed before Enter"
  key Return
  applied=$(wait_changed "$start" 0.003) || fail "Enter did not apply N = 16"
  # An odd value is refused under the slider, the mesh stays.
  point_widget value:egg.subdivisions click
  away_from_panel
  xdotool type --delay 80 15
  key Return
  refused=$(wait_differ "$applied" 0.002 "$PANEL") || fail "no refusal shown for 15"
  "$CHECK" same "$applied" "$refused" $EGG 0 || fail "an odd N changed the mesh"
  quit_viewer
}

# Cases of later features live in cases/*.sh, one file a topic (tests/window/CMakeLists.txt
# finds every case_* function in this file and in those).
for cases_file in "$(dirname "$0")"/cases/*.sh; do
  [ -e "$cases_file" ] || continue
  # shellcheck source=/dev/null
  . "$cases_file"
done

declare -F "case_$CASE" >/dev/null || fail "no window test case '$CASE'"
"case_$CASE"
echo "ok ($CASE)"
