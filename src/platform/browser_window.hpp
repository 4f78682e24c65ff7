// The browser platform (Emscripten only): the page's canvas as a GLFW window with a WebGL 2
// context (Emscripten's GLFW 3.2 emulation), the page itself (address, title, status line) and
// the frame loop, which the browser drives (requestAnimationFrame) instead of a `while` loop.
#pragma once

#include <functional>
#include <string>

struct GLFWwindow;

namespace eggshade::browser {

// location.search ("?…" or "") and location.hash ("#…" or "").
std::string locationSearch();
std::string locationHash();
// document.title.
void setTitle(const std::string& title);
// The page's status line under the canvas: empty hides it; an error is shown as one.
void showStatus(const std::string& text, bool isError);

// The size the canvas would have filling the browser window, in device pixels.
struct PixelSize {
  int width = 0, height = 0;
};
PixelSize windowPixelSize();

// The canvas as a window. One per page (Emscripten's GLFW has one window). Its framebuffer has
// neither depth, alpha nor multisampling: the renderer draws into its own target, which is
// copied there (so ?samples= is the renderer's MSAA, as on the command line).
class Window {
 public:
  // Throws std::runtime_error when the browser cannot make a WebGL 2 context.
  Window(int width, int height, const char* title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // The canvas's drawing buffer in pixels; its CSS size is that divided by devicePixelRatio,
  // so that one canvas pixel is one device pixel.
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  GLFWwindow* handle() const { return window_; }

  // Key presses (GLFW key codes, GLFW_MOD_* bits) while the page has the focus.
  void onKey(std::function<void(int key, int mods)> callback) { onKey_ = std::move(callback); }
  // The browser window's size changed (the page may refit the canvas).
  void onWindowResize(std::function<void()> callback) { onWindowResize_ = std::move(callback); }

 private:
  GLFWwindow* window_ = nullptr;
  int width_ = 0, height_ = 0;
  std::function<void(int, int)> onKey_;
  std::function<void()> onWindowResize_;
};

// Calls `frame` once per display frame from now on; never returns to the caller's loop (the
// browser owns it). `frame` returns false to stop.
void runFrameLoop(std::function<bool()> frame);

}  // namespace eggshade::browser
