#!/bin/bash
# Atomic output: an existing file survives a write that fails for lack of space (a small tmpfs)
# or a process killed mid-write; the rename is all-or-nothing. Every output of eggshade (PNG,
# OBJ, and the viewer's scene saves) goes through the same writer, writeFileAtomically().
# Usage: test_atomic_output.sh PATH/TO/eggshade
set -u
EGGSHADE=$(realpath "$1")
work=$(mktemp -d)
trap 'umount "$work/small" 2>/dev/null; rm -rf "$work"' EXIT
passed=0 failed=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }

# 1. A full disk: a 256 KiB tmpfs, an existing file in it, a 30 MB OBJ that cannot fit. As root
# the tmpfs is mounted in a private mount namespace (inside a chroot, where / is no mount point,
# propagation cannot be changed: then the namespace keeps it and the trap unmounts); otherwise
# in a user namespace.
if [[ $(id -u) == 0 ]]; then
  ns=(unshare --mount --propagation private)
  "${ns[@]}" true 2>/dev/null || ns=(unshare --mount --propagation unchanged)
else
  ns=(unshare --user --map-root-user --mount)
fi
mkdir "$work/small"
"${ns[@]}" bash -c '
  set -u; dir=$1; eggshade=$2
  mount -t tmpfs -o size=256k tmpfs "$dir" || exit 3
  printf "the old file\n" >"$dir/egg.obj"
  "$eggshade" mesh --subdivisions 512 --output "$dir/egg.obj" 2>"$dir/../err"; rc=$?
  [[ $rc == 1 ]] || { echo "exit $rc, expected 1"; exit 1; }
  [[ $(cat "$dir/egg.obj") == "the old file" ]] || { echo "the existing file was damaged"; exit 1; }
  [[ -z $(ls -A "$dir" | grep -F .tmp-) ]] || { echo "temporary file left: $(ls -A "$dir")"; exit 1; }
  exit 0
' _ "$work/small" "$EGGSHADE"
rc=$?
if [[ $rc == 0 ]]; then pass; else fail "full disk (rc $rc): $(cat "$work/err" 2>/dev/null)"; fi
if grep -q '^eggshade: error: .*egg\.obj: write failed: No space left on device$' "$work/err"; then pass
else fail "full disk: message was: $(cat "$work/err")"; fi

# 2. Killed mid-write: after SIGKILL at any moment the target is the old file or the whole new one.
"$EGGSHADE" mesh --subdivisions 1024 --output "$work/complete.obj" || fail "reference mesh"
size=$(stat -c %s "$work/complete.obj")
for delay in 0.05 0.3 0.6 1.0 1.5; do
  printf 'the old file\n' >"$work/egg.obj"
  "$EGGSHADE" mesh --subdivisions 1024 --output "$work/egg.obj" &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  if [[ $(cat "$work/egg.obj") == "the old file" ]] || cmp -s "$work/egg.obj" "$work/complete.obj"; then pass
  else fail "killed after ${delay}s: egg.obj is neither old nor complete ($(stat -c %s "$work/egg.obj") of $size bytes)"; fi
  rm -f "$work"/egg.obj.tmp-*  # a killed process cannot remove its temporary file; the target is safe
done

# 3. A read-only directory: no file appears (root bypasses permissions, so run as nobody there).
mkdir "$work/ro" && printf 'old' >"$work/ro/out.png" && chmod 555 "$work/ro"
run=("$EGGSHADE")
if [[ $(id -u) == 0 ]]; then
  chmod 755 "$work" && cp "$EGGSHADE" "$work/eggshade-copy" && run=(setpriv --reuid=65534 --regid=65534 --clear-groups "$work/eggshade-copy")
fi
"${run[@]}" render --width 16 --height 16 --output "$work/ro/out.png" 2>"$work/err"
rc=$?
[[ $rc == 1 && $(cat "$work/ro/out.png") == old && $(ls -A "$work/ro") == out.png ]] && pass \
  || fail "read-only directory: rc $rc, $(ls -A "$work/ro"), $(cat "$work/err")"
grep -q 'Permission denied' "$work/err" && pass || fail "read-only directory message: $(cat "$work/err")"

echo "atomic: $passed passed, $failed failed"
[[ $failed == 0 ]]
