#version 330 core
// The egg's coverage: white wherever it is drawn (on a black background), for the difference
// view's statistics, which count only the egg's pixels.
out vec4 fragColour;

void main() {
    fragColour = vec4(1.0);
}
