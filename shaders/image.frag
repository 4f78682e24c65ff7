#version 330 core
// Copies an image pixel for pixel into the viewport it is drawn in: the kept reference egg, or the
// difference view's heat map.
uniform sampler2D u_image;
uniform ivec2 u_origin;      // the viewport's bottom-left corner in target pixels (GL's convention)
uniform bool u_topRowFirst;  // the image's row 0 is its top row (made on the CPU), not its bottom
out vec4 fragColour;

void main() {
    ivec2 size = textureSize(u_image, 0);
    ivec2 p = ivec2(gl_FragCoord.xy) - u_origin;
    if (u_topRowFirst) p.y = size.y - 1 - p.y;
    fragColour = texelFetch(u_image, p, 0);
}
