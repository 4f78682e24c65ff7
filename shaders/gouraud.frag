#version 330 core
// Gouraud: writes the interpolated vertex colour (sRGB-encoded when asked for).
#include "lighting.glsl"

in vec3 v_colour;
out vec4 fragColour;

void main() {
    fragColour = vec4(encodeOutput(v_colour), 1.0);
}
