#!/usr/bin/env bash
# Runs one window test case in its own Xvfb server: run_window_test.sh CASE EGGSHADE CHECKER WORKDIR
# Xvfb picks a free display itself and reports it once it accepts clients (-displayfd), which
# `xvfb-run -a` does not: it guesses a number and can hand over a server that is still dying.
# -noreset: a case that runs the viewer twice must not connect while the server resets after
# the first one's exit (seen: "Failed to open display" on the second start).
set -u
here=$(cd "$(dirname "$0")" && pwd)
work=$4
mkdir -p "$work.x"
numberfile="$work.x/display"
: >"$numberfile"
Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp -noreset 3>"$numberfile" 2>"$work.x/xvfb.log" &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; wait $xvfb 2>/dev/null' EXIT
for _ in $(seq 1 300); do
  [ -s "$numberfile" ] && break
  kill -0 $xvfb 2>/dev/null || { echo "FAIL: Xvfb did not start:"; cat "$work.x/xvfb.log"; exit 1; }
  sleep 0.1
done
[ -s "$numberfile" ] || { echo "FAIL: Xvfb reported no display in 30 s"; exit 1; }
DISPLAY=":$(head -1 "$numberfile")" bash "$here/window_cases.sh" "$@"
