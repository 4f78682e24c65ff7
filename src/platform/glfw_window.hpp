// The viewer's window: GLFW set-up, a GL 3.3 core context, and its input turned into InputEvents.
// The header is free of GLFW and GL headers so the app layer sees neither.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/pixel_rect.hpp"
#include "platform/input_events.hpp"

struct GLFWwindow;

namespace eggshade {

// No X11 or Wayland server could be reached: the caller says so and points to `eggshade render`.
class NoDisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WindowOptions {
  int width = 1280, height = 800;  // window size in screen coordinates
  std::string title = "eggshade";
  int samples = 4;     // MSAA of the default framebuffer; 0 or 1: off
  bool debug = false;  // a KHR_debug context
  bool vsync = true;
};

struct Size {
  int width = 0, height = 0;
  bool operator==(const Size&) const = default;
};

class GlfwWindow {
 public:
  // Initialises GLFW, opens the window and makes its context current. Throws NoDisplayError when
  // there is no display server, std::runtime_error (one line) for any other failure.
  explicit GlfwWindow(const WindowOptions& options);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  GLFWwindow* handle() const { return window_; }
  Size framebufferSize() const;  // pixels: what glViewport wants
  Size windowSize() const;       // screen coordinates: what the mouse reports
  // The monitor's content scale (1 on a standard screen, 2 on a HiDPI one).
  float contentScale() const;
  int samples() const { return samples_; }  // what was granted

  void setTitle(const std::string& title);
  // Presentation mode (platform/glfw_fullscreen.cpp): fullscreen at the video mode of the monitor
  // under the window's centre, or back to the place and size the window had before. In the
  // browser, the page's Fullscreen API, which needs a recent key press or click.
  void setFullscreen(bool on);
  bool fullscreen() const;
  // The monitor the window is on (the one under its centre, or the one it fills): its video
  // mode's size in pixels and its physical size in millimetres (0 where unknown, as under Xvfb
  // or in a browser).
  struct Monitor {
    int width = 0, height = 0;
    int widthMm = 0, heightMm = 0;
  };
  std::optional<Monitor> monitor() const;
  void swapBuffers();
  // Whether the window can show parts of its back buffer (GLX_MESA_copy_sub_buffer, which Mesa's
  // X11 drivers have): the back buffer then keeps its pixels from frame to frame, as no swap
  // exchanges it, and a frame need only redraw and present what changed.
  // In the page: the canvas's WebGL context keeps its drawing buffer (preserveDrawingBuffer), and
  // the browser shows the canvas as the frame left it.
  bool canPresentRegions() const { return copySubBuffer_ != nullptr || keepsDrawingBuffer_; }
  // Shows the back buffer's `rects` (framebuffer pixels from the top-left, in a back buffer
  // `height` pixels high, which must be the size the driver drew the frame at) in the window and
  // leaves the back buffer as it is. Only where canPresentRegions().
  void presentRegions(const std::vector<PixelRect>& rects, int height);
  // The page: the GPU the browser draws with (WEBGL_debug_renderer_info's unmasked renderer: a
  // WebGL context's own GL_RENDERER says only "WebKit WebGL"); "" where not known, and on the desktop.
  std::string unmaskedRenderer() const;
  // Sleeps until an event arrives (no CPU used while idle).
  void waitEvents();
  // Sleeps until an event arrives or `seconds` pass.
  void waitEvents(double seconds);
  void pollEvents();
  // The events since the last call, in arrival order.
  std::vector<InputEvent> takeEvents();
  bool hasEvents() const { return !events_.empty(); }
  // GLFW key codes pressed since the last call (for ImGui's platform side: a key pressed and
  // released between two frames must still reach Dear ImGui 1.86, which samples keys per frame).
  std::vector<int> takeKeyPresses();
  bool keyDown(int glfwKey) const;
  bool closeRequested() const;

  // glfwGetProcAddress, in the shape loadGlFunctions() takes.
  static void (*getProcAddress(const char* name))();

 private:
  static GlfwWindow& from(GLFWwindow* window);
  static void onMouseButton(GLFWwindow*, int button, int action, int mods);
  static void onCursor(GLFWwindow*, double x, double y);
  static void onScroll(GLFWwindow*, double dx, double dy);
  static void onKey(GLFWwindow*, int key, int scancode, int action, int mods);
  static void onResize(GLFWwindow*, int width, int height);
  static void onClose(GLFWwindow*);
  static void onRefresh(GLFWwindow*);
  static void onFocus(GLFWwindow*, int focused);
  static void onDrop(GLFWwindow*, int count, const char** paths);

  GLFWwindow* window_ = nullptr;
  int samples_ = 0;
  // glXCopySubBufferMESA and what it is called with (void*: the header stays free of Xlib's).
  using CopySubBuffer = void (*)(void* display, unsigned long drawable, int x, int y, int width, int height);
  CopySubBuffer copySubBuffer_ = nullptr;
  bool keepsDrawingBuffer_ = false;
#ifndef __EMSCRIPTEN__
  void* display_ = nullptr;
  unsigned long drawable_ = 0;
#endif
  std::vector<InputEvent> events_;
  // The pointer as the last cursor event put it (in event order), for the position of a press.
  double pointerX_ = 0, pointerY_ = 0;
  bool pointerKnown_ = false;
  std::vector<int> keyPresses_;
  struct Placement {
    int x = 0, y = 0, width = 0, height = 0;
  };
  std::optional<Placement> windowed_;  // where the window was before it went fullscreen
};

}  // namespace eggshade
