// GLFW initialisation, window and context hints, and the callbacks that queue InputEvents.
#include "platform/glfw_window.hpp"
#ifdef EGGSHADE_X11_DROP
#include "platform/x11_drop.hpp"
#endif

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <utility>

#define GLFW_INCLUDE_NONE  // glad provides the GL declarations; GLFW must not include GL/gl.h
#include <GLFW/glfw3.h>
#ifdef __EMSCRIPTEN__
// The browser build: Emscripten's GLFW (the 3.2 API) on the page's canvas, a WebGL 2 context
// (docs/browser.md).
#include <emscripten.h>

#include "platform/browser_page.hpp"
#endif

namespace eggshade {
namespace {

// GLFW reports errors through a callback; the last one explains a failed call.
std::string& lastGlfwError() {
  static std::string text;
  return text;
}

void onGlfwError(int, const char* description) { lastGlfwError() = description ? description : "?"; }

Modifiers modifiers(int mods) {
  return {(mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_ALT) != 0};
}

// '=', '-' or '+' for the keys of Ctrl+= / Ctrl+- (the layout's own, or the keypad's), else 0.
char zoomCharacter(int key, const char* name) {
  if (name && std::strlen(name) == 1 && std::strchr("=-+", name[0])) return name[0];
  if (key == GLFW_KEY_KP_ADD) return '+';
  if (key == GLFW_KEY_KP_SUBTRACT) return '-';
  if (!name && key == GLFW_KEY_EQUAL) return '=';
  if (!name && key == GLFW_KEY_MINUS) return '-';
  return 0;
}

// The character a shortcut reads for a key: the layout's letter or digit for it (`name`, from
// glfwGetKeyName; nullptr where there is none), else the key code's own letter or digit, else
// '=', '-' or '+' for Ctrl+= / Ctrl+-; 0 for any other key.
char shortcutCharacter(int key, const char* name) {
  if (name && std::strlen(name) == 1 && std::isalnum(static_cast<unsigned char>(name[0])))
    return static_cast<char>(std::tolower(static_cast<unsigned char>(name[0])));
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) return static_cast<char>('a' + (key - GLFW_KEY_A));
  if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) return static_cast<char>('0' + (key - GLFW_KEY_0));
  return zoomCharacter(key, name);
}

// The named keys of presentation mode (platform/input_events.hpp), Key::Other for the rest.
Key presentationKey(int key) {
  switch (key) {
    case GLFW_KEY_F11: return Key::F11;
    case GLFW_KEY_PAGE_DOWN: return Key::PageDown;
    case GLFW_KEY_PAGE_UP: return Key::PageUp;
    case GLFW_KEY_HOME: return Key::Home;
    case GLFW_KEY_END: return Key::End;
    case GLFW_KEY_SPACE: return Key::Space;
    case GLFW_KEY_BACKSPACE: return Key::Backspace;
    default: return Key::Other;
  }
}

std::string withReason(const std::string& what) {
  return lastGlfwError().empty() ? what : what + " (" + lastGlfwError() + ")";
}

}  // namespace

GlfwWindow::GlfwWindow(const WindowOptions& options) {
  glfwSetErrorCallback(&onGlfwError);
  lastGlfwError().clear();
  if (!glfwInit())
    throw NoDisplayError(withReason("cannot open a window: no display server (X11 or Wayland) found"));

  auto hints = [&](int samples) {
    glfwDefaultWindowHints();
#ifdef __EMSCRIPTEN__
    // WebGL 2 by the link flags; the canvas's drawing buffer gets a depth buffer and, with
    // samples, the browser's antialiasing (whose sample count the browser chooses).
    glfwWindowHint(GLFW_SAMPLES, samples > 1 ? samples : 0);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    glfwWindowHint(GLFW_ALPHA_BITS, 0);
#else
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);  // macOS only gives core this way
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SAMPLES, samples > 1 ? samples : 0);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // the requested size is in "standard" points
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);     // the lab writes colours as computed
#endif
  };
#ifdef __EMSCRIPTEN__
  browser::keepCanvasPixels();  // a frame may then redraw only what changed (docs/browser.md)
#endif
  // A display may not offer multisampled visuals (some X servers): fall back to none.
  for (int samples : {options.samples, 0}) {
    hints(samples);
    lastGlfwError().clear();
    window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    samples_ = samples > 1 ? samples : 0;
    if (window_ || samples <= 1) break;
  }
  if (!window_) {
#ifdef __EMSCRIPTEN__
    const std::string message =
        "this browser cannot make a WebGL 2 context (WebGL 2 may be off or unsupported)";
#else
    const std::string message = withReason("cannot create a window with an OpenGL 3.3 core context");
#endif
    glfwTerminate();
    throw std::runtime_error(message);
  }
  glfwSetWindowUserPointer(window_, this);
  glfwMakeContextCurrent(window_);
