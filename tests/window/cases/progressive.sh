# Window tests of progressive frames (docs/performance.md "Progressive frames"). At N = 1024 a full
# frame costs far more than the 33 ms budget on llvmpipe: an orbit's frames are drawn reduced
# (the timings say so), and once the button is released the frame is the full one again, the
# image `render` makes of the same scene, to the last bit.

# The value at JSON pointer POINTER of FILE.
json_value() { "$CHECK" json "$1" "$2"; }

case_progressive_drag() {
  start_viewer --layout single --subdivisions 1024 --timings "$WORK/timings.json"
  key l  # the light markers off: `render` draws none
  wait_settled || fail "unstable after L"
  read_layout
  local x0 y0 k
  read -r x0 y0 <<<"$(egg_point 0.5 0.5)"
  # An orbit, the pointer moving every 50 ms (less than the rest of 150 ms that refines).
  xdotool mousemove --window "$WID" "$x0" "$y0"
  sleep 0.1
  xdotool mousedown 1
  for k in $(seq 1 16); do
    xdotool mousemove --window "$WID" $((x0 + 10 * k)) $((y0 + 2 * k))
    sleep 0.05
  done
  xdotool mouseup 1
  # Released: the full frame is drawn at once.
  local deadline=$((SECONDS + TIMEOUT))
  until [ "$(json_value "$LAYOUT" /scene_quality/full)" = true ]; do
    [ $SECONDS -gt $deadline ] && fail "the frame after the drag is not the full one: $(json_value "$LAYOUT" /scene_quality)"
    sleep 0.2
  done
  wait_settled || fail "unstable after the drag"
  local shot
  shot=$(capture refined)
  read_layout
  [ "$(json_value "$LAYOUT" /scene_quality/full)" = true ] || fail "a reduced frame after the rest"
  # The same scene rendered: the camera the window shows, N = 1024, the scene area's size.
  local ax ay aw ah
  read -r ax ay aw ah <<<"$(python3 -c 'import json,sys; a=json.load(open(sys.argv[1]))["scene_area"]; print(*[round(v) for v in a])' "$LAYOUT")"
  python3 -c 'import json,sys; print(json.dumps({"camera": json.load(open(sys.argv[1]))["camera"]}))' "$LAYOUT" >"$WORK/orbited.json"
  "$EGGSHADE" render --scene "$WORK/orbited.json" --subdivisions 1024 --samples 4 --width "$aw" --height "$ah" \
    -o "$WORK/render.png" || fail "render failed"
  local ex ey ew eh
  read -r ex ey ew eh <<<"$EGGBOX"
  quit_viewer
  # The viewer's own full frame of that scene, opened at that camera: the same, bit for bit.
  start_viewer --layout single --subdivisions 1024 --scene "$WORK/orbited.json"
  key l
  wait_settled || fail "unstable after L"
  local full
  full=$(capture full)
  "$CHECK" identical "$shot" "$ex" "$ey" "$full" "$ex" "$ey" "$ew" "$eh" ||
    fail "the refined frame differs from the viewer's full frame of the same scene"
  quit_viewer
  # And `render`'s image: the same but where the offset of the scene area in the window moves a
  # sample across an edge (llvmpipe's fixed-point positions): one step, on few pixels.
  "$CHECK" identical "$shot" "$ex" "$ey" "$WORK/render.png" $((ex - ax)) $((ey - ay)) "$ew" "$eh" 1 0.002 ||
    fail "the refined frame differs from render of the same scene (camera $(cat "$WORK/orbited.json"))"
  # The drag's frames were reduced, the one after it refined: what --timings wrote at the exit.
  python3 - "$WORK/timings.json" <<'PY' || fail "the timings do not show reduced frames during the drag: $(cat "$WORK/timings.json")"
import json, sys
kinds = json.load(open(sys.argv[1]))["kinds"]
interactive, refined = kinds["interactive"], kinds["refined"]
print("interactive:", interactive, "refined:", refined)
ok = interactive["frames"] >= 3 and refined["frames"] >= 1
ok = ok and all("1 sample(s), N at most 128" in q for q in interactive.get("qualities", {}))
sys.exit(0 if ok else 1)
PY
}
