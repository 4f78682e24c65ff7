#version 330 core
// Writes the unclamped colour computed by glsl_lighting.vert into a float target.
flat in vec3 v_colour;
out vec4 fragColour;

void main() {
    fragColour = vec4(v_colour, 1.0);
}
