// Reading the XdndSelection property (text/uri-list) that GLFW left on the window after a drop.
#include "platform/x11_drop.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <X11/Xatom.h>
#include <X11/Xlib.h>

// GLFW's X11 native access (glfw3native.h's declarations, which would also need the XRandR
// development headers for types this file does not use).
extern "C" {
Display* glfwGetX11Display(void);
Window glfwGetX11Window(GLFWwindow* window);
}

namespace eggshade {

std::vector<std::string> x11DroppedUris(GLFWwindow* glfwWindow) {
  std::vector<std::string> uris;
  Display* display = glfwGetX11Display();
  const Window window = glfwWindow ? glfwGetX11Window(glfwWindow) : 0;
  if (!display || !window) return uris;
  const Atom selection = XInternAtom(display, "XdndSelection", True);
  const Atom uriList = XInternAtom(display, "text/uri-list", True);
  if (selection == None || uriList == None) return uris;
  constexpr long kMaxLongs = (1 << 20) / 4;  // 1 MiB of names is more than any drop
  Atom type = None;
  int format = 0;
  unsigned long count = 0, after = 0;
  unsigned char* data = nullptr;
  if (XGetWindowProperty(display, window, selection, 0, kMaxLongs, False, uriList, &type, &format, &count,
                         &after, &data) == Success &&
      data && type == uriList && format == 8) {
    // RFC 2483: lines end in CRLF (a bare LF is taken too); '#' starts a comment line.
    const std::string text(reinterpret_cast<const char*>(data), count);
    for (std::size_t start = 0; start < text.size();) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      std::string line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty() && line.front() != '#') uris.push_back(line);
      start = end + 1;
    }
  }
  if (data) XFree(data);
  return uris;
}

}  // namespace eggshade
