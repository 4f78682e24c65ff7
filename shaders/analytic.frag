#version 330 core
// Analytic: Phong with the egg's own normal at the fragment's point (egg.glsl) instead of the
// interpolated vertex normal, so what differs from Phong is the interpolation's error alone, and
// what differs from the reference is the flat facets' (docs/conventions.md "The analytic normal").
#include "lighting.glsl"
#include "egg.glsl"

in vec3 v_position;
out vec4 fragColour;

void main() {
    vec3 N = eggNormalAt(v_position);  // the model matrix is the identity (phong.vert)
    fragColour = vec4(encodeOutput(lightingUnclamped(v_position, N, u_eye)), 1.0);
}
