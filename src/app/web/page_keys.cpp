// The page's shortcut chords from the controls table (app/web/page_keys.hpp).
#include "app/web/page_keys.hpp"

#include <cctype>

#include "app/state/controls.hpp"

namespace eggshade {

std::string pageShortcutChords() {
  std::string chords;
  const auto add = [&chords](const std::string& chord) {
    if (chords.find(chord + ' ') != std::string::npos) return;
    chords += chord + ' ';
  };
  for (const Control& c : kControls) {
    if (c.command == Action::Quit) continue;
    for (const KeyChord& k : c.keys) {
      if (k.key == Key::F12) add("f12");
      if (k.key != Key::Character || !k.ctrl) continue;
      // A letter's Shift is part of its chord; a sign's depends on the layout (Ctrl++ is
      // Ctrl+Shift+= on a US keyboard), so it is left out.
      const bool letter = std::isalpha(static_cast<unsigned char>(k.character)) != 0;
      add(std::string("ctrl+") + (k.shift && letter ? "shift+" : "") + k.character);
    }
  }
  return chords;
}

}  // namespace eggshade
