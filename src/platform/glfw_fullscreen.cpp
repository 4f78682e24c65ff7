// Presentation mode's window (docs/viewer.md "Presentation mode"): fullscreen on the monitor the
// window is on and back, and that monitor's size; in the browser, the page's Fullscreen API.
#include "platform/glfw_window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#ifdef __EMSCRIPTEN__
#include "platform/browser_fullscreen.hpp"
#endif

namespace eggshade {

#ifdef __EMSCRIPTEN__

void GlfwWindow::setFullscreen(bool on) {
  if (on)
    browser::requestFullscreen();
  else
    browser::exitFullscreen();
}

bool GlfwWindow::fullscreen() const { return browser::isFullscreen(); }

std::optional<GlfwWindow::Monitor> GlfwWindow::monitor() const {
  const browser::ScreenSize screen = browser::screenPixelSize();
  return Monitor{screen.width, screen.height, 0, 0};
}

#else

namespace {

// The monitor under the window's centre (in the virtual screen's coordinates), else the primary.
GLFWmonitor* monitorUnder(GLFWwindow* window) {
  if (GLFWmonitor* filled = glfwGetWindowMonitor(window)) return filled;
  int x = 0, y = 0, width = 0, height = 0;
  glfwGetWindowPos(window, &x, &y);
  glfwGetWindowSize(window, &width, &height);
  const int cx = x + width / 2, cy = y + height / 2;
  int count = 0;
  GLFWmonitor** monitors = glfwGetMonitors(&count);
  for (int k = 0; k < count; ++k) {
    int mx = 0, my = 0;
    glfwGetMonitorPos(monitors[k], &mx, &my);
    const GLFWvidmode* mode = glfwGetVideoMode(monitors[k]);
    if (mode && cx >= mx && cx < mx + mode->width && cy >= my && cy < my + mode->height) return monitors[k];
  }
  return glfwGetPrimaryMonitor();
}

}  // namespace

void GlfwWindow::setFullscreen(bool on) {
  if (on == fullscreen()) return;
  if (on) {
    GLFWmonitor* monitor = monitorUnder(window_);
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    if (!mode) return;  // no monitor to fill: the window stays as it is
    Placement was;
    glfwGetWindowPos(window_, &was.x, &was.y);
    glfwGetWindowSize(window_, &was.width, &was.height);
    windowed_ = was;
    // The monitor's own video mode: no mode switch, only the window made to cover it.
    glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
  } else {
    const Placement was = windowed_.value_or(Placement{64, 64, 1280, 800});
    glfwSetWindowMonitor(window_, nullptr, was.x, was.y, was.width, was.height, GLFW_DONT_CARE);
    windowed_.reset();
  }
}

bool GlfwWindow::fullscreen() const { return glfwGetWindowMonitor(window_) != nullptr; }

std::optional<GlfwWindow::Monitor> GlfwWindow::monitor() const {
  GLFWmonitor* monitor = monitorUnder(window_);
  const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
  if (!mode) return std::nullopt;
  Monitor m{mode->width, mode->height, 0, 0};
  glfwGetMonitorPhysicalSize(monitor, &m.widthMm, &m.heightMm);
  return m;
}

#endif

}  // namespace eggshade
