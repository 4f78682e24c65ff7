#!/bin/bash
# Atomic output: an existing file survives a write that fails for lack of space (a small tmpfs)
# or a process killed mid-write; the rename is all-or-nothing. Every output of eggshade (PNG,
# OBJ, and the viewer's scene saves) goes through the same writer, writeFileAtomically().
# Then what is at the path (docs/robustness.md): devices and FIFOs written in place,
# never replaced; sockets and directories refused; links followed; mode and owner kept; hard
# links and inputs never replaced; names up to NAME_MAX; and temporary files removed when
# SIGINT, SIGTERM, SIGHUP or SIGXFSZ ends the write, the signal then ending the process.
# Usage: test_atomic_output.sh PATH/TO/eggshade
set -u
EGGSHADE=$(realpath "$1")
work=$(mktemp -d)
trap 'umount "$work/small" "$work/nodes" 2>/dev/null; chmod -R u+rwx "$work" 2>/dev/null; rm -rf "$work"' EXIT
passed=0 failed=0 skipped=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }
skip() { skipped=$((skipped + 1)); echo "SKIP: $*"; }  # said, never silent
no_temporary() { [[ -z $(ls -A "$1" | grep -F .tmp-) ]]; }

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

# 4. Device nodes at the output path are written in place, never renamed over. A real device
# node needs root (mknod), in a private mount namespace on a tmpfs of its own, as in 1; without
# root, a user namespace bind-mounts /dev/null and /dev/full over files instead.
mkdir "$work/nodes"
"${ns[@]}" bash -c '
  set -u; dir=$1; eggshade=$2
  mount -t tmpfs -o size=1m tmpfs "$dir" || exit 3
  if [[ $(id -u) == 0 ]] && mknod "$dir/null.png" c 1 3 2>/dev/null && mknod "$dir/full.obj" c 1 7; then :
  else
    trap '\''umount "$dir/null.png" "$dir/full.obj" 2>/dev/null'\'' EXIT  # where the namespace may share mounts
    touch "$dir/null.png" "$dir/full.obj" && mount --bind /dev/null "$dir/null.png" && mount --bind /dev/full "$dir/full.obj" || exit 3
  fi
  "$eggshade" render --width 8 --height 8 --output "$dir/null.png" || { echo "render to a null device: exit $?"; exit 1; }
  [[ -c $dir/null.png && $(stat -c %t,%T "$dir/null.png") == 1,3 ]] || { echo "the null device was replaced: $(ls -l "$dir/null.png")"; exit 1; }
  "$eggshade" mesh --subdivisions 8 --output "$dir/full.obj" 2>"$dir/../full-err"; rc=$?
  [[ $rc == 1 && -c $dir/full.obj ]] || { echo "mesh to a full device: exit $rc, $(ls -l "$dir/full.obj")"; exit 1; }
  grep -q "write failed: No space left on device" "$dir/../full-err" || { echo "full device: $(cat "$dir/../full-err")"; exit 1; }
  [[ -z $(ls -A "$dir" | grep -F .tmp-) ]] || { echo "temporary file left: $(ls -A "$dir")"; exit 1; }
  exit 0
' _ "$work/nodes" "$EGGSHADE" >"$work/nodes-out" 2>&1
rc=$?
if [[ $rc == 0 ]]; then pass
elif [[ $rc == 3 ]]; then skip "device nodes: no private mount namespace here ($(tail -n 1 "$work/nodes-out"))"
else fail "device nodes: $(cat "$work/nodes-out")"; fi

# 5. FIFOs: written in place when a process reads them; at once an error when none does.
mkfifo "$work/fifo.png"
timeout 20 "$EGGSHADE" render --width 8 --height 8 --output "$work/fifo.png" 2>"$work/err"
rc=$?
[[ $rc == 1 && -p $work/fifo.png ]] && grep -q 'fifo.png: is a FIFO (named pipe) that no process is reading' "$work/err" && pass \
  || fail "FIFO without a reader: exit $rc, $(cat "$work/err")"
timeout 20 cat "$work/fifo.png" >"$work/from-fifo.png" &
reader=$!
timeout 20 "$EGGSHADE" render --width 8 --height 8 --output "$work/fifo.png" 2>"$work/err"
rc=$?
wait "$reader"
[[ $rc == 0 && -p $work/fifo.png && $(identify -format '%w %h' "$work/from-fifo.png" 2>/dev/null) == "8 8" ]] && pass \
  || fail "FIFO with a reader: exit $rc, $(cat "$work/err")"
