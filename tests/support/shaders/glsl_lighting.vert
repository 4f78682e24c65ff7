#version 330 core
// Evaluates the lighting equation at given points: point k is drawn at pixel (k mod width, k / width)
// of a float target, so the exact shader result can be read back (tests/gl/test_glsl_lighting.cpp).
#include "lighting.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform int u_targetWidth;
uniform int u_targetHeight;
flat out vec3 v_colour;

void main() {
    int x = gl_VertexID % u_targetWidth, y = gl_VertexID / u_targetWidth;
    v_colour = lightingUnclamped(a_position, normalize(a_normal), u_eye);
    gl_Position = vec4((float(x) + 0.5) / float(u_targetWidth) * 2.0 - 1.0,
                       (float(y) + 0.5) / float(u_targetHeight) * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = 1.0;
}
