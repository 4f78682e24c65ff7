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

# check FILE FRAGMENT [RUNNER...]: one scene through `render`, then through `probe`.
check() {
  local file=$1 fragment=$2; shift 2
  local sub
  for sub in render probe; do
    local args=(--scene "$file" --width 8 --height 8)
    [[ $sub == render ]] && args+=(--output "$work/out.png") || args+=(--x 1 --y 1)
    timeout 20 "$@" "$EGGSHADE" "$sub" "${args[@]}" >"$work/stdout" 2>"$work/stderr"
    local rc=$? err; err=$(cat "$work/stderr")
    if [[ $rc != 1 ]]; then fail "$sub $file: exit $rc (expected 1): $err"; continue; fi
    if [[ $(grep -c '' "$work/stderr") != 1 || $err != "eggshade: error: $file: "* ]]; then
      fail "$sub $file: not one 'eggshade: error: $file: ...' line: $err"; continue
    fi
    if [[ $err != *"$fragment"* ]]; then fail "$sub $file: message lacks '$fragment': $err"; continue; fi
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

echo "corpus: $count scene files, $passed passed, $failed failed"
[[ $failed == 0 && $count -ge 40 ]]
