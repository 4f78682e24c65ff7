# Window cases: what a student sees at first sight (docs/viewer.md): Gouraud beside Phong,
# each egg labelled on the canvas; one egg labelled with its shading; the view's note for T and
# solo; the hint that brings a hidden panel back.

# The canvas text TEXT is drawn (the viewer says where: layout log) and shows in CAPTURE as a
# dark box with light letters. Prints its box.
canvas_text_shown() {
  local capture=$1 text=$2 box bright
  box=$(where "text:$text") || fail "the canvas says no '$text' (it says: $("$CHECK" json "$LAYOUT" /canvas_texts))"
  # Light grey letters (antialiased: their cores only) on the dark box.
  bright=$("$CHECK" highlights "$capture" $box 170)
  [ "$bright" -gt 20 ] || fail "the label '$text' at $box shows no letters ($bright light pixels)"
  echo "$box"
}

# Waits until the layout log lists TEXT among the canvas texts.
wait_canvas_text() {
  local deadline=$((SECONDS + TIMEOUT))
  until where "text:$1" >/dev/null; do
    [ $SECONDS -gt $deadline ] && fail "no '$1' on the canvas (it says: $("$CHECK" json "$LAYOUT" /canvas_texts))"
    sleep 0.2
  done
}

# The default start at 1280x800: two whole eggs, Gouraud on the left and Phong on the right, each
# lit by both lights and labelled above it with its shading.
case_first_sight() {
  WIDTH=1280 HEIGHT=800
  start_viewer
  local first=$STABLE e0 e1 x0 y0 w0 h0 x1 y1 w1 h1
  e0=$(where egg0) && e1=$(where egg1) || fail "the first frame shows no two eggs: $(cat "$LAYOUT")"
  [ "$("$CHECK" json "$LAYOUT" /regions/0/shading)" = gouraud ] && [ "$("$CHECK" json "$LAYOUT" /regions/1/shading)" = phong ] ||
    fail "the first frame is not Gouraud beside Phong: $("$CHECK" json "$LAYOUT" /regions)"
  read -r x0 y0 w0 h0 <<<"$e0"
  read -r x1 y1 w1 h1 <<<"$e1"
  [ $((x0 + w0)) -le "$x1" ] || fail "the eggs are not side by side at 1280x800: $e0 and $e1"
  local box red blue lx ly lw lh ex ey ew eh shading
  for shading in "Gouraud $e0" "Phong $e1"; do
    read -r shading ex ey ew eh <<<"$shading"
    read -r red blue < <("$CHECK" centroid "$first" $ex $ey $ew $eh)
    awk -v r="$red" -v b="$blue" 'BEGIN { exit !(r > 0 && b > 0 && r < b) }' ||
      fail "the $shading egg is not lit by both lights (red x $red, blue x $blue)"
    box=$(canvas_text_shown "$first" "$shading")
    read -r lx ly lw lh <<<"$box"
    # Its label above it, over its middle.
    [ $((ly + lh)) -le "$ey" ] || fail "the label '$shading' ($box) is not above its egg ($ex $ey $ew $eh)"
    awk -v l=$((lx + lw / 2)) -v e=$((ex + ew / 2)) -v w="$ew" 'BEGIN { d = l - e; exit !(d < w / 4 && d > -w / 4) }' ||
      fail "the label '$shading' ($box) is not over its egg ($ex $ey $ew $eh)"
  done
  # T and solo say on the canvas what the eggs show.
  key t
  wait_canvas_text "ambient only"
  key shift+2
  wait_canvas_text "ambient only, light 2 alone"
  local noted
  noted=$(wait_stable) || fail "unstable after T and Shift+2"
  canvas_text_shown "$noted" "ambient only, light 2 alone" >/dev/null
  quit_viewer
}

# One egg (--layout single, or C from the start) is labelled with its shading; G relabels it; in
# Polish the note is Polish.
case_first_sight_single() {
  WIDTH=1280 HEIGHT=800
  start_viewer
  key c
  wait_canvas_text Phong
  local deadline=$((SECONDS + TIMEOUT))
  until [ "$("$CHECK" json "$LAYOUT" /regions | wc -l)" -eq 1 ]; do
    [ $SECONDS -gt $deadline ] && fail "C from the start did not show one egg: $("$CHECK" json "$LAYOUT" /regions)"
    sleep 0.2
  done
  local one box
  one=$(wait_stable) || fail "unstable after C"
  where text:Gouraud >/dev/null && fail "one egg, still labelled Gouraud too"
  box=$(canvas_text_shown "$one" Phong)
  key g
  wait_canvas_text Gouraud
  quit_viewer
  WID=""
  # In Polish the canvas speaks Polish too.
  start_viewer --layout single --lang pl
  canvas_text_shown "$STABLE" Phong >/dev/null
  key t
  wait_canvas_text "tylko otoczenie"
  quit_viewer
}

# H hides the panel: a small hint on the canvas says how to bring it back; H brings it back and
# the hint goes.
case_hidden_panel_hint() {
  WIDTH=1280 HEIGHT=800
  start_viewer
  key h
  wait_canvas_text "H shows the panel"
  local hidden
  hidden=$(wait_stable) || fail "unstable after H"
  where panel >/dev/null && fail "the viewer says it still shows the panel"
  canvas_text_shown "$hidden" "H shows the panel" >/dev/null
  key h
  local deadline=$((SECONDS + TIMEOUT))
  while where "text:H shows the panel" >/dev/null; do
    [ $SECONDS -gt $deadline ] && fail "the hint stays with the panel shown"
    sleep 0.2
  done
  quit_viewer
}
