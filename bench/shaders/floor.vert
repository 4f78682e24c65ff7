#version 330 core
// Rasteriser floor: only the transform, so what is left of a frame is clearing, rasterising and
// depth-testing the egg (bench only; the renderer never uses it).
layout(location = 0) in vec3 a_position;
uniform mat4 u_viewProjection;

void main() { gl_Position = u_viewProjection * vec4(a_position, 1.0); }
