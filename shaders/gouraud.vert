#version 330 core
// Gouraud: the equation per vertex; the clamped colour is interpolated.
#include "lighting.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_viewProjection;
out vec3 v_colour;

void main() {
    v_colour = clamp(lightingUnclamped(a_position, normalize(a_normal), u_eye), 0.0, 1.0);
    gl_Position = u_viewProjection * vec4(a_position, 1.0);
}
