#version 330 core
// Flat: per fragment with the normal of the triangle's own plane, for the faceted look.
#include "lighting.glsl"

in vec3 v_position;
out vec4 fragColour;

void main() {
    // The screen-space derivatives of the position span the triangle's plane; for a front-facing
    // (counter-clockwise) triangle their cross product points towards the viewer.
    vec3 N = normalize(cross(dFdx(v_position), dFdy(v_position)));
    fragColour = vec4(encodeOutput(lightingUnclamped(v_position, N, u_eye)), 1.0);
}