#ifdef __EMSCRIPTEN__
  keepsDrawingBuffer_ = browser::canvasKeepsPixels();
#else  // the browser presents once per display frame (requestAnimationFrame)
  glfwSwapInterval(options.vsync ? 1 : 0);
  // GLX only: GLFW's X11 build asks glXGetProcAddressARB, which knows GLX's own functions too.
  // Elsewhere (EGL, Wayland) the extension string is not GLX's and this stays off.
  if (glfwExtensionSupported("GLX_MESA_copy_sub_buffer")) {
    using CurrentDisplay = void* (*)();
    using CurrentDrawable = unsigned long (*)();
    const auto display = reinterpret_cast<CurrentDisplay>(glfwGetProcAddress("glXGetCurrentDisplay"));
    const auto drawable = reinterpret_cast<CurrentDrawable>(glfwGetProcAddress("glXGetCurrentDrawable"));
    const auto copy = reinterpret_cast<CopySubBuffer>(glfwGetProcAddress("glXCopySubBufferMESA"));
    if (display && drawable && copy && (display_ = display()) && (drawable_ = drawable()))
      copySubBuffer_ = copy;
  }
#endif

  glfwSetMouseButtonCallback(window_, &onMouseButton);
  glfwSetCursorPosCallback(window_, &onCursor);
  glfwSetScrollCallback(window_, &onScroll);
  glfwSetKeyCallback(window_, &onKey);
  glfwSetFramebufferSizeCallback(window_, &onResize);
  glfwSetWindowSizeCallback(window_, &onResize);
  glfwSetWindowCloseCallback(window_, &onClose);
  glfwSetWindowRefreshCallback(window_, &onRefresh);
  glfwSetWindowFocusCallback(window_, &onFocus);
  glfwSetDropCallback(window_, &onDrop);
}

GlfwWindow::~GlfwWindow() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

GlfwWindow& GlfwWindow::from(GLFWwindow* window) {
  return *static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window));
}

Size GlfwWindow::framebufferSize() const {
  Size s;
  glfwGetFramebufferSize(window_, &s.width, &s.height);
  return s;
}

Size GlfwWindow::windowSize() const {
  Size s;
  glfwGetWindowSize(window_, &s.width, &s.height);
  return s;
}

float GlfwWindow::contentScale() const {
#ifdef __EMSCRIPTEN__
  // The canvas is sized in device pixels (one per canvas pixel), so the panel scales by the ratio.
  return std::max(1.0f, static_cast<float>(emscripten_get_device_pixel_ratio()));
#else
  float x = 1, y = 1;
  glfwGetWindowContentScale(window_, &x, &y);
  return x > 0 ? x : 1.0f;
#endif
}

#ifdef __EMSCRIPTEN__
// The page's title is the page's own signal (`eggshade` once drawn, or the error line: docs/browser.md,
// "The browser"); the scene's name and unsaved mark are in the panel's Scene section.
void GlfwWindow::setTitle(const std::string&) {}
#else
void GlfwWindow::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
#endif
void GlfwWindow::swapBuffers() { glfwSwapBuffers(window_); }

#ifdef __EMSCRIPTEN__
// The browser composites the canvas as it is once the frame's task returns: nothing to copy.
void GlfwWindow::presentRegions(const std::vector<PixelRect>&, int) { assert(keepsDrawingBuffer_); }

std::string GlfwWindow::unmaskedRenderer() const { return browser::unmaskedRenderer(); }
#else
void GlfwWindow::presentRegions(const std::vector<PixelRect>& rects, int height) {
  assert(copySubBuffer_);
  for (const PixelRect& r : rects)  // GLX counts rows from the bottom
    copySubBuffer_(display_, drawable_, r.x, height - r.y - r.height, r.width, r.height);
}

std::string GlfwWindow::unmaskedRenderer() const { return ""; }
#endif
void GlfwWindow::waitEvents() { glfwWaitEvents(); }
void GlfwWindow::waitEvents(double seconds) { glfwWaitEventsTimeout(seconds); }
void GlfwWindow::pollEvents() { glfwPollEvents(); }
std::vector<InputEvent> GlfwWindow::takeEvents() { return std::exchange(events_, {}); }
std::vector<int> GlfwWindow::takeKeyPresses() { return std::exchange(keyPresses_, {}); }
bool GlfwWindow::keyDown(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }
bool GlfwWindow::closeRequested() const { return glfwWindowShouldClose(window_) != 0; }

