# Window tests of the teaching views: terms, solo and the normals view, the lighting probe, and
# a shader edited under --shaders while the viewer runs.

# Ctrl+click at X Y (window coordinates): the lighting probe.
probe_click() {
  xdotool mousemove --window "$WID" "$1" "$2"
  sleep 0.1
  xdotool keydown ctrl
  xdotool click 1
  xdotool keyup ctrl
}

# Waits until FILE exists and differs from the copy OLD (which may be missing); prints nothing.
wait_file_changed() {
  local file=$1 old=$2 deadline=$((SECONDS + TIMEOUT))
  while [ $SECONDS -le $deadline ]; do
    if [ -s "$file" ] && ! cmp -s "$file" "$old"; then return 0; fi
    sleep 0.2
  done
  return 1
}

case_terms_solo_normals() {
  start_viewer --layout single --subdivisions 16
  local all=$STABLE prev=$STABLE cur name
  # T cycles ambient, diffuse, specular, all: each a different egg, the last the first again.
  for name in ambient diffuse specular; do
    key t
    cur=$(wait_changed "$prev" 0.01) || fail "T (to $name) did not change the egg"
    prev=$cur
  done
  local red blue r g b
  key t
  cur=$(wait_changed "$prev" 0.01) || fail "T (back to all) did not change the egg"
  "$CHECK" same "$all" "$cur" $EGG 0.001 || fail "four T presses did not come back to all terms"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] || fail "terms marked the scene unsaved"
  # Shift+2: the blue light alone; no red anywhere, and the scene is not marked changed.
  key shift+2
  cur=$(wait_changed "$all" 0.01) || fail "Shift+2 did not change the egg"
  read -r red blue < <("$CHECK" centroid "$cur" $EGG)
  [ "$red" = "-1.0" ] && awk -v b="$blue" 'BEGIN { exit !(b > 0) }' ||
    fail "solo light 2: want blue only (red centroid $red, blue $blue)"
  [ "$(xdotool getwindowname "$WID")" = "eggshade - default scene" ] || fail "solo marked the scene unsaved"
  key shift+2
  cur=$(wait_changed "$cur" 0.01) || fail "Shift+2 again did not change the egg"
  "$CHECK" same "$all" "$cur" $EGG 0.001 || fail "Shift+2 twice did not bring back both lights"
  # V: the normals as colours. The egg's middle faces the camera (elevation 15): N about
  # (0, 0.26, 0.97), i.e. RGB about (128, 160, 251).
  key v
  cur=$(wait_changed "$all" 0.05) || fail "V did not change the egg"
  read -r r g b < <("$CHECK" pixel "$cur" $(egg_point 0.5 0.5))
  [ "$r" -ge 100 ] && [ "$r" -le 156 ] && [ "$g" -ge 130 ] && [ "$g" -le 190 ] && [ "$b" -ge 230 ] ||
    fail "normals view at the egg's middle: want about (128,160,251), got ($r,$g,$b)"
  key v
  cur=$(wait_changed "$cur" 0.05) || fail "V again did not change the egg"
  "$CHECK" same "$all" "$cur" $EGG 0.001 || fail "V twice did not bring back the lit egg"
  quit_viewer
}

