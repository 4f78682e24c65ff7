// Emscripten's GLFW for the canvas and its key events, its HTML5 API for sizes and the window's
// resize event, and two small JavaScript functions for the address and the status line.
#include "platform/browser_window.hpp"

#include <GLFW/glfw3.h>
#include <emscripten.h>
#include <emscripten/html5.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>

namespace eggshade::browser {
namespace {

// A JavaScript string as a malloc'ed C string (freed by the caller).
EM_JS(char*, jsLocationPart, (int hash), {
  const text = hash ? window.location.hash : window.location.search;
  const size = lengthBytesUTF8(text) + 1;
  const out = _malloc(size);
  stringToUTF8(text, out, size);
  return out;
});

EM_JS(void, jsShowStatus, (const char* text, int isError), {
  const status = document.getElementById("status");
  if (!status) return;
  status.textContent = UTF8ToString(text);
  status.className = isError ? "error" : "";
  status.hidden = status.textContent.length == 0;
});

std::string takeString(char* text) {
  const std::string out = text ? text : "";
  std::free(text);
  return out;
}

Window* theWindow = nullptr;  // Emscripten's GLFW has one window; its callbacks find it here

}  // namespace

std::string locationSearch() { return takeString(jsLocationPart(0)); }
std::string locationHash() { return takeString(jsLocationPart(1)); }
void setTitle(const std::string& title) { emscripten_set_window_title(title.c_str()); }
void showStatus(const std::string& text, bool isError) { jsShowStatus(text.c_str(), isError ? 1 : 0); }

PixelSize windowPixelSize() {
  double cssWidth = 0, cssHeight = 0;
  // The canvas's container fills the window less the status line (see the page's style sheet).
  emscripten_get_element_css_size("#stage", &cssWidth, &cssHeight);
  const double ratio = emscripten_get_device_pixel_ratio();
  return {std::max(1, static_cast<int>(std::lround(cssWidth * ratio))),
          std::max(1, static_cast<int>(std::lround(cssHeight * ratio)))};
}

Window::Window(int width, int height, const char* title) {
  if (!glfwInit()) throw std::runtime_error("GLFW (Emscripten's) did not start");
  // GLFW_CLIENT_API stays OpenGL: Emscripten then makes a WebGL context, version 2 by the link
  // flags (-sMIN_WEBGL_VERSION=2).
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_DEPTH_BITS, 0);
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  glfwWindowHint(GLFW_ALPHA_BITS, 0);
  window_ = glfwCreateWindow(width, height, title, nullptr, nullptr);
  if (!window_)
    throw std::runtime_error(
        "this browser cannot make a WebGL 2 context (WebGL 2 may be off or unsupported)");
  glfwMakeContextCurrent(window_);
  theWindow = this;
  resize(width, height);
  glfwSetKeyCallback(window_, [](GLFWwindow*, int key, int, int action, int mods) {
    if (theWindow && theWindow->onKey_ && action == GLFW_PRESS) theWindow->onKey_(key, mods);
  });
  emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, false,
                                 [](int, const EmscriptenUiEvent*, void*) -> EM_BOOL {
                                   if (theWindow && theWindow->onWindowResize_) theWindow->onWindowResize_();
                                   return false;
                                 });
}

Window::~Window() {
  emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, false, nullptr);
  theWindow = nullptr;
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void Window::resize(int width, int height) {
  width_ = width;
  height_ = height;
  glfwSetWindowSize(window_, width, height);  // the drawing buffer
  const double ratio = emscripten_get_device_pixel_ratio();
  emscripten_set_element_css_size("#canvas", width / ratio, height / ratio);
}

void runFrameLoop(std::function<bool()> frame) {
  static std::function<bool()> current;  // the browser calls back long after this returns
  current = std::move(frame);
  emscripten_set_main_loop(
      [] {
        if (!current()) emscripten_cancel_main_loop();
      },
      0, false);  // 0: at the display's rate (requestAnimationFrame)
}

}  // namespace eggshade::browser
