// Key events as the platform layer hands them to the viewer, for the unit tests of the key
// handler and the controls table.
#pragma once

#include "platform/input_events.hpp"

namespace eggshade {

// A character key (its layout's letter or digit) with Ctrl and Shift as given.
inline KeyEvent character(char c, bool ctrl = false, bool shift = false) {
  KeyEvent e;
  e.key = Key::Character;
  e.character = c;
  e.mods.ctrl = ctrl;
  e.mods.shift = shift;
  return e;
}

}  // namespace eggshade
