# Window cases of File > Export animation (docs/viewer.md "Exporting an animation"): the dialog
# (a setting out of its range refused in one line, nothing started), its file named in the file
# browser (a name whose extension is no animation's refused there, in one line), a 16-frame side
# by side turntable GIF read back by tests/cli/animation_files.py (16 frames, the size and delay
# asked for, looping; frame 0 is `eggshade render` of the same camera and layout within the
# quantiser's error, as tests/cli/test_animate_cli.sh holds the command line's) and the same as an
# APNG (frame 0 render's exactly), and a long export's progress bar in the Polish interface, which
# Esc and Cancel each cancel leaving no file.

ANIMATION_READER=$(cd "$(dirname "$0")/../cli" && pwd)/animation_files.py

# File > Export animation...: waits until its dialog is drawn.
open_export_dialog() {
  point_widget menu.file click
  point_widget menu.export_animation click
  wait_widget export.start >/dev/null
  # Its first frames lay it out (and centre it): the fields are clicked where it settled.
  wait_settled || fail "the window never settled with the export dialog open"
}

# export_number NAME VALUE: the dialog's number field NAME (export.frames...) set to VALUE: a
# click selects the number it holds, the typing replaces it, Enter ends the edit.
export_number() {
  point_widget "$1" click
  sleep 0.4
  xdotool type --delay 80 "$2"
  key Return
  sleep 0.4
}

# Choose file...: waits until the browser is drawn and settled with its name field active, and
# selects the name there: typing replaces it. The browser opens with the field active, but about
# one opening in eight from the dialog's button does not take the keyboard (FieldFocus leaves it
# to the click under way): the field is then clicked into, as a user would.
choose_export_file() {
  point_widget export.choose click
  wait_widget browser.accept >/dev/null
  wait_settled || fail "the window never settled with the browser open"
  local tries=0
  until where w:browser.name.active >/dev/null; do
    [ $tries -ge 5 ] && fail "the browser's name field never took the keyboard, clicked $tries times"
    point_widget browser.name click
    sleep 0.5
    tries=$((tries + 1))
  done
  # Ctrl held over frames: a chord sent at once can reach a slow frame with Ctrl already up, and
  # the name then is typed after the one proposed instead of over it (the fresh Debian check).
  xdotool keydown ctrl
  sleep 0.3
  xdotool key a
  sleep 0.3
  xdotool keyup ctrl
  sleep 0.3
}

# export_file NAME: Choose file..., NAME typed into the browser's name field, Enter: back in the
# export dialog.
export_file() {
  choose_export_file
  xdotool type --delay 40 "$1"
  key Return
  wait_widget_gone browser.accept
  wait_widget export.start >/dev/null
}

