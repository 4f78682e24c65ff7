#version 330 core
// Overlays drawn as lines (wireframe, normals, the probe's arrows): world-space positions, one
// flat colour. The wireframe's lines lie on the egg's surface: u_towardsEye moves each point
// that share of the way to the eye, so the depth test keeps the near side's edges (0: as is).
layout(location = 0) in vec3 a_position;
uniform mat4 u_viewProjection;
uniform vec3 u_eye;
uniform float u_towardsEye;

void main() {
    gl_Position = u_viewProjection * vec4(mix(a_position, u_eye, u_towardsEye), 1.0);
}
