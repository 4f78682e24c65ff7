#!/bin/bash
# Runs eggshade on every malformed or hostile scene in tests/corpus/scenes (expected.tsv says what
# each error line must name), plus those made here: a 50 MB file, a directory, an unreadable
# file. Each must give exit 1 and one line "eggshade: error: FILE: …" — no crash, hang, stack
# trace or output file. Usage: run_corpus.sh PATH/TO/eggshade
set -u
EGGSHADE=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'chmod -R u+rwx "$work" 2>/dev/null; rm -rf "$work"' EXIT
passed=0 failed=0
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }
# terminal_safe FILE: what eggshade may print to a terminal (tests/support/terminal_safe.py).
terminal_safe() { python3 "$here/../support/terminal_safe.py" "$1"; }

# check FILE FRAGMENT [RUNNER...]: one scene through `render`, then through `probe`.
check() {
  local file=$1 fragment=$2; shift 2
  local sub
  for sub in render probe; do
    local args=(--scene "$file" --width 8 --height 8)
    [[ $sub == render ]] && args+=(--output "$work/out.png") || args+=(--x 1 --y 1)
    timeout 20 "$@" "$EGGSHADE" "$sub" "${args[@]}" >"$work/stdout" 2>"$work/stderr"
    local rc=$? err; err=$(head -c 600 "$work/stderr")  # a failure shows the start, never a 1 MB line
    if [[ $rc != 1 ]]; then fail "$sub $file: exit $rc (expected 1): $err"; continue; fi
    if [[ $(grep -c '' "$work/stderr") != 1 || $err != "eggshade: error: $file: "* ]]; then
      fail "$sub $file: not one 'eggshade: error: $file: ...' line: $err"; continue
    fi
    if [[ $err != *"$fragment"* ]]; then fail "$sub $file: message lacks '$fragment': $err"; continue; fi
    if ! terminal_safe "$work/stderr" 2>"$work/why"; then fail "$sub $file: message not terminal-safe: $(tail -n 1 "$work/why")"; continue; fi
    if [[ -e $work/out.png || -s $work/stdout ]]; then fail "$sub $file: output produced"; rm -f "$work/out.png"; continue; fi
    passed=$((passed + 1))
  done
}

count=0
while IFS=$'\t' read -r name fragment; do
  [[ -z $name || $name == \#* ]] && continue
  check "$here/scenes/$name" "$fragment"
  count=$((count + 1))
done <"$here/expected.tsv"

# Made here: too large to be a scene (50 MB of valid JSON), a directory, an unreadable file.
{ printf '{"ambient": [0.2, 0.2, 0.2]'; head -c 50000000 /dev/zero | tr '\0' ' '; printf '}'; } >"$work/huge.json"
check "$work/huge.json" "larger than 1 MiB"
mkdir "$work/dir.json"
check "$work/dir.json" "is a directory"
printf '{}' >"$work/unreadable.json"
chmod 000 "$work/unreadable.json"
if [[ $(id -u) == 0 ]]; then
  # Root reads any file: run as nobody, with a copy of the binary that nobody can reach.
  chmod 755 "$work"
  cp "$EGGSHADE" "$work/eggshade"
  EGGSHADE="$work/eggshade"
  check "$work/unreadable.json" "cannot be read: Permission denied" setpriv --reuid=65534 --regid=65534 --clear-groups
else
  check "$work/unreadable.json" "cannot be read: Permission denied"
fi
count=$((count + 3))

# Inputs that are not regular files are refused before they are opened: a FIFO with no writer
# (open would block forever), a link to it, a character device that never ends, a socket.
mkfifo "$work/fifo.json"
check "$work/fifo.json" "(file): is a FIFO (named pipe), not a regular file"
ln -s fifo.json "$work/link-to-fifo.json"
check "$work/link-to-fifo.json" "(file): is a FIFO (named pipe), not a regular file"
check /dev/zero "(file): is a character device, not a regular file"
python3 -c 'import socket, sys; socket.socket(socket.AF_UNIX).bind(sys.argv[1])' "$work/socket.json"
check "$work/socket.json" "(file): is a socket, not a regular file"
count=$((count + 4))

# Shapes that took the old parser quadratic time (32 s for this one): refused at once, whole.
python3 -c 'import sys; open(sys.argv[1], "w").write("[" + ",".join(["{}"] * 349000) + "]")' "$work/many-objects.json"
check "$work/many-objects.json" "(top level): must be an object"
python3 -c 'import sys; open(sys.argv[1], "w").write("{\"lights\": [" + ",".join(["{}"] * 349000) + "]}")' "$work/many-lights.json"
check "$work/many-lights.json" "lights: must be an array of 0 to 8 lights (got 349000 lights)"
count=$((count + 2))

# A key of 900 kB (inside the 1 MiB limit): quoted cut to a bounded length, not as a 900 kB line.
python3 -c 'import sys; open(sys.argv[1], "w").write("{\"" + "k" * 900000 + "\": 1}")' "$work/huge-key.json"
check "$work/huge-key.json" "kkkk...: unknown key"
# A path with an escape sequence and a newline in it, not there: the name is escaped too.
weird="$work/"$'bad\e[31m\nname.json'
timeout 20 "$EGGSHADE" render --scene "$weird" --output "$work/out.png" 2>"$work/stderr"
rc=$? err=$(cat "$work/stderr")
if [[ $rc == 1 && $(grep -c '' "$work/stderr") == 1 && $err == "eggshade: error: $work/bad\x1b[31m\nname.json: (file): cannot be read"* ]] &&
  terminal_safe "$work/stderr"; then passed=$((passed + 1)); else fail "escaped file name: exit $rc: $err"; fi
count=$((count + 2))

echo "corpus: $count scene files, $passed passed, $failed failed"
[[ $failed == 0 && $count -ge 40 ]]