# Standard output by name: a pipe is written into; a redirected regular file is replaced
# through the link. (/proc/self/fd/1 is what /dev/stdout links to; named through a link of our
# own, since output names end in .png, and not through /dev/stdout, because an eggshade without
# these rules, run as root, would rename its PNG over /dev/stdout itself.)
ln -s /proc/self/fd/1 "$work/stdout.png"
"$EGGSHADE" render --width 8 --height 8 --output "$work/stdout.png" 2>"$work/err" | cat >"$work/piped.png"
[[ ${PIPESTATUS[0]} == 0 && $(identify -format '%w %h' "$work/piped.png" 2>/dev/null) == "8 8" ]] && pass \
  || fail "--output /proc/self/fd/1 into a pipe: $(cat "$work/err")"
"$EGGSHADE" render --width 8 --height 8 --output "$work/stdout.png" >"$work/redirected.png" 2>"$work/err"
[[ $? == 0 && $(identify -format '%w %h' "$work/redirected.png" 2>/dev/null) == "8 8" ]] && pass \
  || fail "--output /proc/self/fd/1 into a file: $(cat "$work/err")"

# 6. A socket and a directory are refused, and left as they were.
python3 -c 'import socket, sys; socket.socket(socket.AF_UNIX).bind(sys.argv[1])' "$work/socket.png"
"$EGGSHADE" render --width 8 --height 8 --output "$work/socket.png" 2>"$work/err"
rc=$?
[[ $rc == 1 && -S $work/socket.png ]] && grep -q 'socket.png: is a socket' "$work/err" && pass || fail "socket: exit $rc, $(cat "$work/err")"
mkdir "$work/dir.png"
"$EGGSHADE" render --width 8 --height 8 --output "$work/dir.png" 2>"$work/err"
rc=$?
[[ $rc == 1 && -d $work/dir.png ]] && grep -q 'dir.png: is a directory' "$work/err" && pass || fail "directory: exit $rc, $(cat "$work/err")"

# 7. Symbolic links are followed: the link stays, its target is replaced (or created).
mkdir "$work/links" && printf 'old' >"$work/links/target.png" && ln -s target.png "$work/links/link.png"
"$EGGSHADE" render --width 8 --height 8 --output "$work/links/link.png" 2>"$work/err"
[[ $? == 0 && -L $work/links/link.png && $(readlink "$work/links/link.png") == target.png &&
   $(identify -format '%w' "$work/links/target.png" 2>/dev/null) == 8 ]] && pass || fail "symbolic link: $(ls -l "$work/links") $(cat "$work/err")"
ln -s new.png "$work/links/dangling.png"
"$EGGSHADE" render --width 8 --height 8 --output "$work/links/dangling.png" 2>"$work/err"
[[ $? == 0 && -L $work/links/dangling.png && -f $work/links/new.png ]] && pass || fail "dangling link: $(ls -l "$work/links") $(cat "$work/err")"
no_temporary "$work/links" && pass || fail "links: temporary file left: $(ls -A "$work/links")"

# 8. The mode of a replaced file is kept (a private file stays private), and, as root, its owner.
printf 'old' >"$work/private.png" && chmod 600 "$work/private.png"
[[ $(id -u) == 0 ]] && chown 65534:65534 "$work/private.png"
"$EGGSHADE" render --width 8 --height 8 --output "$work/private.png" 2>"$work/err"
[[ $? == 0 && $(stat -c %a "$work/private.png") == 600 ]] && pass || fail "mode not kept: $(stat -c '%a %U' "$work/private.png") $(cat "$work/err")"
if [[ $(id -u) == 0 ]]; then
  [[ $(stat -c %u:%g "$work/private.png") == 65534:65534 ]] && pass || fail "owner not kept: $(stat -c %u:%g "$work/private.png")"
else
  skip "owner of a replaced file: only root can give a file to another user"
fi

# 9. A file with other hard links is refused (replacing it would cut it off from them).
printf 'old' >"$work/linked.png" && ln "$work/linked.png" "$work/other-name.png"
"$EGGSHADE" render --width 8 --height 8 --output "$work/linked.png" 2>"$work/err"
rc=$?
[[ $rc == 1 && $(cat "$work/linked.png") == old && $(stat -c %h "$work/other-name.png") == 2 ]] &&
  grep -q 'has 2 hard links' "$work/err" && pass || fail "hard link: exit $rc, $(cat "$work/err")"

