#version 330 core
// Phong and Flat: passes the world-space position and normal on for per-fragment lighting.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_viewProjection;
out vec3 v_position;
out vec3 v_normal;

void main() {
    v_position = a_position;  // the model matrix is the identity: the egg is in world space
    v_normal = a_normal;
    gl_Position = u_viewProjection * vec4(a_position, 1.0);
}
