// The browser platform (Emscripten only), beside platform/glfw_window (whose Emscripten build is
// the page's canvas): the page itself — its address, title and status line, the canvas's size in
// device pixels, the frame loop the browser drives (requestAnimationFrame instead of a `while`
// loop), and the user's files: chosen or dropped on the page, and downloads.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace eggshade::browser {

// location.search ("?…" or ""), location.hash ("#…" or ""), and the page's address without them.
std::string locationSearch();
std::string locationHash();
std::string pageAddress();
// The browser's languages, the user's first (navigator.languages: "pl-PL", "en-US", ...).
std::vector<std::string> languages();
// document.title.
void setTitle(const std::string& title);
// The page's status line under the canvas: empty hides it; an error is shown as one.
void showStatus(const std::string& text, bool isError);

// Under an error in the status line: a link to `address` (the page with no options), "open with
// the defaults" (in English, as the error line is: docs/command-line.md's one-line errors).
void offerDefaults(const std::string& address);
// One warning on the browser's console (console.warn).
void warnOnConsole(const std::string& text);
// The address bar shows `address` from now on, without a new history entry or a reload
// (history.replaceState): a reload opens what the address says.
void replaceAddress(const std::string& address);
// Whether leaving the page (closing, reloading, following a link) asks first (beforeunload).
void askBeforeLeaving(bool ask);

// The size the canvas would have filling the browser window, in device pixels.
struct PixelSize {
  int width = 0, height = 0;
};
PixelSize windowPixelSize();
// Sets the canvas's drawing buffer (the GLFW window's size, which GLFW reports as a resize) to
// `width`×`height` pixels and its CSS size to that divided by devicePixelRatio, so that one
// canvas pixel is one device pixel.
void resizeCanvas(int width, int height);
// Calls `callback` when the browser window's size changes.
void onWindowResize(std::function<void()> callback);

// Calls `frame` once per display frame from now on; never returns to the caller's loop (the
// browser owns it). `frame` returns false to stop.
void runFrameLoop(std::function<bool()> frame);

// --- the user's files (the page's own files are in memory, in the working directory) -------------
// Installs the handlers of the page's file input and of files dropped on the page: a file the
// user gives is written to the working directory under its own name (its base name), and then
// reported by takeOpenedFile().
void acceptUserFiles();
// Touch on the canvas as the viewer's mouse (Emscripten's GLFW ignores touch): one finger is the
// left button (a tap clicks, a drag orbits or drags a light); two fingers pinching are the wheel
// (the camera's distance), two fingers sliding together the right button (the selected light
// moves). The browser's own panning and zooming of the page are kept off it.
void acceptTouch();
// Opens the browser's file chooser for a scene file (needs a recent click or key press).
void chooseFile();
// The name of the next file the user gave, in the working directory; empty when none is waiting.
std::optional<std::string> takeOpenedFile();
// Offers the file at `path` as a download named after its base name, then removes it.
void download(const std::string& path);
// Shows the button over the canvas's corner that copies a link (it calls eggshade_copy_link),
// reachable whatever the panel shows, labelled `label`.
void showShareButton(const std::string& label);
// Shows the button beside it that does what H does to the panel (it calls eggshade_toggle_panel):
// a touch screen has no H, and a hidden panel has nothing on the canvas to bring it back.
void showPanelButton(const std::string& label);
// Puts `link` on the clipboard (where the browser allows it) and shows it under the canvas,
// selectable, saying whether the copy worked, in `words` (the interface's language).
struct LinkBoxWords {
  std::string copying, copied, notCopied, close;
};
void shareLink(const std::string& link, const LinkBoxWords& words);
// The canvas's buttons stand above a phone's panel sheet (the canvas's bottom half) while it is
// open, and in the canvas's bottom right corner otherwise.
void liftCanvasButtons(bool aboveSheet);

// The canvas's WebGL context is to keep its drawing buffer between frames (preserveDrawingBuffer):
// called before the context is made; canvasKeepsPixels() then says whether the browser agreed.
void keepCanvasPixels();
bool canvasKeepsPixels();
// A lost WebGL context (the GPU process reset, the tab's context reclaimed) is to be restored
// by the browser: watchContextLoss() asks for that (webglcontextlost's default prevented), and
// contextLost() says whether the canvas's context is lost now, or was lost since the last call
// (a loss and its restoration between two of the page's frames: the objects are gone all the
// same, and the page has to make them again). Once it is back, every GL object
// made before is gone: forgetGlObjects() drops Emscripten's names for them, so that deleting
// them (the old renderer's destructors) does nothing, before everything is made again.
void watchContextLoss();
bool contextLost();
void forgetGlObjects();
// The GPU the browser draws with (WEBGL_debug_renderer_info's unmasked renderer: a WebGL
// context's own GL_RENDERER says only "WebKit WebGL"); "" where the browser does not say.
std::string unmaskedRenderer();

}  // namespace eggshade::browser
