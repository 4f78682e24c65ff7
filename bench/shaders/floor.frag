#version 330 core
// Rasteriser floor: one constant colour, the cheapest fragment any lighting model could have.
out vec4 fragColour;

void main() { fragColour = vec4(0.8, 0.8, 0.8, 1.0); }
