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
# The case runs in a process group of its own, traced into $work.x/trace (each line with the
# case's seconds), under a watchdog: one that runs past CASE_LIMIT seconds (less than ctest's
# TIMEOUT of 300) is stopped with what it was doing said (the trace's last lines and every process
# of the group, with the kernel function each waits in), where a ctest timeout says nothing.
limit=${EGGSHADE_WINDOW_CASE_LIMIT:-270}
: >"$work.x/trace"
DISPLAY=":$(head -1 "$numberfile")" EGGSHADE_CASE_TRACE="$work.x/trace" setsid --wait bash "$here/window_cases.sh" "$@" &
case_pid=$!
for _ in $(seq 1 $((limit * 5))); do
  kill -0 $case_pid 2>/dev/null || break
  sleep 0.2
done
if kill -0 $case_pid 2>/dev/null; then
  echo "FAIL ($1): the case ran past ${limit} s; its last steps:"
  tail -n 25 "$work.x/trace"
  echo "--- its processes:"
  ps -o pid,etime,stat,wchan:24,args -g $case_pid
  [ -s "$work/stderr" ] && { echo "--- viewer stderr:"; tail -n 20 "$work/stderr"; }
  kill -TERM -- -$case_pid 2>/dev/null
  sleep 1
  kill -KILL -- -$case_pid 2>/dev/null
  wait $case_pid 2>/dev/null
  exit 1
fi
wait $case_pid
