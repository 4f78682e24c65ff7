# Window tests of the in-window file browser (Ctrl+O, Save As): user text shown whole, a huge
# folder costing nothing while idle, a mistyped name said inside the dialog, Cancel taking a click
# however it lands, the Examples place, reopening where it was last used; and the Scene section's
# path on one line.

# The viewer's CPU time so far (user + system), in clock ticks, from /proc/PID/stat: fields 14
# and 15 after the ")" that ends the command name (which may itself hold spaces).
cpu_ticks() {
  sed 's/.*) //' "/proc/$PID/stat" | awk '{ print $12 + $13 }'
}

# The box of widget NAME once two readings 0.4 s apart agree (a scroll asked for has happened).
settled_widget() {
  local deadline=$((SECONDS + TIMEOUT)) a b
  a=$(wait_widget "$1") || exit 1
  while :; do
    sleep 0.4
    b=$(wait_widget "$1") || exit 1
    [ "$a" = "$b" ] && break
    [ $SECONDS -gt $deadline ] && fail "the widget $1 never stayed in place"
    a=$b
  done
  echo "$b"
}

# View > Expand all: every section open (the Scene section is closed at first).
expand_all() {
  point_widget menu.view click
  point_widget menu.expand_all_sections click
  wait_widget_gone menu.expand_all_sections
}

# Opens the browser with Ctrl+O and waits until it is drawn and settled (its first frames laid
# out; nothing blinks, so two captures in a row are alike).
open_browser() {
  key ctrl+o
  wait_widget browser.name.active >/dev/null
  wait_settled || fail "the window never settled with the browser open"
}

# `##` in a file name is ImGui's ID syntax: drawn through a label, "hash##hidden.json" would show
# as "hash". Its row must show as much text as that of a name of the same length without it.
case_browser_hash_names() {
  printf '{}' >"$WORK/cwd/hash##hidden.json"
  printf '{}' >"$WORK/cwd/hash__hidden.json"
  printf '{}' >"$WORK/cwd/100%s.json"
  start_viewer
  open_browser
  local hash plain percent shot x y w h
  hash=$(wait_widget "browser.hash##hidden.json") || exit 1
  plain=$(wait_widget "browser.hash__hidden.json") || exit 1
  percent=$(wait_widget "browser.100%s.json") || exit 1
  # The pointer away from the rows (a hovered row is highlighted), on the dialog's name field.
  point_widget browser.cancel
  wait_settled || fail "the window never settled"
  shot=$(capture hash) || fail "no capture"
  local covered_hash covered_plain covered_percent
  covered_hash=$("$CHECK" coverage "$shot" $hash)
  covered_plain=$("$CHECK" coverage "$shot" $plain)
  covered_percent=$("$CHECK" coverage "$shot" $percent)
  # "#" and "_" cover about as many pixels: a cut name ("hash") covers under a third of them.
  awk -v a="$covered_hash" -v b="$covered_plain" 'BEGIN { exit !(b > 50 && a > 0.8 * b) }' ||
    fail "hash##hidden.json is drawn cut: $covered_hash text pixels against $covered_plain for hash__hidden.json"
  [ "$covered_percent" -gt 50 ] || fail "100%s.json is not drawn ($covered_percent text pixels)"
  # Opening it works too (the ID is not the name): select it and press Enter.
  read -r x y w h <<<"$hash"
  xdotool mousemove --window "$WID" $((x + 20)) $((y + h / 2)) click 1
  sleep 0.3
  key Return
  wait_title "eggshade - hash##hidden.json"
  quit_viewer
  grep -qF "$WORK/cwd/hash##hidden.json" "$WORK/config/eggshade/recent-scenes.txt" ||
    fail "the recent files do not hold hash##hidden.json: $(cat "$WORK/config/eggshade/recent-scenes.txt")"
}

