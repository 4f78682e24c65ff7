#version 330 core
// One colour with alpha: the wireframe is blended over the shaded egg so both stay readable.
uniform vec3 u_colour;
uniform float u_alpha;
out vec4 fragColour;

void main() {
    fragColour = vec4(u_colour, u_alpha);
}
