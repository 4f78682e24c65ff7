#!/bin/sh
# bench/viewer-before-after.sh: the viewer frame of two builds, alternately, under xvfb-run:
#   B=old/eggshade xvfb-run -a -s "-screen 0 1280x800x24" sh bench/viewer-before-after.sh
# Each line: round|binary and command|ms a frame ((wall of 110 frames - wall of 10) / 100).
t=$(mktemp -d); export XDG_CONFIG_HOME=$t/config HOME=$t/home; mkdir -p $XDG_CONFIG_HOME $HOME
A=${A:-build/eggshade}; B=${B:?the other binary: B=path/to/eggshade}
w() { s=$(date +%s%N); "$@" >/dev/null 2>&1; e=$(date +%s%N); echo $(( (e - s) / 1000 )); }
m() { a=$(w "$@" --frames 10); b=$(w "$@" --frames 110); awk -v a="$a" -v b="$b" 'BEGIN { printf "%.2f\n", (b - a) / 100000 }'; }
for r in 1 2 3; do
  for mode in "A bench" "B view" "A view" "B view --layout side" "A view --layout side" "B view --layout diff" "A view --layout diff" "A bench --samples 1" "B view --samples 1" "A view --samples 1"; do
    set -- $mode; bin=$A; [ $1 = B ] && bin=$B; shift
    echo "$r|$mode|$(m $bin "$@")"
  done
done
