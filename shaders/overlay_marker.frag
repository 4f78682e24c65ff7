#version 330 core
// The marker keeps the light's diffuse colour; a head-on term only makes it read as a sphere.
in vec3 v_position;
in vec3 v_normal;
uniform vec3 u_eye;
uniform vec3 u_colour;
out vec4 fragColour;

void main() {
    float facing = max(dot(normalize(v_normal), normalize(u_eye - v_position)), 0.0);
    fragColour = vec4(u_colour * (0.55 + 0.45 * facing), 1.0);
}
