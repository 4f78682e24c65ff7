# Window cases: presentation mode (docs/viewer.md "Presentation mode"): F11 makes the window the
# screen's size (run_window_test.sh's Xvfb screen, 1920x1080) with large type and the panel folded
# to its bar, F11 again gives the old size back, View > Presentation and Esc do the same; --present
# starts fullscreen and PgDn goes through every step of every lesson with its caption on the canvas.
# (wait_canvas_text is first_sight.sh's.)

SCREEN_W=1920 SCREEN_H=1080

# Waits until the layout log says the window is W x H.
wait_window_size() {
  local deadline=$((SECONDS + TIMEOUT)) size
  until size=$("$CHECK" json "$LAYOUT" /window | awk '{ printf "%d,", $1 }') && [ "$size" = "$1,$2," ]; do
    [ $SECONDS -gt $deadline ] && fail "the window is ${size:-?}, want $1x$2"
    sleep 0.2
  done
}

# The UI scale the layout log reports is above 100 % (presenting) or exactly 1 (not).
ui_scale_is() {
  awk -v s="$("$CHECK" json "$LAYOUT" /ui_scale)" -v want="$1" \
    'BEGIN { exit !(want == "large" ? s > 1.01 : (s > 0.99 && s < 1.01)) }'
}

# The window's position on the screen, "X Y".
window_position() { xdotool getwindowgeometry --shell "$WID" | awk -F= '/^X=/ { x = $2 } /^Y=/ { y = $2 } END { print x, y }'; }

# F11 and back (the old size and place), Ctrl+= while presenting kept for the next presentation,
# then the View menu's item and Esc.
case_presentation_fullscreen() {
  WIDTH=1000 HEIGHT=700
  start_viewer
  wait_window_size $WIDTH $HEIGHT
  xdotool windowmove --sync "$WID" 130 90
  local before presented
  before=$(window_position)
  key F11
  wait_window_size $SCREEN_W $SCREEN_H
  [ "$(window_position)" = "0 0" ] || fail "fullscreen, the window is at $(window_position), not 0 0"
  wait_widget panel.bar >/dev/null
  ui_scale_is large || fail "presenting, the UI scale is $("$CHECK" json "$LAYOUT" /ui_scale), not larger"
  presented=$("$CHECK" json "$LAYOUT" /ui_scale)
  key ctrl+equal
  local deadline=$((SECONDS + TIMEOUT))
  while [ "$("$CHECK" json "$LAYOUT" /ui_scale)" = "$presented" ]; do
    [ $SECONDS -gt $deadline ] && fail "Ctrl+= did not change presentation mode's UI scale ($presented)"
    sleep 0.2
  done
  presented=$("$CHECK" json "$LAYOUT" /ui_scale)
  key F11
  wait_window_size $WIDTH $HEIGHT
  wait_widget_gone panel.bar
  ui_scale_is normal || fail "back from presenting, the UI scale is $("$CHECK" json "$LAYOUT" /ui_scale)"
  [ "$(window_position)" = "$before" ] || fail "back from presenting, the window is at $(window_position), not $before"
  key F11
  wait_window_size $SCREEN_W $SCREEN_H
  [ "$("$CHECK" json "$LAYOUT" /ui_scale)" = "$presented" ] ||
    fail "the next presentation's UI scale is $("$CHECK" json "$LAYOUT" /ui_scale), not the $presented chosen"
  key F11
  wait_window_size $WIDTH $HEIGHT
  # The menu item does the same; Esc (with nothing else open) ends presentation mode, never quits.
  point_widget menu.view click
  point_widget menu.presentation click
  wait_window_size $SCREEN_W $SCREEN_H
  wait_no_toasts
  key Escape
  wait_window_size $WIDTH $HEIGHT
  kill -0 "$PID" 2>/dev/null || fail "Esc quit the viewer"
  quit_viewer
}

# --present, then PgDn from lesson 1 through every step of every lesson, each step's title on the
# canvas; Home and End go to the first and the last step, Space and Backspace step as well.
case_presentation_steps() {
  WIDTH=1000 HEIGHT=700
  start_viewer --present --lesson 1
  wait_window_size $SCREEN_W $SCREEN_H
  # The steps' titles in order (src/app/state/lesson_steps.cpp).
  local titles=(
    "All three terms" "Ambient alone" "Diffuse alone" "Specular alone, the lights moving"
    "Seen from the front" "The observer moves" "The lights move"
    "A near light" "Twice as far" "Without the quadratic term"
    "N = 8: the highlight is lost" "N grows from 4 to 64" "Where the two differ"
    "Facets and bands" "A finer mesh" "Phong for contrast"
    "Blinn beside Phong" "Shininess 100" "The light moves"
    "Analytic beside the reference" "Phong beside the reference" "What is left"
  )
  wait_canvas_text "${titles[0]}"
  local shot box bright k
  shot=$(capture first-step) || fail "no capture"
  box=$(where "text:${titles[0]}")
  bright=$("$CHECK" highlights "$shot" $box 200)
  [ "$bright" -gt 40 ] || fail "the caption '${titles[0]}' at $box shows no letters ($bright light pixels)"
  for ((k = 1; k < ${#titles[@]}; ++k)); do
    key Next  # PgDn
    wait_canvas_text "${titles[k]}"
  done
  key Next  # at the end it stays
  wait_toast "the last step of the last lesson"
  where "text:${titles[${#titles[@]} - 1]}" >/dev/null || fail "PgDn at the end left the last step"
  key Home
  wait_canvas_text "${titles[0]}"
  key space  # presenting, Space and Backspace step too
  wait_canvas_text "${titles[1]}"
  key BackSpace
  wait_canvas_text "${titles[0]}"
  key End
  wait_canvas_text "${titles[${#titles[@]} - 1]}"
  key Prior  # PgUp
  wait_canvas_text "${titles[${#titles[@]} - 2]}"
  quit_viewer
}
