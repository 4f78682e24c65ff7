# Window cases: the Your equation section (docs/equation.md). --equation opens it; a declared
# parameter's slider changes the picture; a syntax error typed into the editor and compiled with
# Ctrl+Enter shows at its line while the last good equation keeps drawing; fixed, it compiles; the
# shipped text compiled as one's own draws exactly what the shipped Phong does (the difference
# view's numbers: max 0).

# Scrolls the panel with the wheel until the widget NAME is wholly in the window.
scroll_to_widget() {
  local x y w h tries=0
  read -r x y w h <<<"$(wait_widget "$1")"
  while [ "$h" -le 0 ] || [ $((y + h)) -gt $((HEIGHT - 10)) ]; do
    [ $tries -ge 40 ] && fail "the widget $1 never scrolled into view (at y $y)"
    xdotool mousemove --window "$WID" $(panel_point 60 200)
    xdotool click 5
    sleep 0.2
    read -r x y w h <<<"$(wait_widget "$1")"
    tries=$((tries + 1))
  done
  wait_settled || fail "the panel did not settle after scrolling"
}

# Ctrl+Enter with Ctrl held over a frame or two: Dear ImGui 1.86 reads the modifiers' state at
# each frame, and a press and release within one frame is not seen with Ctrl down.
ctrl_enter() {
  xdotool keydown ctrl
  sleep 0.5
  xdotool key Return
  sleep 0.5
  xdotool keyup ctrl
}

case_equation_editor() {
  # The test's debug context (EGGSHADE_GL_DEBUG) also reports the compiler's errors on stderr.
  ALLOWED_STDERR='^eggshade: GL debug \(type 0x824c, id [0-9]+, severity 0x[0-9a-f]+\): [0-9]+:[0-9]+\([0-9]+\): (error|warning)'
  # A wrapped diffuse term with a slider (tests/corpus/equations, shared with the browser's test).
  cp "$SHADERS_SRC/../tests/corpus/equations/wrap.glsl" "$WORK/wrap.glsl"
  start_viewer --equation "$WORK/wrap.glsl" --layout side --left phong --right custom --subdivisions 16
  local yours first slid broken fixed x y w h
  scroll_to_widget equation.parameter.wrap
  first=$(wait_stable) || fail "no stable image"
  yours=$(where egg1) || fail "no second egg"
  # The slider: a click at its left end sets wrap to 0, and only the custom egg changes.
  read -r x y w h <<<"$(wait_widget equation.parameter.wrap)"
  xdotool mousemove --window "$WID" $((x + 3)) $((y + h / 2)) click 1
  slid=$(wait_changed "$first" 0.02 "$yours") || fail "the parameter's slider did not change the custom egg"
  "$CHECK" same "$first" "$slid" $(where egg0) 0.001 || fail "the slider changed the shipped egg too"
  # A slash typed at the end of line 6, compiled with Ctrl+Enter: a syntax error at line 6. (Typed
  # characters only, and End: a key that a slow frame sees held may repeat, which they survive.)
  # A second between the steps: each lands in a frame of its own even in the sanitized build.
  point_widget equation.line.6 click
  sleep 1
  key End
  sleep 1
  xdotool type --delay 50 "/"
  sleep 1
  ctrl_enter
  wait_widget equation.problem.6 >/dev/null
  broken=$(wait_stable) || fail "no stable image with the error shown"
  "$CHECK" same "$slid" "$broken" $yours 0.001 || fail "the last good equation did not keep drawing"
  # Fixed: a second slash makes the first a comment; compiled, the error goes and the picture is
  # the same.
  sleep 1
  xdotool type --delay 50 "/"
  sleep 1
  ctrl_enter
  wait_widget_gone equation.problem.6
  fixed=$(wait_stable) || fail "no stable image after the fix"
  "$CHECK" same "$slid" "$fixed" $yours 0.001 || fail "the fixed equation draws another picture"
  # The shipped text as one's own, compiled: the difference view against Phong is exactly zero.
  key Escape
  point_widget equation.start click
  wait_widget_gone equation.start  # shown only while the draft is not the shipped text
  wait_no_toasts  # the fix's "compiled" gone: the next one is this compile's
  point_widget equation.compile click
  wait_toast "Your equation compiled"
  key d
  local deadline=$((SECONDS + TIMEOUT)) max=""
  until max=$("$CHECK" json "$LAYOUT" /difference/max 2>/dev/null) && [ "$max" = 0 ] &&
    [ "$("$CHECK" json "$LAYOUT" /regions/0/difference)" = true ]; do
    [ $SECONDS -gt $deadline ] && fail "the shipped text as yours differs from Phong by ${max:-?}"
    sleep 0.2
  done
  pixels=$("$CHECK" json "$LAYOUT" /difference/egg_pixels)
  [ "${pixels%.*}" -gt 1000 ] || fail "the difference covers only $pixels egg pixels"
  quit_viewer
}

# The watchdog: an equation whose frame takes seconds (a long loop per fragment: GL cannot stop it)
# is switched off after that frame, with a lasting notice, and the shipped equation draws.
case_equation_watchdog() {
  cat >"$WORK/slow.glsl" <<'GLSL'
// A deliberately slow equation: a long loop per light and fragment.
LightTerms lightTerms(vec3 N, vec3 L, vec3 V, Light light, Material material) {
    LightTerms terms;
    float x = dot(N, L);
    for (int i = 0; i < 40000; ++i) x = fract(sin(x * 12.9898 + float(i)) * 43758.5453);
    terms.ambient = light.ambient * material.ambient;
    terms.diffuse = max(dot(N, L), 0.0) * light.diffuse * material.diffuse * (0.999 + 0.001 * x);
    terms.specular = vec3(0.0);
    return terms;
}
GLSL
  start_viewer --equation "$WORK/slow.glsl" --layout single --samples 1
  wait_toast "the shipped equation draws instead"
  local deadline=$((SECONDS + TIMEOUT)) texts
  until texts=$("$CHECK" json "$LAYOUT" /canvas_texts) && [ -n "$texts" ] && ! grep -q "your equation" <<<"$texts"; do
    [ $SECONDS -gt $deadline ] && fail "the egg is still labelled with your equation: $texts"
    sleep 0.2
  done
  grep -q "Phong" <<<"$texts" || fail "the egg's label: $texts"
  quit_viewer
}
