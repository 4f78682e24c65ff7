#version 330 core
// Issue 14's large-N experiment (bench/experiments/position-from-depth.sh): only the normal is
// handed to the rasteriser; the fragment shaders make the position from the pixel and its depth.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_viewProjection;
out vec3 v_normal;

void main() {
    v_normal = a_normal;
    gl_Position = u_viewProjection * vec4(a_position, 1.0);
}
