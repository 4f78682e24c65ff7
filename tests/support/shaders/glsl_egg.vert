#version 330 core
// Evaluates egg.glsl at given inputs: input k is drawn at pixel (k mod width, k / width) of a
// float target, so the exact shader result can be read back (tests/gl/test_glsl_egg.cpp).
#include "egg.glsl"

layout(location = 0) in vec3 a_position;
uniform int u_targetWidth;
uniform int u_targetHeight;
uniform int u_function;  // 0: eggNormal(a_position.xy), 1: eggNormalAt(a_position), 2: eggParameters
flat out vec3 v_colour;

void main() {
    int x = gl_VertexID % u_targetWidth, y = gl_VertexID / u_targetWidth;
    if (u_function == 0)
        v_colour = eggNormal(a_position.xy);
    else if (u_function == 1)
        v_colour = eggNormalAt(a_position);
    else
        v_colour = vec3(eggParameters(a_position), 0.0);
    gl_Position = vec4((float(x) + 0.5) / float(u_targetWidth) * 2.0 - 1.0,
                       (float(y) + 0.5) / float(u_targetHeight) * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = 1.0;
}