case_probe() {
  local log=$WORK/probe.json prev=$WORK/probe-prev.json out pt
  export EGGSHADE_PROBE_LOG=$log
  start_viewer --layout single --subdivisions 16
  # Phong: the colour written equals the breakdown's total within one 8-bit step.
  for pt in "0.38 0.44" "0.58 0.65" "0.74 0.32" "0.22 0.79"; do
    # The Probe window opens at the right edge after the first probe and the egg is framed beside
    # it once the pointer leaves the scene (over the panel's title): each point is taken from where
    # the viewer says the egg is now.
    xdotool mousemove --window "$WID" $(panel_point 112 10)
    wait_stable >/dev/null || fail "unstable before probing at $pt"
    read_layout
    pt=$(egg_point $pt)
    cp "$log" "$prev" 2>/dev/null || : >"$prev"
    probe_click $pt
    wait_file_changed "$log" "$prev" || fail "Ctrl+click at $pt wrote no probe"
    out=$("$CHECK" probe "$log" phong 1) || fail "Phong probe at $pt: pixel vs total (max step, expected step, mode): $out; $(cat "$log")"
  done
  read_layout
  wait_stable >/dev/null || fail "unstable after probing"
  # The probe follows its point while the light moves: re-probed, new numbers, same (u, v).
  local u0 u1
  read -r _ _ _ u0 <<<"$out"
  cp "$log" "$prev"
  read -r bx by <<<"$(below_egg 0.1 140)"  # below the egg, clear of the panel and the Probe window
  drag 3 "$bx" "$by" $((bx + 200)) "$by"
  wait_file_changed "$log" "$prev" || fail "moving the light did not update the probe"
  wait_stable >/dev/null || fail "unstable after the light drag"
  out=$("$CHECK" probe "$log" phong 1) || fail "after the light moved: $out"
  read -r _ _ _ u1 <<<"$out"
  awk -v a="$u0" -v b="$u1" 'BEGIN { d = a - b; exit !(d < 0.01 && d > -0.01) }' ||
    fail "the probe did not stay on its point (u $u0 -> $u1)"
  # Gouraud: the pixel is the interpolated vertex colours (expected_pixel), not the total.
  key g
  wait_stable >/dev/null || fail "unstable after G"
  cp "$log" "$prev"
  probe_click $(egg_point 0.38 0.44)
  wait_file_changed "$log" "$prev" || fail "Gouraud Ctrl+click wrote no probe"
  out=$("$CHECK" probe "$log" gouraud 255) || fail "Gouraud probe: $out"
  read -r _ expected _ <<<"$out"
  [ "$expected" -le 1 ] || fail "Gouraud: pixel differs from the interpolated vertex colours by $expected"
  # Side by side (C): the probe takes the shading of the egg under the pointer (Gouraud | Phong).
  key c
  wait_stable >/dev/null || fail "unstable after C"
  read_layout
  cp "$log" "$prev"
  probe_click $(egg_point 0.6 0.4 egg1)
  wait_file_changed "$log" "$prev" || fail "side by side: no probe on the right egg"
  out=$("$CHECK" probe "$log" phong 1) || fail "side by side, right egg: want Phong within 1: $out"
  cp "$log" "$prev"
  probe_click $(egg_point 0.4 0.4 egg0)
  wait_file_changed "$log" "$prev" || fail "side by side: no probe on the left egg"
  "$CHECK" probe "$log" gouraud 255 >/dev/null || fail "side by side, left egg: want Gouraud: $(cat "$log")"
  # A probe click on the background ends the probe (and logs a miss).
  cp "$log" "$prev"
  probe_click $(below_egg 0.06 150)
  wait_file_changed "$log" "$prev" || fail "a background Ctrl+click wrote nothing"
  [ "$("$CHECK" probe "$log" phong 1)" = "no hit" ] || fail "background probe: $(cat "$log")"
  quit_viewer
  # An EGGSHADE_PROBE_LOG that cannot be written is a warning, and the viewer goes on (it used
  # to exit, losing unsaved work).
  export EGGSHADE_PROBE_LOG=/nonexistent-dir/probe.json
  WID=""  # a new viewer, a new window
  start_viewer --layout single --subdivisions 16
  probe_click 470 330
  local deadline=$((SECONDS + TIMEOUT))
  until grep -q '^eggshade: warning: EGGSHADE_PROBE_LOG: /nonexistent-dir/probe.json: .*the probe log is off' "$WORK/stderr"; do
    kill -0 "$PID" 2>/dev/null || fail "the viewer exited when the probe log could not be written"
    [ $SECONDS -gt $deadline ] && fail "no warning about the unwritable probe log"
    sleep 0.2
  done
  probe_click 520 400  # probing goes on, logged no more
  wait_stable >/dev/null || fail "unstable after probing with an unwritable log"
  kill -0 "$PID" 2>/dev/null || fail "the viewer exited after the warning"
  quit_viewer
  unset EGGSHADE_PROBE_LOG
}

case_shader_watch() {
  local dir=$WORK/shaders
  ALLOWED_STDERR='^eggshade: GL debug \(type 0x824c, id [0-9]+, severity 0x[0-9a-f]+\): [0-9]+:[0-9]+\([0-9]+\): (error|warning)'
  cp -r "$SHADERS_SRC" "$dir"
  start_viewer --layout single --subdivisions 16 --shaders "$dir"
  local orig=$STABLE edited broken fixed redx bluex
  local px py pw ph
  read -r px py pw ph <<<"$PANEL"
  local LOGAREA="$px $py $pw 260"  # the Shaders section at the top of the panel
  # An edit is picked up: red and blue swap sides.
  sed -i 's/lightingUnclamped(v_position, N, u_eye)/lightingUnclamped(v_position, N, u_eye).bgr/' "$dir/phong.frag"
  grep -q '\.bgr' "$dir/phong.frag" || fail "the test's edit did not apply"
  edited=$(wait_changed "$orig" 0.01) || fail "an edit of phong.frag was not picked up"
  read -r redx bluex < <("$CHECK" centroid "$edited" $EGG)
  awk -v r="$redx" -v b="$bluex" 'BEGIN { exit !(r > b) }' || fail "the edit's image: red x $redx, blue x $bluex"
  # A broken file: the log appears in the panel, the viewer keeps the last good program.
  printf 'this is not GLSL;\n' >>"$dir/phong.frag"
  broken=$(wait_changed "$edited" 0.01 "$LOGAREA") || fail "no compiler log in the panel after breaking phong.frag"
  kill -0 "$PID" 2>/dev/null || fail "the viewer exited on a broken shader"
  "$CHECK" same "$edited" "$broken" $EGG 0.001 || fail "the image changed with a broken shader"
  # Fixed (the original file back): the first image again, and the log is gone.
  cp "$SHADERS_SRC/phong.frag" "$dir/phong.frag"
  fixed=$(wait_changed "$broken" 0.01) || fail "fixing phong.frag was not picked up"
  "$CHECK" same "$orig" "$fixed" $EGG 0.001 || fail "the fixed shader does not give the first image"
  "$CHECK" same "$orig" "$fixed" $LOGAREA 0.002 || fail "the compiler log is still shown after the fix"
  quit_viewer
}
