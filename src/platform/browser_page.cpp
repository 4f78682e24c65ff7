// The page through Emscripten's HTML5 API (sizes, the window's resize event) and small JavaScript
// functions (the address, the status line, files in and out, the clipboard). The page's elements
// are in platform/browser_shell.html. No `//` comments inside EM_JS: its code is one line.
#include "platform/browser_page.hpp"

#define GLFW_INCLUDE_NONE  // no GL here: GLFW must not include the GL headers
#include <GLFW/glfw3.h>
#include <emscripten.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <sstream>

#include "platform/user_files.hpp"

namespace eggshade::browser {
namespace {

// The EM_JS bodies are JavaScript, which clang-format would lay out as C++.
// clang-format off
// A JavaScript string as a malloc'ed C string (freed by the caller). 0: search, 1: hash, 2: the
// address without them.
EM_JS(char*, jsLocationPart, (int part), {
  const where = window.location;
  const text = part == 0 ? where.search : part == 1 ? where.hash : where.origin + where.pathname;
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

EM_JS(void, jsOfferDefaults, (const char* address), {
  const status = document.getElementById("status");
  if (!status) return;
  const link = document.createElement("a");
  link.id = "defaults";
  link.href = UTF8ToString(address);
  link.textContent = "open with the defaults";
  status.appendChild(document.createTextNode(" "));
  status.appendChild(link);
});

EM_JS(void, jsShowCanvasButton, (const char* id, const char* label), {
  const button = document.getElementById(UTF8ToString(id));
  if (!button) return;
  button.textContent = UTF8ToString(label);
  button.hidden = false;
});

EM_JS(void, jsWarnOnConsole, (const char* text), { console.warn(UTF8ToString(text)); });

EM_JS(void, jsReplaceAddress, (const char* address), {
  const next = UTF8ToString(address);
  if (next != window.location.href) history.replaceState(history.state, "", next);
});

/* The browser asks only where the page had a user's gesture, and shows its own words. */
EM_JS(void, jsAskBeforeLeaving, (int ask), {
  if (!window.eggshadeLeaveGuard) {
    window.eggshadeLeaveGuard = function(event) {
      if (!window.eggshadeUnsaved) return;
      event.preventDefault();
      event.returnValue = "";
    };
    window.addEventListener("beforeunload", window.eggshadeLeaveGuard);
  }
  window.eggshadeUnsaved = ask != 0;
});

/* Each touch is turned into the mouse events GLFW listens for, on the canvas, at the finger (one
   finger) or at the middle of two: their distance's change as wheel notches, one per ninth of it,
   so that the camera's distance follows the fingers' (the viewer's notch is ×0.9, docs/viewer.md). */
EM_JS(void, jsAcceptTouch, (), {
  const canvas = Module["canvas"];
  let pinch = null, fingers = 0, pressing = false;
  const mouse = function(type, x, y, buttons) {
    canvas.dispatchEvent(new MouseEvent(type, {clientX: x, clientY: y, screenX: x, screenY: y, button: 0,
                                               buttons: buttons, bubbles: true, cancelable: true, view: window}));
  };
  const middle = function(touches) {
    const a = touches[0], b = touches[1];
    return {x: (a.clientX + b.clientX) / 2, y: (a.clientY + b.clientY) / 2,
            d: Math.hypot(a.clientX - b.clientX, a.clientY - b.clientY)};
  };
  const onTouch = function(event) {
    if (event.target != canvas) return;
    /* GLFW's own touch listeners (on the canvas) take a touch for a press where the mouse last
       was: they never see it. */
    event.stopImmediatePropagation();
    event.preventDefault();
    const touches = event.touches, first = event.changedTouches[0];
    if (event.type == "touchstart" && touches.length == 1) {
      /* The pointer is shown where the finger is a frame before the press, as a mouse's would be
         (the panel's widgets are hovered first). */
      fingers = 1;
      const x = first.clientX, y = first.clientY;
      mouse("mousemove", x, y, 0);
      pressing = true;
      requestAnimationFrame(function() { pressing = false; mouse("mousedown", x, y, 1); });
    } else if (touches.length == 2) {
      if (fingers == 1) mouse("mouseup", first.clientX, first.clientY, 0);
      fingers = 2;
      const now = middle(touches);
      if (pinch && event.type == "touchmove" && pinch.d > 0) {
        const steps = Math.log(now.d / pinch.d) / Math.log(1 / 0.9);
        if (Math.abs(steps) >= 1) {
          canvas.dispatchEvent(new WheelEvent("wheel", {clientX: now.x, clientY: now.y, deltaMode: 0,
                                                        deltaY: -100 * Math.trunc(steps), bubbles: true,
                                                        cancelable: true, view: window}));
          pinch = {x: now.x, y: now.y, d: pinch.d * Math.pow(1 / 0.9, Math.trunc(steps))};  /* the rest carried */
        }
      } else {
        pinch = now;
      }
    } else if (event.type == "touchmove" && fingers == 1 && !pressing) {
      mouse("mousemove", first.clientX, first.clientY, 1);
    } else if (event.type == "touchend" || event.type == "touchcancel") {
      /* A tap's press and release come between two display frames; the viewer's frame sees the
         buttons' state, so the release waits two frames: the press is seen first, as a click's. */
      const x = first.clientX, y = first.clientY;
      if (fingers == 1 && touches.length == 0)
        requestAnimationFrame(function() { requestAnimationFrame(function() {
          requestAnimationFrame(function() { mouse("mouseup", x, y, 0); }); }); });
      if (touches.length == 0) { fingers = 0; pinch = null; }
    }
  };
  ["touchstart", "touchmove", "touchend", "touchcancel"].forEach(function(type) {
    window.addEventListener(type, onTouch, {passive: false, capture: true});
  });
  canvas.style.touchAction = "none";
});

/* A file the user gives (chosen or dropped) is written to the working directory of the page's
   file system under its base name, then announced to eggshade_file_given. */
EM_JS(void, jsAcceptUserFiles, (), {
  const give = function(file) {
    let name = file.name.split("/").pop().split(String.fromCharCode(92)).pop();
    if (!name || name == "." || name == "..") name = "scene.json";
    file.arrayBuffer().then(function(bytes) {
      FS.writeFile(name, new Uint8Array(bytes));
      ccall("eggshade_file_given", null, ["string"], [name]);
    }, function(error) { console.error("eggshade: error: " + name + ": cannot be read (" + error + ")"); });
  };
  const input = document.getElementById("scene-file");
  if (input) input.addEventListener("change", function() {
    if (input.files.length > 0) give(input.files[0]);
    input.value = "";
  });
  const carriesFiles = function(event) {
    return event.dataTransfer && Array.from(event.dataTransfer.types).includes("Files");
  };
  document.addEventListener("dragover", function(event) {
    if (!carriesFiles(event)) return;
    event.preventDefault();
    event.dataTransfer.dropEffect = "copy";
  });
  document.addEventListener("drop", function(event) {
    if (!carriesFiles(event) || event.dataTransfer.files.length == 0) return;
    event.preventDefault();
    give(event.dataTransfer.files[0]);
  });
});

EM_JS(void, jsChooseFile, (), {
  const input = document.getElementById("scene-file");
  if (input) input.click();
});

EM_JS(void, jsDownload, (const char* path, const char* name, const char* type), {
  const blob = new Blob([FS.readFile(UTF8ToString(path))], {type: UTF8ToString(type)});
  const url = URL.createObjectURL(blob);
  const link = document.createElement("a");
  link.href = url;
  link.download = UTF8ToString(name);
  document.body.appendChild(link);
  link.click();
  link.remove();
  setTimeout(function() { URL.revokeObjectURL(url); }, 60000);
});

EM_JS(void, jsShareLink, (const char* text), {
  const link = UTF8ToString(text);
  const box = document.getElementById("link");
  const field = document.getElementById("link-text");
  const note = document.getElementById("link-note");
  if (!box || !field || !note) return;
  field.value = link;
  box.hidden = false;
  const done = function(copied) {
    note.textContent = copied ? "Link copied to the clipboard:" : "Copy this link (the browser did not allow the clipboard):";
    box.dataset.copied = copied ? "1" : "0";
    if (!copied) field.select();
  };
  box.dataset.copied = "";
  note.textContent = "Copying the link…";
  if (navigator.clipboard && navigator.clipboard.writeText)
    navigator.clipboard.writeText(link).then(function() { done(true); }, function() { done(false); });
  else
    done(false);
});

/* Emscripten's GLFW asks the canvas for its context with attributes of its own: this adds
   preserveDrawingBuffer to them, so that a frame can redraw only what changed. */
EM_JS(void, jsKeepCanvasPixels, (), {
  const canvas = Module["canvas"];
  if (!canvas || canvas.eggshadeKeepsPixels) return;
  const getContext = canvas.getContext.bind(canvas);
  canvas.getContext = function (type, attributes) {
    return getContext(type, Object.assign({}, attributes, {preserveDrawingBuffer: true}));
  };
  canvas.eggshadeKeepsPixels = true;
});

EM_JS(int, jsCanvasKeepsPixels, (), {
  const gl = Module["ctx"];
  const attributes = gl && gl.getContextAttributes();
  return attributes && attributes.preserveDrawingBuffer ? 1 : 0;
});

EM_JS(char*, jsUnmaskedRenderer, (), {
  const gl = Module["ctx"];
  const info = gl && gl.getExtension("WEBGL_debug_renderer_info");
  const text = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL) || "") : "";
  const size = lengthBytesUTF8(text) + 1;
  const out = _malloc(size);
  stringToUTF8(text, out, size);
  return out;
});

EM_JS(void, jsWatchContextLoss, (), {
  Module["canvas"].addEventListener("webglcontextlost", function(event) { event.preventDefault(); }, false);
});

EM_JS(int, jsContextLost, (), { return Module["ctx"] && Module["ctx"].isContextLost() ? 1 : 0; });

EM_JS(void, jsForgetGlObjects, (), {
  ["buffers", "programs", "framebuffers", "renderbuffers", "textures", "shaders", "vaos", "queries", "samplers",
   "transformFeedbacks", "syncs", "timerQueriesEXT"].forEach(function(name) {
    const table = GL[name];
    if (table) for (let i = 0; i < table.length; ++i) table[i] = null;
  });
});

/* navigator.languages one a line (or navigator.language where a browser has no list). */
EM_JS(char*, jsLanguages, (), {
  const text = (navigator.languages && navigator.languages.length ? navigator.languages : [navigator.language || ""]).join("\n");
  const size = lengthBytesUTF8(text) + 1;
  const out = _malloc(size);
  stringToUTF8(text, out, size);
  return out;
});
// clang-format on

std::string takeString(char* text) {
  const std::string out = text ? text : "";
  std::free(text);
  return out;
}

std::deque<std::string>& givenFiles() {
  static std::deque<std::string> files;
  return files;
}

std::string baseName(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

bool endsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

std::string locationSearch() { return takeString(jsLocationPart(0)); }
void keepCanvasPixels() { jsKeepCanvasPixels(); }
bool canvasKeepsPixels() { return jsCanvasKeepsPixels() != 0; }
void watchContextLoss() { jsWatchContextLoss(); }
bool contextLost() { return jsContextLost() != 0; }
void forgetGlObjects() { jsForgetGlObjects(); }
std::string unmaskedRenderer() { return takeString(jsUnmaskedRenderer()); }
std::string locationHash() { return takeString(jsLocationPart(1)); }
std::string pageAddress() { return takeString(jsLocationPart(2)); }

std::vector<std::string> languages() {
  std::vector<std::string> tags;
  std::istringstream lines(takeString(jsLanguages()));
  for (std::string tag; std::getline(lines, tag);)
    if (!tag.empty()) tags.push_back(tag);
  return tags;
}

void setTitle(const std::string& title) { emscripten_set_window_title(title.c_str()); }
void showStatus(const std::string& text, bool isError) { jsShowStatus(text.c_str(), isError ? 1 : 0); }

PixelSize windowPixelSize() {
  double cssWidth = 0, cssHeight = 0;
  // The canvas's container fills the window (see the page's style sheet).
  emscripten_get_element_css_size("#stage", &cssWidth, &cssHeight);
  const double ratio = emscripten_get_device_pixel_ratio();
  return {std::max(1, static_cast<int>(std::lround(cssWidth * ratio))),
          std::max(1, static_cast<int>(std::lround(cssHeight * ratio)))};
}

void resizeCanvas(int width, int height) {
  // Emscripten's GLFW has one window, the canvas's; it is the current context's.
  if (GLFWwindow* window = glfwGetCurrentContext()) glfwSetWindowSize(window, width, height);
  // After the drawing buffer: Emscripten's GLFW clears the CSS size when it sets it.
  const double ratio = emscripten_get_device_pixel_ratio();
  emscripten_set_element_css_size("#canvas", width / ratio, height / ratio);
}

void onWindowResize(std::function<void()> callback) {
  static std::function<void()> current;  // the browser calls back long after this returns
  current = std::move(callback);
  emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, false,
                                 [](int, const EmscriptenUiEvent*, void*) -> EM_BOOL {
                                   if (current) current();
                                   return false;
                                 });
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

void acceptUserFiles() { jsAcceptUserFiles(); }
void chooseFile() { jsChooseFile(); }

std::optional<std::string> takeOpenedFile() {
  if (givenFiles().empty()) return std::nullopt;
  std::string name = std::move(givenFiles().front());
  givenFiles().pop_front();
  return name;
}

void download(const std::string& path) {
  const char* type = endsWith(path, ".png")    ? "image/png"
                     : endsWith(path, ".json") ? "application/json"
                                               : "application/octet-stream";
  jsDownload(path.c_str(), baseName(path).c_str(), type);
  std::remove(path.c_str());  // the download has its own copy
}

void shareLink(const std::string& link) { jsShareLink(link.c_str()); }

void offerDefaults(const std::string& address) { jsOfferDefaults(address.c_str()); }

void acceptTouch() { jsAcceptTouch(); }

void showShareButton(const std::string& label) { jsShowCanvasButton("share", label.c_str()); }

void showPanelButton(const std::string& label) { jsShowCanvasButton("panel-button", label.c_str()); }

void warnOnConsole(const std::string& text) { jsWarnOnConsole(text.c_str()); }

void replaceAddress(const std::string& address) { jsReplaceAddress(address.c_str()); }

void askBeforeLeaving(bool ask) { jsAskBeforeLeaving(ask ? 1 : 0); }

}  // namespace eggshade::browser

namespace eggshade {

// The browser's user files are downloads (platform/user_files.hpp).
std::string handOverUserFile(const std::string& path) {
  browser::download(path);
  return browser::baseName(path) + " (your downloads)";
}

}  // namespace eggshade

// Called by the page's JavaScript (jsAcceptUserFiles) once a file the user gave is written.
extern "C" EMSCRIPTEN_KEEPALIVE void eggshade_file_given(const char* name) {
  eggshade::browser::givenFiles().emplace_back(name);
}
