#!/usr/bin/env bash
# Without a display the viewer exits 1 with one error line that points to `eggshade render`.
set -u
EGGSHADE=$1
err=$(mktemp)
trap 'rm -f "$err"' EXIT
for args in "view" "" "view --frames 1 --screenshot /tmp/eggshade-no-display.png"; do
  # shellcheck disable=SC2086
  env -u DISPLAY -u WAYLAND_DISPLAY timeout 30 "$EGGSHADE" $args 2>"$err" >/dev/null
  rc=$?
  [ $rc -eq 1 ] || { echo "FAIL: 'eggshade $args' without a display exited $rc, want 1"; exit 1; }
  [ "$(wc -l <"$err")" -eq 1 ] || { echo "FAIL: want one line, got:"; cat "$err"; exit 1; }
  grep -q '^eggshade: error: .*display.*eggshade render' "$err" ||
    { echo "FAIL: the line must say there is no display and point to eggshade render:"; cat "$err"; exit 1; }
done
[ ! -e /tmp/eggshade-no-display.png ] || { echo "FAIL: a screenshot was written without a display"; exit 1; }
echo "ok: $(cat "$err")"
