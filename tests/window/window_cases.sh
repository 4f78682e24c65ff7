#!/usr/bin/env bash
# Window tests: drives the real viewer under Xvfb with xdotool and checks its captured images.
# Usage (with DISPLAY set to a fresh Xvfb, see run_window_test.sh): window_cases.sh CASE EGGSHADE CHECKER WORKDIR
# Waits poll for a condition (a changed or a stable image) instead of sleeping a fixed time, so
# a slow machine (2 cores, llvmpipe) only makes the tests slower, not flaky.
set -u -o pipefail
# run_window_test.sh's trace: where the case was when its watchdog stopped it.
if [ -n "${EGGSHADE_CASE_TRACE:-}" ]; then
  exec 19>>"$EGGSHADE_CASE_TRACE"
  BASH_XTRACEFD=19
  PS4='+ ${SECONDS}s '
  set -x
fi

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
  # The window as it was when the case gave up, beside the captures the case took.
  [ -n "$WID" ] && timeout 20 import -window "$WID" "PNG24:$SHOTS/$(date +%s%N)-at-failure.png" 2>/dev/null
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
  # `timeout`: one capture that hangs (the X server busy) is retried, not waited on for ever.
  until timeout 20 import -window "$WID" "PNG24:$out" 2>/dev/null; do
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

# The cases live in cases/*.sh, one file a topic, over the helpers above (tests/window/CMakeLists.txt
# finds every case_* function in those files and in this one).
for cases_file in "$(dirname "$0")"/cases/*.sh; do
  [ -e "$cases_file" ] || continue
  # shellcheck source=/dev/null
  . "$cases_file"
done

declare -F "case_$CASE" >/dev/null || fail "no window test case '$CASE'"
"case_$CASE"
echo "ok ($CASE)"
