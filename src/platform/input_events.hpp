// Window input as plain data (no GLFW types), so the viewer's state logic can be tested without a window.
#pragma once

#include <string>
#include <variant>
#include <vector>

namespace eggshade {

enum class MouseButton { Left, Right, Middle };

// Keys the viewer's shortcuts use; printable keys arrive as `Character` with the character the
// keyboard layout gives (so G is G on an AZERTY keyboard too), lower case; '=' and '-' (and the
// keypad's '+' and '-') arrive as characters too, for Ctrl+= / Ctrl+-. The named keys besides are
// those of presentation mode (F11, and what a presentation clicker sends: PgDn, PgUp...).
enum class Key { Character, Escape, F12, F11, PageDown, PageUp, Home, End, Space, Backspace, Other };

struct Modifiers {
  bool ctrl = false, shift = false, alt = false;
};

// Positions are window coordinates (screen points, origin at the top-left), not framebuffer
// pixels: on a HiDPI screen the two differ and the mouse speaks window coordinates.
struct MouseButtonEvent {
  MouseButton button = MouseButton::Left;
  bool pressed = true;
  double x = 0, y = 0;
  Modifiers mods;
};
struct CursorEvent {
  double x = 0, y = 0;
};
struct ScrollEvent {
  double dx = 0, dy = 0;  // dy > 0: wheel turned away from the user
  Modifiers mods;
};
struct KeyEvent {
  Key key = Key::Other;
  char character = 0;  // for Key::Character: 'a'…'z', '0'…'9', '=', '-', '+'
  bool repeat = false;
  Modifiers mods;
};
// The framebuffer or the window changed size (the loop re-reads both sizes).
struct ResizeEvent {};
// The window manager asked us to close (the close button).
struct CloseEvent {};
// The window's contents were damaged (uncovered, say) and must be drawn again.
struct RefreshEvent {};
// Files dropped onto the window, in the order the system gives them: the drop's own text/uri-list
// lines where the platform can read them (X11), else the paths GLFW decoded (app/state/dropped_files.hpp
// decides what may be opened).
struct DropEvent {
  std::vector<std::string> paths;
  std::vector<std::string> uris;  // empty when the platform gave decoded paths only
};
// The window gained or lost the keyboard focus.
struct FocusEvent {
  bool focused = true;
};

using InputEvent = std::variant<MouseButtonEvent, CursorEvent, ScrollEvent, KeyEvent, ResizeEvent, CloseEvent,
                                RefreshEvent, FocusEvent, DropEvent>;

}  // namespace eggshade