# 10. --output (or --screenshot) equal to the scene read is refused, however it is spelt.
mkdir "$work/inputs" && "$EGGSHADE" scene >"$work/inputs/scene.json" && cp "$work/inputs/scene.json" "$work/scene-copy.json"
ln -s scene.json "$work/inputs/scene-link.json"
# Output names end in .png: the scene is reached through a link of such a name, or is itself
# named so (an input's name is not looked at).
cp "$work/inputs/scene.json" "$work/inputs/scene.png"
ln -s scene.json "$work/inputs/scene-link.png"
for spelling in "$work/inputs/scene.png" "$work/inputs/./scene.png" "$work/inputs/../inputs/scene.png" "$work/inputs/scene-link.png"; do
  [[ $spelling == *link* ]] && scene=$work/inputs/scene.json || scene=$work/inputs/scene.png
  "$EGGSHADE" render --scene "$scene" --width 8 --height 8 --output "$spelling" 2>"$work/err"
  rc=$?
  [[ $rc == 1 ]] && cmp -s "$scene" "$work/scene-copy.json" && grep -q 'is the scene file that --scene reads' "$work/err" \
    && pass || fail "output = scene as $spelling: exit $rc, $(cat "$work/err")"
done
"$EGGSHADE" view --scene "$work/inputs/scene-link.json" --frames 1 --screenshot "$work/inputs/scene-link.png" 2>"$work/err"
rc=$?
[[ $rc == 1 ]] && cmp -s "$work/inputs/scene.json" "$work/scene-copy.json" && grep -q 'is the scene file that --scene reads' "$work/err" \
  && pass || fail "screenshot = scene: exit $rc, $(cat "$work/err")"

# 11. Names of 250 to 255 bytes (NAME_MAX): the temporary name must not push them over it.
for length in 250 251 255; do
  name=$(head -c $((length - 4)) /dev/zero | tr '\0' n).obj
  "$EGGSHADE" mesh --subdivisions 4 --output "$work/$name" 2>"$work/err"
  [[ $? == 0 && -s $work/$name ]] && pass || fail "a $length-byte name: $(cat "$work/err")"
  rm -f "$work/$name"
done
name=$(head -c 248 /dev/zero | tr '\0' n)$'\xc3\xa9'.obj  # 254 bytes, a 2-byte character at the cut
"$EGGSHADE" mesh --subdivisions 4 --output "$work/$name" 2>"$work/err"
[[ $? == 0 && -s $work/$name ]] && pass || fail "a 254-byte name ending in UTF-8: $(cat "$work/err")"
no_temporary "$work" && pass || fail "long names: temporary file left"

# 12. Signals during a write: the temporary file is removed, then the signal ends the process
# (exit status 128 + N). The write is held in fsync for 3 s by strace's fault injection, so the
# signal always arrives while the temporary file exists. env --default-signal: a background job
# of a script starts with SIGINT ignored, and an ignored signal is left ignored.
if strace -o /dev/null -e trace=none true 2>/dev/null; then
  for sig in INT TERM HUP; do
    mkdir "$work/sig-$sig"
    # (LeakSanitizer cannot run under ptrace: off, should this be a sanitizer build.)
    env --default-signal=INT,TERM,HUP ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
      strace -f -o /dev/null -e trace=fsync -e inject=fsync:delay_enter=3000000 \
      "$EGGSHADE" mesh --subdivisions 64 --output "$work/sig-$sig/egg.obj" &
    tracer=$!
    for _ in $(seq 200); do ls -A "$work/sig-$sig" | grep -q .tmp- && break; sleep 0.05; done
    kill -"$sig" "$(ps -o pid= --ppid "$tracer" | tr -d ' ')"
    wait "$tracer" 2>/dev/null
    rc=$?
    [[ $rc == $((128 + $(kill -l "$sig"))) && -z $(ls -A "$work/sig-$sig") ]] && pass \
      || fail "SIG$sig during a write: exit $rc, left: $(ls -A "$work/sig-$sig")"
  done
else
  skip "signals during a write: strace cannot trace here (ptrace not permitted)"
fi
mkdir "$work/sig-XFSZ"
{ (ulimit -f 64; exec "$EGGSHADE" mesh --subdivisions 256 --output "$work/sig-XFSZ/egg.obj"); } 2>/dev/null
rc=$?
[[ $rc == $((128 + $(kill -l XFSZ))) && -z $(ls -A "$work/sig-XFSZ") ]] && pass \
  || fail "SIGXFSZ (ulimit -f) during a write: exit $rc, left: $(ls -A "$work/sig-XFSZ")"

echo "atomic: $passed passed, $failed failed, $skipped skipped"
[[ $failed == 0 ]]
