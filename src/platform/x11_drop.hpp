// The text/uri-list of a drop on an X11 window as its source sent it, before GLFW's decoding.
#pragma once

#include <string>
#include <vector>

struct GLFWwindow;

namespace eggshade {

// Called from GLFW's drop callback: GLFW decodes the list loosely (any host accepted, `%00` ending
// the name, a malformed escape read as a NUL, an `http:` item passed on as a relative path) but
// leaves the converted selection on the window while the callback runs, so the raw lines can be
// read here. Empty when they cannot (no X11 display, the property gone): the paths GLFW gave are
// then all there is.
std::vector<std::string> x11DroppedUris(GLFWwindow* window);

}  // namespace eggshade
