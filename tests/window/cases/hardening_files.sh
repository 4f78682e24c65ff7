# Window tests: the viewer's own files (docs/robustness.md): F12 where the name cannot be
# looked at, a damaged font, imgui.ini that is a FIFO or huge, names that are not UTF-8 in the
# layout log, a missing HOME.

# The viewer is still running (no user action but Quit ends it).
still_running() { kill -0 "$PID" 2>/dev/null || fail "the viewer ended: $1"; }

# The number of lines of the viewer's stderr containing TEXT.
stderr_lines() { grep -c -F -- "$1" "$WORK/stderr"; }

case_screenshot_name_loop() {
  # Every name F12 can choose in the next 15 minutes is a symbolic link to itself: stat() fails
  # with ELOOP, which root gets too (permission bits would not stop root).
  local dir=$WORK/loops
  mkdir -p "$dir"
  python3 -c 'import os, sys, time
now = int(time.time())
for t in range(now - 5, now + 900):
    name = time.strftime("eggshade-%Y%m%d-%H%M%S.png", time.localtime(t))
    os.symlink(name, os.path.join(sys.argv[1], name))' "$dir"
  stat -L "$dir/$(ls "$dir" | head -1)" >/dev/null 2>&1 && fail "the link loop can be looked at"
  CWD=$dir start_viewer
  key F12
  wait_toast "cannot be looked at"
  wait_toast "Too many levels of symbolic links"
  still_running "after F12 on a name that is a link loop"
  [ -z "$(find "$dir" -type f)" ] || fail "a file was written: $(find "$dir" -type f)"
  quit_viewer
}

# fonts.conf whose only font directory holds DejaVuSans.ttf, cached by fontconfig while intact,
# then damaged in place by DAMAGE (a command run on the file): the cache still lists it.
damaged_font() {
  local fonts=$WORK/fonts real=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
  [ -f "$real" ] || fail "$real is not installed (fonts-dejavu-core)"
  rm -rf "$fonts" && mkdir -p "$fonts/dir" "$fonts/cache"
  cp "$real" "$fonts/dir/"
  cat >"$fonts/fonts.conf" <<CONF
<?xml version="1.0"?>
<!DOCTYPE fontconfig SYSTEM "urn:fontconfig:fonts.dtd">
<fontconfig><dir>$fonts/dir</dir><cachedir>$fonts/cache</cachedir></fontconfig>
CONF
  export FONTCONFIG_FILE=$fonts/fonts.conf
  command -v fc-list >/dev/null || fail "fc-list is missing (fontconfig)"
  fc-list | grep -q "$fonts/dir/DejaVuSans.ttf" || fail "fontconfig does not list the copy"
  "$@" "$fonts/dir/DejaVuSans.ttf"
  fc-list | grep -q "$fonts/dir/DejaVuSans.ttf" || fail "fontconfig no longer lists the damaged copy"
}

# Three damages: cut to 100 kB, emptied, and a table's offset in the directory bent far out.
cut_font() { truncate -s 100000 "$1"; }
empty_font() { : >"$1"; }
bend_font() {
  python3 -c 'import sys
with open(sys.argv[1], "r+b") as f:
    f.seek(12 + 16 * 11 + 8)  # the 12th table (head in DejaVu Sans): its offset
    f.write(b"\x7f\xff\xff\xff")' "$1"
}

case_damaged_font() {
  local damage
  for damage in cut_font empty_font bend_font; do
    damaged_font $damage
    start_viewer
    still_running "with the font damaged by $damage"
    [ "$(stderr_lines "DejaVuSans.ttf: ")" = 1 ] || fail "not one warning for the font ($damage)"
    [ "$(stderr_lines "warning")" = 1 ] || fail "more than one warning ($damage)"
    grep -q "built-in font" "$WORK/stderr" || fail "the warning does not say the built-in font is used"
    quit_viewer
  done
  unset FONTCONFIG_FILE
}

case_imgui_ini_fifo() {
  mkdir -p "$WORK/config/eggshade"
  mkfifo "$WORK/config/eggshade/imgui.ini"
  start_viewer  # fails after the timeout if opening the FIFO hangs
  [ "$(stderr_lines "imgui.ini: is a FIFO")" = 1 ] || fail "not one warning for the FIFO imgui.ini"
  quit_viewer
  [ -p "$WORK/config/eggshade/imgui.ini" ] || fail "the FIFO was replaced"
}

case_imgui_ini_huge() {
  local ini=$WORK/config/eggshade/imgui.ini size
  mkdir -p "$WORK/config/eggshade"
  python3 -c 'import sys
with open(sys.argv[1], "w") as f:
    for k in range(80000): f.write("[Window][w%d]\nPos=1,1\nSize=10,10\n\n" % k)' "$ini"
  size=$(stat -c %s "$ini")
  start_viewer
  [ "$(stderr_lines "imgui.ini: is larger than 64 KiB")" = 1 ] || fail "not one warning for the huge imgui.ini"
  quit_viewer
  [ "$(stat -c %s "$ini")" = "$size" ] || fail "the huge imgui.ini was rewritten"
  # Without it the layout is kept, only the viewer's windows (ImGui's Debug window is dropped).
  rm "$ini"
  start_viewer
  quit_viewer
  grep -q '^\[Window\]\[eggshade\]$' "$ini" || fail "no layout kept: $(head -c 300 "$ini")"
  ! grep -q 'Debug##Default' "$ini" || fail "a window the viewer does not have was kept"
}

case_layout_log_not_utf8() {
  # Its name comes into the layout log with the toast of a save ("saved NAME").
  local name=$'\xff\xfe-scene.json'
  "$EGGSHADE" scene >"$WORK/cwd/$name" || fail "eggshade scene failed"
  # One egg: G then sets the scene's own shading, which the save writes (beside the Phong egg
  # G would set only the side under the pointer).
  start_viewer --layout single --scene "$name"
  key g
  key ctrl+s
  wait_toast 'saved \xff\xfe-scene.json'
  still_running "after a save of a scene whose name is not UTF-8, with the layout log on"
  python3 -c 'import json, sys; json.load(open(sys.argv[1], encoding="utf-8"))' "$LAYOUT" ||
    fail "the layout log is not valid UTF-8 JSON"
  grep -q '"shading": "gouraud"' "$WORK/cwd/$name" || fail "the save did not write the file of that name"
  quit_viewer
}

case_missing_home() {
  # No XDG_CONFIG_HOME and a HOME that does not exist: nothing is created, even to keep the
  # UI scale and the layout.
  VIEWER_CONFIG="" VIEWER_HOME=$WORK/missing start_viewer
  key ctrl+equal
  wait_toast "UI scale"
  quit_viewer
  [ ! -e "$WORK/missing" ] || fail "the missing HOME was created: $(find "$WORK/missing")"
  # A missing XDG_CONFIG_HOME is made, private (0700), when something is written.
  VIEWER_CONFIG=$WORK/fresh start_viewer
  key ctrl+equal
  wait_toast "UI scale"
  quit_viewer
  [ "$(stat -c %a "$WORK/fresh")" = 700 ] || fail "XDG_CONFIG_HOME made with mode $(stat -c %a "$WORK/fresh")"
  [ "$(stat -c %a "$WORK/fresh/eggshade")" = 700 ] || fail "its eggshade made with mode $(stat -c %a "$WORK/fresh/eggshade")"
  grep -q 'ui-scale=' "$WORK/fresh/eggshade/settings.txt" || fail "the UI scale was not kept"
}
