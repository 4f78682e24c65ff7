#version 330 core
// Phong: the interpolated normal renormalised, the equation per fragment.
#include "lighting.glsl"

in vec3 v_position;
in vec3 v_normal;
out vec4 fragColour;

void main() {
    vec3 N = normalize(v_normal);
    fragColour = vec4(encodeOutput(lightingUnclamped(v_position, N, u_eye)), 1.0);
}
