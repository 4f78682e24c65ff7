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

EM_JS(void, jsLiftCanvasButtons, (int aboveSheet), {
  const buttons = document.getElementById("canvas-buttons");
  if (!buttons) return;
  if (!aboveSheet) {
    buttons.style.bottom = "";
    return;
  }
  /* The sheet is the canvas's bottom half (the canvas may be smaller than the window). */
  const r = Module["canvas"].getBoundingClientRect();
  buttons.style.bottom = Math.round(window.innerHeight - (r.top + r.height / 2) + 8) + "px";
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

EM_JS(void, jsShareLink, (const char* text, const char* copyingText, const char* copiedText,
                         const char* notCopiedText, const char* closeText), {
  const link = UTF8ToString(text);
  const box = document.getElementById("link");
  const field = document.getElementById("link-text");
  const note = document.getElementById("link-note");
  const close = document.getElementById("link-close");
  if (!box || !field || !note) return;
  const copying = UTF8ToString(copyingText), copiedNote = UTF8ToString(copiedText);
  const notCopiedNote = UTF8ToString(notCopiedText);
  if (close) close.textContent = UTF8ToString(closeText);
  field.value = link;
  box.hidden = false;
  const done = function(copied) {
    note.textContent = copied ? copiedNote : notCopiedNote;
    box.dataset.copied = copied ? "1" : "0";
    if (!copied) field.select();
  };
  box.dataset.copied = "";
  note.textContent = copying;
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
  Module["eggshadeLosses"] = Module["eggshadeLossesSeen"] = 0;
  Module["canvas"].addEventListener("webglcontextlost", function(event) {
    event.preventDefault();
    Module["eggshadeLosses"]++;  // counted: a restoration before the next frame is still a loss
  }, false);
});

EM_JS(int, jsContextLost, (), {
  const missed = Module["eggshadeLosses"] != Module["eggshadeLossesSeen"];
  Module["eggshadeLossesSeen"] = Module["eggshadeLosses"];
  return missed || (Module["ctx"] && Module["ctx"].isContextLost()) ? 1 : 0;
});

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

void shareLink(const std::string& link, const LinkBoxWords& words) {
  jsShareLink(link.c_str(), words.copying.c_str(), words.copied.c_str(), words.notCopied.c_str(),
              words.close.c_str());
}

void liftCanvasButtons(bool aboveSheet) { jsLiftCanvasButtons(aboveSheet ? 1 : 0); }

void offerDefaults(const std::string& address) { jsOfferDefaults(address.c_str()); }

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
