// The viewer's controls as one table: every keyboard command with its shortcut, the mouse's
// gestures, and where each command sits in the menus. The key handler (ViewerState::onKey), the
// menus (panel_menu.cpp), the panel's "(W)" hints and Controls section and --help come from this
// list. The key table of docs/viewer.md is written by hand: tests/unit/test_controls.cpp fails
// when it differs from controlsMarkdown().
#pragma once

#include <optional>
#include <string>

#include "platform/input_events.hpp"

namespace eggshade {

// What a key or a menu item does (ViewerState::run does it).
enum class Action {
  None,  // a mouse gesture, or Esc (which the loop gives to the innermost popup first)
  Open,
  OpenRecent,
  Save,
  SaveAs,
  Screenshot,
  Quit,
  Undo,
  Redo,
  ResetCamera,
  ResetLights,
  ResetAll,
  Panel,
  Gouraud,
  Phong,
  Flat,
  NextTerms,
  SideBySide,
  Difference,
  Wireframe,
  Normals,
  LightMarkers,
  NormalsView,
  AnimateLights,
  SelectLight,  // 1-8: the light is the key's digit
  SoloLight,    // Shift+1-8
  FocusPath,
  Bigger,
  Smaller,
  NormalSize,
  ExpandAll,
  CollapseAll,
};

enum class Menu { None, File, Edit, View };

// A key that runs a command: a character (the layout's, lower case) or a named key, with the
// modifiers it needs; Shift must match (R and Shift+R differ). '1' with `digits`: 1 to 8.
struct KeyChord {
  Key key = Key::Other;
  char character = 0;
  bool ctrl = false, shift = false;
  bool digits = false;
};

struct Control {
  const char* input;   // "Ctrl+Shift+Z, Ctrl+Y", "left drag": as the menus, --help and docs/viewer.md show it
  const char* action;  // "redo", English (tr() in the panel)
  Action command = Action::None;
  Menu menu = Menu::None;
  const char* label = nullptr;  // the menu item, English; nullptr: in no menu
  KeyChord keys[2] = {};        // Key::Other: none
  bool repeats = false;         // held down, it goes on (undo steps)
};

inline constexpr Control kControls[] = {
    {"left drag", "orbit the camera (on a light's marker: move that light)"},
    {"scroll", "zoom (camera distance)"},
    {"right drag", "move the selected light over its sphere"},
    {"Ctrl+scroll", "the selected light's distance"},
    {"Ctrl+click", "the lighting probe at that point"},
    {"drop a file", "open that scene file (dropped on the window)"},
    {"Ctrl+O",
     "open a scene file (the file browser)",
     Action::Open,
     Menu::File,
     "Open...",
     {{Key::Character, 'o', true}}},
    {nullptr, "a recent file", Action::OpenRecent, Menu::File, "Open Recent"},
    {"O",
     "Open: the Scene section's path field, focused",
     Action::FocusPath,
     Menu::File,
     "Open a path...",
     {{Key::Character, 'o'}}},
    {"Ctrl+S",
     "save (Save As when the scene has no file; in a lesson, a copy of its scene)",
     Action::Save,
     Menu::File,
     "Save",
     {{Key::Character, 's', true}}},
    {"Ctrl+Shift+S",
     "save as",
     Action::SaveAs,
     Menu::File,
     "Save As...",
     {{Key::Character, 's', true, true}}},
    {"F12",
     "screenshot (eggshade-DATE-TIME.png in the working directory)",
     Action::Screenshot,
     Menu::File,
     "Screenshot",
     {{Key::F12}}},
    {"Ctrl+Q",
     "quit (asking first about unsaved changes)",
     Action::Quit,
     Menu::File,
     "Quit",
     {{Key::Character, 'q', true}}},
    {"Esc", "close the innermost popup, menu, text edit, dialog or toast; never quits"},
    {"Ctrl+Z", "undo", Action::Undo, Menu::Edit, "Undo", {{Key::Character, 'z', true}}, true},
    {"Ctrl+Shift+Z, Ctrl+Y",
     "redo",
     Action::Redo,
     Menu::Edit,
     "Redo",
     {{Key::Character, 'z', true, true}, {Key::Character, 'y', true}},
     true},
    {"R", "reset the camera", Action::ResetCamera, Menu::Edit, "Reset camera", {{Key::Character, 'r'}}},
    {"Shift+R",
     "reset the lights",
     Action::ResetLights,
     Menu::Edit,
     "Reset lights",
     {{Key::Character, 'r', false, true}}},
    {nullptr, "the built-in default scene and view", Action::ResetAll, Menu::Edit, "Reset all to defaults"},
    {"G",
     "Gouraud shading (comparing: the side under the pointer)",
     Action::Gouraud,
     Menu::View,
     "Gouraud",
     {{Key::Character, 'g'}}},
    {"P",
     "Phong shading (comparing: the side under the pointer)",
     Action::Phong,
     Menu::View,
     "Phong",
     {{Key::Character, 'p'}}},
    {"F",
     "Flat shading (comparing: the side under the pointer)",
     Action::Flat,
     Menu::View,
     "Flat",
     {{Key::Character, 'f'}}},
    {"T",
     "terms: all -> ambient -> diffuse -> specular",
     Action::NextTerms,
     Menu::View,
     "Next terms",
     {{Key::Character, 't'}}},
    {"C",
     "side by side: two eggs, two shadings (again: one egg)",
     Action::SideBySide,
     Menu::View,
     "Side by side",
     {{Key::Character, 'c'}}},
    {"D",
     "difference: |left - right| as a heat map (again: back)",
     Action::Difference,
     Menu::View,
     "Difference",
     {{Key::Character, 'd'}}},
    {"W", "wireframe overlay", Action::Wireframe, Menu::View, "Wireframe", {{Key::Character, 'w'}}},
    {"N", "normals", Action::Normals, Menu::View, "Normals", {{Key::Character, 'n'}}},
    {"L", "light markers", Action::LightMarkers, Menu::View, "Light markers", {{Key::Character, 'l'}}},
    {"V",
     "normals as colours (RGB = N*0.5+0.5)",
     Action::NormalsView,
     Menu::View,
     "Normals as colours",
     {{Key::Character, 'v'}}},
    {nullptr, "the lights orbit the egg", Action::AnimateLights, Menu::View, "Animate lights"},
    {"1-8",
     "select a light",
     Action::SelectLight,
     Menu::View,
     "Select light",
     {{Key::Character, '1', false, false, true}}},
    {"Shift+1-8",
     "solo a light (again: all lights)",
     Action::SoloLight,
     Menu::View,
     "Solo light",
     {{Key::Character, '1', false, true, true}}},
    {"H",
     "hide the panel (open it when folded)",
     Action::Panel,
     Menu::View,
     "Panel",
     {{Key::Character, 'h'}}},
    {"Ctrl+=",
     "UI scale bigger",
     Action::Bigger,
     Menu::View,
     "Bigger",
     {{Key::Character, '=', true}, {Key::Character, '+', true}}},
    {"Ctrl+-", "UI scale smaller", Action::Smaller, Menu::View, "Smaller", {{Key::Character, '-', true}}},
    {"Ctrl+0",
     "UI scale 100 %",
     Action::NormalSize,
     Menu::View,
     "Normal size",
     {{Key::Character, '0', true}}},
    {nullptr, "open every section of the panel", Action::ExpandAll, Menu::View, "Expand all sections"},
    {nullptr, "close every section of the panel", Action::CollapseAll, Menu::View, "Collapse all sections"},
};

// The command a key press runs, and for SelectLight / SoloLight the light (0-7); nullopt for none.
struct KeyAction {
  Action command;
  int light = -1;
};
std::optional<KeyAction> actionForKey(const KeyEvent& e);
// The row of `action` (every action has one).
const Control& controlOf(Action action);
// "wireframe (W)": a panel label with its shortcut, the label in the interface's language.
std::string withShortcut(const char* label, Action action);

// The table as text for --help: "  INPUT  ACTION" a line, the actions wrapped to `width` columns.
std::string controlsText(int width);
// The table as docs/viewer.md's Markdown: "| input | action | input | action |", two entries a row.
std::string controlsMarkdown();

}  // namespace eggshade
