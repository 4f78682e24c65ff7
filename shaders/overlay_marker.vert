#version 330 core
// A light marker: the unit sphere scaled and moved to the light's position.
layout(location = 0) in vec3 a_position;
uniform mat4 u_viewProjection;
uniform vec3 u_centre;
uniform float u_radius;
out vec3 v_position;
out vec3 v_normal;

void main() {
    v_normal = a_position;  // the unit sphere's position is its normal
    v_position = u_centre + u_radius * a_position;
    gl_Position = u_viewProjection * vec4(v_position, 1.0);
}
