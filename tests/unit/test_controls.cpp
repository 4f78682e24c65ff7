// The controls table (src/app/state/controls.hpp) drives the keys, the menus, --help and the docs: every
// keyboard command is in a menu, the keys find their commands, and docs/viewer.md's table is the table.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

#include "../support/key_events.hpp"
#include "app/state/controls.hpp"

namespace eggshade {
namespace {

TEST(Controls, EveryKeyboardCommandIsInAMenuWithItsShortcut) {
  std::set<Action> seen;
  for (const Control& c : kControls) {
    SCOPED_TRACE(c.action);
    const bool keyed = c.keys[0].key != Key::Other;
    if (c.command == Action::None) {
      EXPECT_FALSE(keyed);
      EXPECT_NE(c.gesture, nullptr);
      continue;
    }
    EXPECT_TRUE(seen.insert(c.command).second) << "a command listed twice";
    EXPECT_NE(c.menu, Menu::None);
    EXPECT_NE(c.label, nullptr);
    EXPECT_EQ(c.gesture, nullptr) << "a command's keys say themselves";
    EXPECT_EQ(keyed, !inputText(c).empty()) << "a keyed command shows its keys; one without keys shows none";
  }
}

TEST(Controls, KeysFindTheirCommands) {
  const auto command = [](const KeyEvent& e) {
    const std::optional<KeyAction> k = actionForKey(e);
    return k ? k->command : Action::None;
  };
  EXPECT_EQ(command(character('g')), Action::Gouraud);
  EXPECT_EQ(command(character('t')), Action::NextTerms);
  EXPECT_EQ(command(character('r')), Action::ResetCamera);
  EXPECT_EQ(command(character('r', false, true)), Action::ResetLights);
  EXPECT_EQ(command(character('s', true)), Action::Save);
  EXPECT_EQ(command(character('s', true, true)), Action::SaveAs);
  EXPECT_EQ(command(character('z', true, true)), Action::Redo);
  EXPECT_EQ(command(character('y', true)), Action::Redo);
  EXPECT_EQ(command(character('q', true)), Action::Quit);
  EXPECT_EQ(command(character('q')), Action::None);  // Q alone does not quit
  EXPECT_EQ(command(character('+', true)), Action::Bigger);
  KeyEvent f12;
  f12.key = Key::F12;
  EXPECT_EQ(command(f12), Action::Screenshot);
  KeyEvent escape;
  escape.key = Key::Escape;
  EXPECT_EQ(command(escape), Action::None);  // Esc closes popups (the loop's), never quits
  const std::optional<KeyAction> solo = actionForKey(character('3', false, true));
  ASSERT_TRUE(solo);
  EXPECT_EQ(solo->command, Action::SoloLight);
  EXPECT_EQ(solo->light, 2);
  EXPECT_FALSE(actionForKey(character('9')));
  // Held down: undo goes on stepping, a toggle does not flicker.
  KeyEvent held = character('z', true);
  held.repeat = true;
  EXPECT_TRUE(actionForKey(held));
  held = character('w');
  held.repeat = true;
  EXPECT_FALSE(actionForKey(held));
}

TEST(Controls, TheShownKeysAreMadeFromTheChords) {
  EXPECT_EQ(keysOf(Action::Redo), "Ctrl+Shift+Z, Ctrl+Y");
  EXPECT_EQ(keysOf(Action::Screenshot), "F12");
  EXPECT_EQ(keysOf(Action::ResetLights), "Shift+R");
  EXPECT_EQ(keysOf(Action::Bigger), "Ctrl+=");  // Ctrl++ works too, not shown
  EXPECT_EQ(keysOf(Action::SelectLight), "1-" + std::to_string(kMaxLights));
  EXPECT_EQ(keysOf(Action::SoloLight), "Shift+1-" + std::to_string(kMaxLights));
  EXPECT_EQ(keysOf(Action::ResetAll), "");  // a menu's item only
  EXPECT_EQ(keyText(controlOf(Action::SoloLight).keys[0], 3), "Shift+3");
  EXPECT_EQ(inputText(kControls[0]), "left drag");
  EXPECT_EQ(withShortcut("wireframe", Action::Wireframe), "wireframe (W)");
  // The unsaved-changes dialog's buttons say the keys it answers.
  EXPECT_EQ(withKey("Save", kDialogKeys.save), "Save (S)");
  EXPECT_EQ(withKey("Open without saving", kDialogKeys.discard), "Open without saving (D)");
  EXPECT_EQ(withKey("Cancel", kDialogKeys.cancel), "Cancel (Esc)");
  EXPECT_TRUE(pressed(kDialogKeys.save, character('s')));
  EXPECT_FALSE(pressed(kDialogKeys.save, character('s', true)));  // Ctrl+S is Save, not the dialog's S
  // Every light has its key, and no key past the last light.
  for (int light = 0; light < kMaxLights; ++light) {
    const std::optional<KeyAction> k = actionForKey(character(char('1' + light)));
    ASSERT_TRUE(k) << light;
    EXPECT_EQ(k->command, Action::SelectLight);
    EXPECT_EQ(k->light, light);
  }
  if (kMaxLights < 9) {
    EXPECT_FALSE(actionForKey(character(char('1' + kMaxLights))));
  }
}

TEST(Controls, HelpFitsEightyColumns) {
  std::istringstream text(controlsText(80));
  int lines = 0;
  for (std::string line; std::getline(text, line); ++lines) {
    std::size_t columns = 0;
    for (char c : line) columns += (c & 0xC0) != 0x80;
    EXPECT_LE(columns, 80u) << line;
  }
  EXPECT_GE(lines, int(std::size(kControls)) - 8);
}

TEST(Controls, TheKeyTableOfTheDocsIsTheTable) {
  std::ifstream in(EGGSHADE_KEYS_PAGE);
  ASSERT_TRUE(in) << EGGSHADE_KEYS_PAGE;
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string table = controlsMarkdown();
  EXPECT_NE(page.find(table), std::string::npos)
      << EGGSHADE_KEYS_PAGE << "'s key table differs from src/app/state/controls.hpp; it should read:\n"
      << table;
}

}  // namespace
}  // namespace eggshade
