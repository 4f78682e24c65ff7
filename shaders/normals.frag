#version 330 core
// The normals view: the shading normal as a colour (RGB = N*0.5+0.5), so a wrong normal at a
// pole or along the seam shows at once as a change of hue.
#include "egg.glsl"

in vec3 v_position;
in vec3 v_normal;
uniform bool u_facet;     // Flat: the triangle's own normal, as flat.frag computes it
uniform bool u_analytic;  // Analytic: the surface's normal at the point, as analytic.frag has it
out vec4 fragColour;

void main() {
    vec3 N = u_facet      ? normalize(cross(dFdx(v_position), dFdy(v_position)))
             : u_analytic ? eggNormalAt(v_position)
                          : normalize(v_normal);
    fragColour = vec4(N * 0.5 + 0.5, 1.0);
}