case_export_animation_gif() {
  start_viewer --layout side
  open_export_dialog
  # A setting out of its range: one line under the buttons, nothing started.
  export_number export.frames 1
  point_widget export.start click
  wait_widget export.error >/dev/null
  where w:export.progress >/dev/null && fail "an export of 1 frame started"
  export_number export.frames 16
  export_number export.fps 20
  export_number export.width 160
  export_number export.height 120
  # A name whose extension is no animation's is refused inside the browser, which stays open.
  choose_export_file
  xdotool type --delay 40 turn.webm
  key Return
  wait_widget browser.error >/dev/null
  where w:browser.accept >/dev/null || fail "the browser closed on turn.webm"
  point_widget browser.cancel click
  wait_widget export.start >/dev/null
  export_file turn.gif
  [ -e "$WORK/cwd/turn.gif" ] && fail "turn.gif was written before Export was pressed"
  point_widget export.start click
  wait_toast "animation saved:"
  wait_widget export.outcome >/dev/null
  capture export-done >/dev/null
  local info
  info=$(python3 "$ANIMATION_READER" info "$WORK/cwd/turn.gif") || fail "cannot read turn.gif"
  python3 - "$info" <<'PY' || fail "turn.gif is not the 16-frame 160x120 GIF at 20 fps asked for: $info"
import json, sys
d = json.loads(sys.argv[1])
assert (d["format"], d["width"], d["height"], d["frames"], d["loop"]) == ("gif", 160, 120, 16, 0), d
assert d["delays_cs"] == [5] * 16, d["delays_cs"]  # 20 fps: 5/100 s
PY
  # Frame 0 is the scene as on screen, side by side: `render` of the same camera and layout.
  "$EGGSHADE" render --layout side --width 160 --height 120 -o "$WORK/frame0.png" ||
    fail "render of frame 0 failed"
  local d
  d=$(python3 "$ANIMATION_READER" compare "$WORK/cwd/turn.gif" 0 "$WORK/frame0.png")
  python3 -c 'import json, sys; d = json.loads(sys.argv[1]); assert d["max"] <= 24 and d["mean"] <= 1.0, d' "$d" ||
    fail "frame 0 of turn.gif is not render's image within the quantiser's error (max 24, mean 1): $d"
  # Frame 8 is the camera half way round: not frame 0's image.
  d=$(python3 "$ANIMATION_READER" compare "$WORK/cwd/turn.gif" 8 "$WORK/frame0.png")
  python3 -c 'import json, sys; assert json.loads(sys.argv[1])["max"] > 50' "$d" ||
    fail "frame 8 of turn.gif looks like frame 0: $d"
  # The same as an APNG (the name's extension decides): lossless, so frame 0 is render's exactly.
  export_file turn.png
  point_widget export.start click
  wait_toast "turn.png (16 frames)"
  info=$(python3 "$ANIMATION_READER" info "$WORK/cwd/turn.png") || fail "cannot read turn.png"
  python3 - "$info" <<'PY' || fail "turn.png is not the 16-frame 160x120 APNG at 20 fps asked for: $info"
import json, sys
d = json.loads(sys.argv[1])
assert (d["format"], d["width"], d["height"], d["frames"], d["loop"]) == ("apng", 160, 120, 16, 0), d
assert d["delays"] == [1 / 20] * 16, d["delays"]
PY
  d=$(python3 "$ANIMATION_READER" compare "$WORK/cwd/turn.png" 0 "$WORK/frame0.png")
  [[ $d == '{"max": 0, "mean": 0.0,'* ]] || fail "frame 0 of turn.png is not render's image exactly: $d"
  point_widget export.cancel click  # Close
  wait_widget_gone export.start
  quit_viewer
}

case_export_animation_cancel() {
  start_viewer --lang pl  # the dialog in Polish: none of its words shown in English
  open_export_dialog
  export_number export.frames 720
  export_number export.width 1024
  export_number export.height 768
  export_file long.png
  point_widget export.start click
  # The progress bar while it draws, the window still answering: Esc closes the dialog and
  # cancels the export (Esc never quits).
  wait_widget export.progress >/dev/null
  capture export-progress >/dev/null
  local missing
  missing=$("$CHECK" json "$LAYOUT" /untranslated)
  [ -z "$missing" ] || fail "shown in English in the Polish export dialog: $missing"
  key Escape
  wait_widget_gone export.start
  sleep 1
  kill -0 "$PID" 2>/dev/null || fail "the viewer exited on Esc"
  [ -z "$(ls -A "$WORK/cwd")" ] || fail "a cancelled export left files: $(ls -A "$WORK/cwd")"
  # Cancel's button does the same, the dialog staying open.
  open_export_dialog
  point_widget export.start click
  wait_widget export.progress >/dev/null
  point_widget export.cancel click
  wait_widget_gone export.progress
  where w:export.start >/dev/null || fail "Cancel closed the dialog"
  [ -z "$(ls -A "$WORK/cwd")" ] || fail "a cancelled export left files: $(ls -A "$WORK/cwd")"
  key Escape
  wait_widget_gone export.start
  quit_viewer
}
