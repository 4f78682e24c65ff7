# Window tests of a legible panel (no text cut at any UI scale, every section shown) and of a
# typed value checked by the scene's rules.

# Every window's content within its right edge, as the viewer measures it (overflow 0).
no_text_cut() {
  local name value
  for name in panel probe_window; do
    value=$("$CHECK" json "$LAYOUT" "/overflow/$name") || fail "the viewer did not measure the $name"
    awk -v v="$value" 'BEGIN { exit !(v == 0) }' || fail "$1: text cut at the $name's edge ($value points past it)"
  done
}

# The panel with the most text it shows: every section open (View > Expand all), the Probe window,
# a solo banner.
show_everything() {
  point_widget menu.view click
  point_widget menu.expand_all_sections click
  wait_widget_gone menu.expand_all_sections
  # The egg is framed beside the panel: where it is now, not where it was when the viewer started.
  wait_settled || fail "unstable after Expand all"
  read_layout
  probe_click $(egg_point 0.4 0.4)
  local deadline=$((SECONDS + TIMEOUT))
  until where probe_window >/dev/null; do
    [ $SECONDS -gt $deadline ] && fail "the probe click at $(egg_point 0.4 0.4) showed no Probe window"
    sleep 0.2
  done
  key shift+1
  sleep 0.5
}

wait_ui_scale() {
  local deadline=$((SECONDS + TIMEOUT))
  until [ "$("$CHECK" json "$LAYOUT" /ui_scale)" = "$1" ]; do
    [ $SECONDS -gt $deadline ] && fail "UI scale $("$CHECK" json "$LAYOUT" /ui_scale), want $1"
    sleep 0.2
  done
}

case_legible_panel() {
  WIDTH=1920 HEIGHT=1080
  start_viewer --layout single --subdivisions 16
  show_everything
  key ctrl+equal
  key ctrl+equal
  wait_ui_scale 1.5
  wait_no_toasts
  wait_settled || fail "unstable at UI scale 1.5"
  no_text_cut "1920x1080 at UI scale 1.5"
  grep -qx 'ui-scale=1.500000' "$WORK/config/eggshade/settings.txt" || fail "the UI scale is not kept in the config"
  quit_viewer
  # The next run starts at the scale kept; the smaller windows at 1.5, then all three at 1.
  start_viewer --layout single --subdivisions 16
  wait_ui_scale 1.5
  show_everything
  local size scale
  for scale in 1.5 1.0; do
    [ $scale = 1.0 ] && { key ctrl+0; wait_ui_scale 1.0; }
    for size in "1280 800" "900 600" "1920 1080"; do
      xdotool windowsize "$WID" $size
      WIDTH=${size% *} HEIGHT=${size#* }
      sleep 1
      wait_settled || fail "unstable at $size"
      no_text_cut "$size at UI scale $scale"
    done
  done
  quit_viewer
}

# The pointer to the scene's bottom-left corner: no tooltip of the panel's over the egg.
away_from_panel() {
  xdotool mousemove --window "$WID" $(free_corner | awk '{ print $1, $2 }')
  sleep 0.2
}

case_typed_value() {
  start_viewer --layout single
  local start=$STABLE typed applied refused
  # Typing into the subdivisions box changes nothing until Enter: no "1" before the "16".
  point_widget value:egg.subdivisions click
  away_from_panel
  xdotool type --delay 80 16
  typed=$(wait_differ "$start" 0.0002 "$PANEL") || fail "typing showed nothing in the box"
  sleep 1
  "$CHECK" same "$start" "$(capture typing)" $EGG 0 || fail "the mesh changed before Enter"
  key Return
  applied=$(wait_changed "$start" 0.003) || fail "Enter did not apply N = 16"
  # An odd value is refused under the slider, the mesh stays.
  point_widget value:egg.subdivisions click
  away_from_panel
  xdotool type --delay 80 15
  key Return
  # The refusal itself (the layout log's "refusal"), not the typed "15": until Enter is taken the
  # field is still being edited, and its keys (a Ctrl+Q, below) are the field's.
  wait_widget refusal >/dev/null
  refused=$(wait_differ "$applied" 0.002 "$PANEL") || fail "no refusal shown for 15"
  "$CHECK" same "$applied" "$refused" $EGG 0 || fail "an odd N changed the mesh"
  quit_viewer
}
