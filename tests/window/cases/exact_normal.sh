# Window tests of the analytic shading (Phong with the exact normal) where the viewer teaches
# with it: its curve in the Comparison section's error-against-N plot, and lesson 7.

# The mean y (window coordinates) of the pixels within 12 of R G B in the box X Y W H of IMAGE,
# from the checker's counts row by row; "none" when no pixel has the colour.
colour_mean_y() {
  local image=$1 r=$2 g=$3 b=$4 x=$5 y=$6 w=$7 h=$8 row n sum=0 count=0
  for ((row = y; row < y + h; row += 2)); do
    n=$("$CHECK" colour "$image" "$r" "$g" "$b" "$x" "$row" "$w" 2)
    sum=$((sum + n * row)) count=$((count + n))
  done
  [ "$count" -gt 0 ] && echo $((sum / count)) || echo none
}

# The mean difference (8-bit steps) between the left egg's box and the right egg's in IMAGE:
# each cut out at its own place, then compared pixel for pixel.
eggs_mean_difference() {
  local image=$1 x0 y0 w0 h0 x1 y1 w1 h1
  read -r x0 y0 w0 h0 <<<"$(where egg0)"
  read -r x1 y1 w1 h1 <<<"$(where egg1)"
  [ "$w0" = "$w1" ] && [ "$h0" = "$h1" ] || fail "the eggs' boxes differ in size: $w0x$h0, $w1x$h1"
  convert "$image" -crop "${w0}x${h0}+${x0}+${y0}" +repage "PNG24:$image.left.png"
  convert "$image" -crop "${w1}x${h1}+${x1}+${y1}" +repage "PNG24:$image.right.png"
  "$CHECK" same "$image.left.png" "$image.right.png" 0 0 "$w0" "$h0" 1 | sed -n 's/.*mean = \([0-9.]*\).*/\1/p'
}

case_error_curve_analytic() {
  # Side by side (the start) the Comparison section is open; its button measures error against N.
  start_viewer --subdivisions 8
  local x y w h tries=0
  read -r x y w h <<<"$(wait_widget error.button)"
  # The button lies below the panel's fold at 700 points: the wheel over the panel scrolls to it.
  while [ $((y + h)) -gt $((HEIGHT - 10)) ]; do
    [ $tries -ge 30 ] && fail "the error-against-N button never scrolled into view (at y $y)"
    xdotool mousemove --window "$WID" $(panel_point 60 200)
    xdotool click 5
    sleep 0.2
    read -r x y w h <<<"$(wait_widget error.button)"
    tries=$((tries + 1))
  done
  # The last notch's scroll drawn (a slow frame may still move the button after the log said
  # where it was): the click then lands on it.
  wait_settled || fail "the panel did not settle after scrolling"
  point_widget error.button click
  # Measured in the background, one image between frames: done when the plot shows and the
  # progress bar has gone (which a fast machine may show for a moment only). Many renders on a
  # loaded machine: three times the usual wait.
  local deadline=$((SECONDS + 3 * TIMEOUT))
  until where w:error.plot >/dev/null && ! where w:error.progress >/dev/null; do
    [ $SECONDS -gt $deadline ] && fail "the error-against-N measurement did not finish in $((3 * TIMEOUT)) s"
    sleep 0.3
  done
  wait_settled || fail "unstable after the measurement"
  read -r x y w h <<<"$(wait_widget error.plot)"
  local shot
  shot=$(capture error-curve)
  # The three curves: Gouraud (orange), Phong (blue), Analytic (green).
  local colour n
  for colour in "255 160 60 Gouraud" "90 200 255 Phong" "130 230 110 Analytic"; do
    set -- $colour
    n=$("$CHECK" colour "$shot" "$1" "$2" "$3" "$x" "$y" "$w" "$h")
    [ "$n" -ge 30 ] || fail "the error plot shows $n pixels of $4's colour"
  done
  # Analytic's curve lies below Phong's: over the plot's left half (N = 4 to 32, clear of the
  # legend at the top right), its pixels are lower on the screen on average.
  local half=$((w / 2)) phong analytic
  phong=$(colour_mean_y "$shot" 90 200 255 "$x" "$y" "$half" "$h")
  analytic=$(colour_mean_y "$shot" 130 230 110 "$x" "$y" "$half" "$h")
  [ "$phong" != none ] && [ "$analytic" != none ] || fail "a curve is missing from the plot's left half"
  [ "$analytic" -gt "$phong" ] ||
    fail "Analytic's curve (mean y $analytic) is not below Phong's (mean y $phong) in the error plot"
  quit_viewer
}

case_lesson_exact_normal() {
  start_viewer --layout single
  point_widget lesson.7 click
  wait_title_has "lesson 7"
  wait_stable >/dev/null || fail "unstable after starting lesson 7"
  read_layout
  local lesson phong analytic_off phong_off
  [ "$("$CHECK" json "$LAYOUT" /regions/0/shading)" = analytic ] || fail "lesson 7's left egg is not Analytic"
  lesson=$(capture lesson7)
  # Analytic (left) beside the reference (right), at N = 8: the exact normal puts the highlight in
  # place, so the eggs are close; P over the analytic egg makes it Phong, whose interpolated
  # normals miss more: farther from the reference.
  analytic_off=$(eggs_mean_difference "$lesson")
  xdotool mousemove --window "$WID" $(egg_point 0.5 0.5 egg0)
  key p
  # (The change is small in pixels, which is the lesson: the viewer's layout log says when it is drawn.)
  local deadline=$((SECONDS + TIMEOUT))
  until [ "$("$CHECK" json "$LAYOUT" /regions/0/shading)" = phong ]; do
    [ $SECONDS -gt $deadline ] && fail "P over the analytic egg did not make it Phong"
    sleep 0.2
  done
  phong=$(wait_stable) || fail "unstable after P"
  phong_off=$(eggs_mean_difference "$phong")
  echo "lesson 7: left egg vs the reference, mean $analytic_off steps (Analytic), $phong_off (Phong)"
  awk -v a="$analytic_off" -v p="$phong_off" 'BEGIN { exit !(a + 0.5 < p) }' ||
    fail "Analytic is not closer to the reference than Phong at N = 8 (mean $analytic_off vs $phong_off)"
  quit_viewer
}
