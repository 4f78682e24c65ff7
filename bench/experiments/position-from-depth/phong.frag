#version 330 core
// A cost proxy for the position made from the pixel and its depth: the same arithmetic (a 4x4
// product and a divide per fragment) with the view-projection in place of its inverse, so the
// image is not right; only its time is measured (bench/experiments/position-from-depth.sh).
#include "lighting.glsl"
uniform mat4 u_viewProjection;
in vec3 v_normal;
out vec4 fragColour;

void main() {
    vec4 p = u_viewProjection * vec4(gl_FragCoord.xy * (2.0 / 1280.0) - 1.0, gl_FragCoord.z * 2.0 - 1.0, 1.0);
    vec3 v_position = p.xyz / p.w;
    vec3 N = normalize(v_normal);
    fragColour = vec4(encodeOutput(lightingUnclamped(v_position, N, u_eye)), 1.0);
}