# Waits until the viewer uses under 0.1 CPU-s in a second (what an input started is over).
wait_cpu_quiet() {
  local deadline=$((SECONDS + TIMEOUT)) t0 t1
  while :; do
    t0=$(cpu_ticks)
    sleep 1
    t1=$(cpu_ticks)
    [ $((t1 - t0)) -le $((TICKS / 10)) ] && return 0
    [ $SECONDS -gt $deadline ] && fail "the viewer never went idle"
  done
}

# The CPU-s the viewer spends on 10 pointer moves over the list's first rows (BOX: the first
# row), until it is idle again.
pointer_cost() {
  local x y w h k t0 t1
  read -r x y w h <<<"$1"
  t0=$(cpu_ticks)
  for k in 1 2 3 4 5 6 7 8 9 10; do
    xdotool mousemove --window "$WID" $((x + 10 + k * 3)) $((y + h / 2 + (k % 5) * h))
    sleep 0.1
  done
  wait_cpu_quiet
  t1=$(cpu_ticks)
  awk -v a="$t0" -v b="$t1" -v t="$TICKS" 'BEGIN { printf "%.3f", (b - a) / t }'
}

# A folder of 50,000 scene files. Only the visible rows are drawn and nothing is drawn while
# idle (the text cursor does not blink), so with the browser open and nothing happening the
# viewer sleeps. The idle bound: 0.05 CPU-s over 5 s (1 % of a core): no frame at all is drawn,
# and one stray frame (~25 ms on this 2-core llvmpipe machine) still passes; every row drawn at
# each cursor blink cost 0.5 CPU-s before, the blink alone 0.23. Pointer moves over the list must
# cost what they cost in a folder of 20 files, measured in the same run (so the machine's load
# cancels out): at most 1.5 times that plus 0.1 CPU-s; drawing every entry made each frame
# ~30 ms dearer (30 frames: ~1 CPU-s more).
case_browser_large_folder_idle() {
  TICKS=$(getconf CLK_TCK)
  mkdir -p "$WORK/cwd/many/few"
  (cd "$WORK/cwd/many" && seq -f "scene-%05g.json" 1 50000 | xargs touch) || fail "could not create 50,000 files"
  (cd "$WORK/cwd/many/few" && seq -f "few-%02g.json" 1 20 | xargs touch) || fail "could not create 20 files"
  CWD=$WORK/cwd/many start_viewer
  open_browser
  local first
  first=$(wait_widget "browser.scene-00001.json") || exit 1
  # The listing is capped (docs/robustness.md), and says so above the list.
  wait_widget browser.omitted >/dev/null
  xdotool mousemove --window "$WID" 5 $((HEIGHT - 5))  # away from the dialog
  wait_cpu_quiet
  local t0 t1 seconds many few
  t0=$(cpu_ticks)
  sleep 5
  t1=$(cpu_ticks)
  seconds=$(awk -v a="$t0" -v b="$t1" -v t="$TICKS" 'BEGIN { printf "%.3f", (b - a) / t }')
  echo "idle with the browser open on 50,000 files: $seconds CPU-s in 5 s"
  awk -v s="$seconds" 'BEGIN { exit !(s <= 0.05) }' || fail "idle with the browser open cost $seconds CPU-s in 5 s (bound 0.05)"
  many=$(pointer_cost "$first") || exit 1
  # The same in the folder of 20 (the name field has the keyboard: "few" and Enter go into it).
  xdotool type --delay 40 few
  key Return
  first=$(wait_widget "browser.few-01.json") || exit 1
  xdotool mousemove --window "$WID" 5 $((HEIGHT - 5))
  wait_cpu_quiet
  few=$(pointer_cost "$first") || exit 1
  echo "10 pointer moves over the list: $many CPU-s with 50,000 files, $few CPU-s with 20"
  awk -v m="$many" -v f="$few" 'BEGIN { exit !(m <= 1.5 * f + 0.1) }' ||
    fail "pointer moves over 50,000 files cost $many CPU-s, over 20 files $few CPU-s"
  key Escape
  wait_widget_gone browser.accept
  quit_viewer
}