void (*GlfwWindow::getProcAddress(const char* name))() { return glfwGetProcAddress(name); }

void GlfwWindow::onMouseButton(GLFWwindow* w, int button, int action, int mods) {
  MouseButtonEvent e;
  if (button == GLFW_MOUSE_BUTTON_LEFT)
    e.button = MouseButton::Left;
  else if (button == GLFW_MOUSE_BUTTON_RIGHT)
    e.button = MouseButton::Right;
  else if (button == GLFW_MOUSE_BUTTON_MIDDLE)
    e.button = MouseButton::Middle;
  else
    return;
  e.pressed = action == GLFW_PRESS;
  // Where the pointer was at this event: the last motion before it. glfwGetCursorPos asks the X
  // server where the pointer is now, which may be well past the press when events queue up.
  GlfwWindow& window = from(w);
  if (window.pointerKnown_)
    e.x = window.pointerX_, e.y = window.pointerY_;
  else
    glfwGetCursorPos(w, &e.x, &e.y);
  e.mods = modifiers(mods);
  window.events_.push_back(e);
}

void GlfwWindow::onCursor(GLFWwindow* w, double x, double y) {
  GlfwWindow& window = from(w);
  window.pointerX_ = x, window.pointerY_ = y, window.pointerKnown_ = true;
  window.events_.push_back(CursorEvent{x, y});
}

void GlfwWindow::onScroll(GLFWwindow* w, double dx, double dy) {
  // GLFW passes no modifiers with scrolling; Ctrl+scroll needs the keyboard's state.
  const bool ctrl = glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
                    glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
  const bool shift =
      glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  from(w).events_.push_back(ScrollEvent{dx, dy, Modifiers{ctrl, shift, false}});
}

void GlfwWindow::onKey(GLFWwindow* w, int key, int scancode, int action, int mods) {
  if (action == GLFW_PRESS) from(w).keyPresses_.push_back(key);
  if (action == GLFW_RELEASE) return;
  KeyEvent e;
  e.repeat = action == GLFW_REPEAT;
  e.mods = modifiers(mods);
#ifdef __EMSCRIPTEN__
  // Emscripten's GLFW has no key names, but its key codes are the browser's, which already follow
  // the layout's letters.
  (void)scancode;
  const char* keyName = nullptr;
#else
  const char* keyName = glfwGetKeyName(key, scancode);
#endif
  // Esc closes the innermost popup, dialog or toast, in the page too; it never quits.
  if (key == GLFW_KEY_ESCAPE)
    e.key = Key::Escape;
  else if (key == GLFW_KEY_F12)
    e.key = Key::F12;
  else if (presentationKey(key) != Key::Other)
    e.key = presentationKey(key);
  else if (const char c = shortcutCharacter(key, keyName)) {
    // The layout's character for the key, so shortcuts follow the printed key caps.
    e.key = Key::Character;
    e.character = c;
  } else {
    e.key = Key::Other;
  }
#ifdef __EMSCRIPTEN__
  if (e.key == Key::Character && e.character == 'q' && e.mods.ctrl)
    e.key = Key::Other;  // a page cannot close its tab
#endif
  from(w).events_.push_back(e);
}

void GlfwWindow::onResize(GLFWwindow* w, int, int) { from(w).events_.push_back(ResizeEvent{}); }

void GlfwWindow::onClose(GLFWwindow* w) {
  // Closing is the viewer's decision (it may ask about unsaved changes first): cancelled here,
  // and asked for as an event.
  glfwSetWindowShouldClose(w, GLFW_FALSE);
  from(w).events_.push_back(CloseEvent{});
}

void GlfwWindow::onDrop(GLFWwindow* w, int count, const char** paths) {
  DropEvent e;
  for (int k = 0; k < count; ++k)
    if (paths[k]) e.paths.emplace_back(paths[k]);
#ifdef EGGSHADE_X11_DROP
  e.uris = x11DroppedUris(w);
#endif
  from(w).events_.push_back(std::move(e));
}

void GlfwWindow::onRefresh(GLFWwindow* w) { from(w).events_.push_back(RefreshEvent{}); }

void GlfwWindow::onFocus(GLFWwindow* w, int focused) { from(w).events_.push_back(FocusEvent{focused != 0}); }

}  // namespace eggshade
