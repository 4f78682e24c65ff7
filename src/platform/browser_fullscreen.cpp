// The Fullscreen API and the key guard of platform/browser_fullscreen.hpp, as small JavaScript
// functions. No `//` comments inside EM_JS: its code is one line.
#include "platform/browser_fullscreen.hpp"

#include <emscripten.h>

namespace eggshade::browser {
namespace {

// clang-format off
EM_JS(void, jsRequestFullscreen, (), {
  const page = document.documentElement;
  if (document.fullscreenElement || !page.requestFullscreen) return;
  page.requestFullscreen().catch(function(error) {
    console.warn("eggshade: presentation mode: the browser refused fullscreen: " + error.message);
  });
});

EM_JS(void, jsExitFullscreen, (), {
  if (document.fullscreenElement && document.exitFullscreen) document.exitFullscreen().catch(function() {});
});

EM_JS(int, jsIsFullscreen, (), { return document.fullscreenElement ? 1 : 0; });

EM_JS(int, jsScreenSize, (int height), {
  const ratio = window.devicePixelRatio || 1;
  return Math.round((height ? screen.height : screen.width) * ratio);
});

EM_JS(void, jsGuardPresentationKeys, (), {
  const keys = ["F11", "PageDown", "PageUp", "Home", "End"];
  window.addEventListener("keydown", function(event) {
    if (keys.indexOf(event.key) < 0) return;
    const target = event.target;
    const typing = target && (target.tagName == "INPUT" || target.tagName == "TEXTAREA");
    if (event.key == "F11" || !typing) event.preventDefault();
  }, true);
});

EM_JS(void, jsGuardShortcutKeys, (const char* chords), {
  const guarded = UTF8ToString(chords).split(" ");
  window.addEventListener("keydown", function(event) {
    const target = event.target;
    if (target && (target.tagName == "INPUT" || target.tagName == "TEXTAREA")) return;
    const key = event.key.toLowerCase();
    const letter = key.length == 1 && key >= "a" && key <= "z";
    const chord = (event.ctrlKey ? "ctrl+" : "") + (event.shiftKey && letter ? "shift+" : "") + key;
    if (guarded.indexOf(chord) >= 0) event.preventDefault();
  }, true);
});
// clang-format on

}  // namespace

void requestFullscreen() { jsRequestFullscreen(); }
void exitFullscreen() { jsExitFullscreen(); }
bool isFullscreen() { return jsIsFullscreen() != 0; }
ScreenSize screenPixelSize() { return {jsScreenSize(0), jsScreenSize(1)}; }
void guardPresentationKeys() { jsGuardPresentationKeys(); }
void guardShortcutKeys(const std::string& chords) { jsGuardShortcutKeys(chords.c_str()); }

}  // namespace eggshade::browser