# A mistyped name is said inside the dialog, which stays open to correct it; the right name then
# opens. Save into a folder that is not there, or as ".json" alone, is said there too.
case_browser_mistyped_name() {
  printf '{"lights":[{"diffuse":[0,1,0]}]}\n' >"$WORK/cwd/good.json"
  start_viewer
  open_browser
  xdotool type --delay 40 goood.json
  key Return
  wait_widget browser.error >/dev/null  # drawn inside the dialog: it is still open
  "$CHECK" json "$LAYOUT" /toasts | grep -q goood && fail "the mistyped name's error went to a toast, not the dialog"
  # Back in the name field with the whole name selected: typing replaces it.
  wait_widget browser.name.active >/dev/null
  xdotool type --delay 40 good.json
  key Return
  wait_widget_gone browser.accept
  wait_title "eggshade - good.json"
  # Save As into a missing folder, then as ".json": the dialog stays, nothing is written. (The
  # proposed name is selected when it opens: typing replaces it.)
  key ctrl+shift+s
  wait_widget browser.accept >/dev/null
  xdotool type --delay 40 nosuch/x.json
  key Return
  wait_widget browser.error >/dev/null
  wait_widget browser.name.active >/dev/null
  xdotool type --delay 40 .json
  key Return
  # Cancel after it: once the dialog is gone, the Return before it has been handled.
  point_widget browser.cancel click
  wait_widget_gone browser.accept
  [ -z "$(ls -A "$WORK/cwd" | grep -v '^good.json$')" ] || fail "files written: $(ls -A "$WORK/cwd")"
  "$CHECK" json "$LAYOUT" /toasts | grep -q saved && fail "a save happened: $("$CHECK" json "$LAYOUT" /toasts)"
  quit_viewer
}

# Enter on a refused name and a click on Cancel in one frame, as on a slow one (the viewer is
# stopped while they are sent): the dialog closes, nothing is written. (A click in the frame
# where the name field gets the keyboard back is FieldFocus's, tests/unit/test_field_focus.cpp.)
case_browser_enter_and_cancel_in_one_frame() {
  start_viewer
  local x y w h
  key ctrl+shift+s
  wait_widget browser.name.active >/dev/null
  xdotool type --delay 40 .json
  wait_settled || fail "the window never settled"
  read -r x y w h <<<"$(wait_widget browser.cancel)"
  kill -STOP "$PID"
  key Return
  xdotool mousemove --window "$WID" $((x + w / 2)) $((y + h / 2)) click 1
  kill -CONT "$PID"
  wait_widget_gone browser.accept
  [ -z "$(ls -A "$WORK/cwd")" ] || fail "files written: $(ls -A "$WORK/cwd")"
  quit_viewer
}

# The Examples place goes to the installed example scenes; the browser reopens where it was last.
case_browser_examples_and_reopen() {
  start_viewer
  open_browser
  point_widget browser.examples click
  wait_widget "browser.lab-report.json" >/dev/null
  point_widget browser.cancel click
  wait_widget_gone browser.accept
  open_browser
  wait_widget "browser.lab-report.json" >/dev/null  # still the examples folder
  point_widget browser.cancel click
  wait_widget_gone browser.accept
  quit_viewer
}

# The Scene section's file line never wraps: with a path far wider than the panel, the widgets
# below it are where they are with a short one, so a change of the path or of the unsaved mark
# never moves them between the pointer's hover and its click.
case_scene_path_one_line() {
  local deep=$WORK/cwd/a-rather-long-folder-name/another-long-folder-name/and-a-third-one-here/x
  mkdir -p "$deep"
  "$EGGSHADE" scene >"$WORK/cwd/s.json"
  cp "$WORK/cwd/s.json" "$deep/a-scene-file-with-a-long-name-too.json"
  local short long
  start_viewer --scene s.json
  expand_all
  short=$(settled_widget recent) || exit 1
  quit_viewer
  start_viewer --scene "$deep/a-scene-file-with-a-long-name-too.json"
  expand_all
  long=$(settled_widget recent) || exit 1
  [ "$short" = "$long" ] || fail "a long path moved the widgets below it: recent at '$long', '$short' with a short path"
  quit_viewer
}
