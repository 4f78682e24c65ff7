// The page's fullscreen (Emscripten only, docs/browser.md): presentation mode's window in a
// browser is the whole page in the browser's Fullscreen API, asked for on the user's key press.
#pragma once

#include <string>

namespace eggshade::browser {

// Asks the browser to show the page fullscreen (document.documentElement.requestFullscreen). The
// browser grants it only shortly after a key press or click, which is when the viewer asks (F11,
// the menu item); refused, the page stays as it is and the console says why.
void requestFullscreen();
void exitFullscreen();
bool isFullscreen();  // document.fullscreenElement is set

// The screen's size in device pixels (screen.width and .height times devicePixelRatio).
struct ScreenSize {
  int width = 0, height = 0;
};
ScreenSize screenPixelSize();

// Keeps the browser from acting on presentation mode's keys itself: F11 (its own fullscreen,
// which would toggle as well), and PgDn, PgUp, Home, End (scrolling) outside the page's text
// fields. The viewer still gets them. Not Space: stopping its keydown would stop the character
// that Dear ImGui's text fields type (Emscripten's GLFW reads it from the keypress).
void guardPresentationKeys();

// Keeps the browser from acting on the viewer's shortcuts `chords` itself (its Save page, Open
// file, zoom, developer tools) outside the page's text fields; the viewer still gets them.
// `chords`: space-separated, each "ctrl+" (Ctrl held), "shift+" (for a letter, Shift held) and
// KeyboardEvent.key in lower case: "ctrl+s ctrl+shift+s ctrl+= f12".
void guardShortcutKeys(const std::string& chords);

}  // namespace eggshade::browser
