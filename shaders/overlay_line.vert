#version 330 core
// Overlays drawn as lines (wireframe, normals): world-space positions, one flat colour.
layout(location = 0) in vec3 a_position;
uniform mat4 u_viewProjection;

void main() {
    gl_Position = u_viewProjection * vec4(a_position, 1.0);
}
