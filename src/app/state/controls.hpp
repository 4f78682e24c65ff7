// The viewer's controls as one table, the keymap: every keyboard command with its keys, the
// mouse's gestures, and where each command sits in the menus. The key handler (actionForKey), the
// menus' items and shortcuts (panel_menu.cpp), the panel's "(W)" labels and key hints and its
// Controls section, --help and the key table of docs/viewer.md (tested against it) all come from this
// list: a key's text is made from its chord (inputText), never written beside it.
#pragma once

#include <optional>
#include <string>

#include "core/scene.hpp"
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
  ExportAnimation,  // File > Export animation...: its dialog (the panel opens it)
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
  Analytic,
  NextTerms,
  SideBySide,
  Difference,
  Wireframe,
  Normals,
  LightMarkers,
  NormalsView,
  AnimateLights,
  SelectLight,  // 1 to kMaxLights: the light is the key's digit
  SoloLight,    // Shift and the digit
  FocusPath,
  Bigger,
  Smaller,
  NormalSize,
  ExpandAll,
  CollapseAll,
  Presentation,  // F11: presentation mode (docs/viewer.md "Presentation mode")
  NextStep,      // the lessons' steps, all lessons one after the other
  PreviousStep,
  FirstStep,
  LastStep,
};

enum class Menu { None, File, Edit, View };

// A key that runs a command: a character (the layout's, lower case) or a named key, with the
// modifiers it needs; Shift must match (R and Shift+R differ). '1' with `digits`: 1 to kMaxLights.
// `alias`: a second key for the same command that is not shown (Ctrl++ beside Ctrl+=).
// `presenting`: the key works in presentation mode only (Space, Backspace: elsewhere they are too
// easily pressed by accident, and Backspace is the file browser's "up").
struct KeyChord {
  Key key = Key::Other;
  char character = 0;
  bool ctrl = false, shift = false;
  bool digits = false;
  bool alias = false;
  bool presenting = false;
};
// A key of presentation mode only.
constexpr KeyChord whilePresenting(Key key) {
  KeyChord chord{key};
  chord.presenting = true;
  return chord;
}
static_assert(kMaxLights <= 9, "a light is selected by one digit key");

struct Control {
  // A mouse gesture, or a key that runs no command of the table ("left drag", "Esc"), English
  // (tr() in the panel); nullptr for a command, whose keys say themselves (inputText).
  const char* gesture;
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
    {"Shift+drag", "the intensity slice's line (on the egg)"},
    {"drop a file", "open that scene file (dropped on the window)"},
    {nullptr,
     "open a scene file (the file browser)",
     Action::Open,
     Menu::File,
     "Open...",
     {{Key::Character, 'o', true}}},
    {nullptr, "a recent file", Action::OpenRecent, Menu::File, "Open Recent"},
    {nullptr,
     "Open: the Scene section's path field, focused",
     Action::FocusPath,
     Menu::File,
     "Open a path...",
     {{Key::Character, 'o'}}},
    {nullptr,
     "save (Save As when the scene has no file; in a lesson, a copy of its scene)",
     Action::Save,
     Menu::File,
     "Save",
     {{Key::Character, 's', true}}},
    {nullptr, "save as", Action::SaveAs, Menu::File, "Save As...", {{Key::Character, 's', true, true}}},
    {nullptr,
     "screenshot (eggshade-DATE-TIME.png in the working directory)",
     Action::Screenshot,
     Menu::File,
     "Screenshot",
     {{Key::F12}}},
    {nullptr, "export an animation: a GIF or APNG of the camera orbiting, the lights sweeping or N growing",
     Action::ExportAnimation, Menu::File, "Export animation..."},
    {nullptr,
     "quit (asking first about unsaved changes)",
     Action::Quit,
     Menu::File,
     "Quit",
     {{Key::Character, 'q', true}}},
    {"Esc", "close the innermost popup, menu, text edit, dialog or toast; never quits"},
    {nullptr, "undo", Action::Undo, Menu::Edit, "Undo", {{Key::Character, 'z', true}}, true},
    {nullptr,
     "redo",
     Action::Redo,
     Menu::Edit,
     "Redo",
     {{Key::Character, 'z', true, true}, {Key::Character, 'y', true}},
     true},
    {nullptr, "reset the camera", Action::ResetCamera, Menu::Edit, "Reset camera", {{Key::Character, 'r'}}},
    {nullptr,
     "reset the lights",
     Action::ResetLights,
     Menu::Edit,
     "Reset lights",
     {{Key::Character, 'r', false, true}}},
    {nullptr, "the built-in default scene and view", Action::ResetAll, Menu::Edit, "Reset all to defaults"},
    {nullptr,
     "Gouraud shading (comparing: the side under the pointer)",
     Action::Gouraud,
     Menu::View,
     "Gouraud",
     {{Key::Character, 'g'}}},
    {nullptr,
     "Phong shading (comparing: the side under the pointer)",
     Action::Phong,
     Menu::View,
     "Phong",
     {{Key::Character, 'p'}}},
    {nullptr,
     "Flat shading (comparing: the side under the pointer)",
     Action::Flat,
     Menu::View,
     "Flat",
     {{Key::Character, 'f'}}},
    {nullptr,
     "Analytic shading, the exact normal (comparing: the side under the pointer)",
     Action::Analytic,
     Menu::View,
     "Analytic",
     {{Key::Character, 'a'}}},
    {nullptr,
     "terms: all -> ambient -> diffuse -> specular",
     Action::NextTerms,
     Menu::View,
     "Next terms",
     {{Key::Character, 't'}}},
    {nullptr,
     "side by side: two eggs, two shadings (again: one egg)",
     Action::SideBySide,
     Menu::View,
     "Side by side",
     {{Key::Character, 'c'}}},
    {nullptr,
     "difference: |left - right| as a heat map (again: back)",
     Action::Difference,
     Menu::View,
     "Difference",
     {{Key::Character, 'd'}}},
    {nullptr, "wireframe overlay", Action::Wireframe, Menu::View, "Wireframe", {{Key::Character, 'w'}}},
    {nullptr, "normals", Action::Normals, Menu::View, "Normals", {{Key::Character, 'n'}}},
    {nullptr, "light markers", Action::LightMarkers, Menu::View, "Light markers", {{Key::Character, 'l'}}},
    {nullptr,
     "normals as colours (RGB = N*0.5+0.5)",
     Action::NormalsView,
     Menu::View,
     "Normals as colours",
     {{Key::Character, 'v'}}},
    {nullptr, "the lights orbit the egg", Action::AnimateLights, Menu::View, "Animate lights"},
    {nullptr,
     "select a light",
     Action::SelectLight,
     Menu::View,
     "Select light",
     {{Key::Character, '1', false, false, true}}},
    {nullptr,
     "solo a light (again: all lights)",
     Action::SoloLight,
     Menu::View,
     "Solo light",
     {{Key::Character, '1', false, true, true}}},
    {nullptr,
     "hide the panel (open it when folded, fold it again when opened)",
     Action::Panel,
     Menu::View,
     "Panel",
     {{Key::Character, 'h'}}},
    {nullptr,
     "UI scale bigger",
     Action::Bigger,
     Menu::View,
     "Bigger",
     {{Key::Character, '=', true}, {Key::Character, '+', true, false, false, true}}},
    {nullptr, "UI scale smaller", Action::Smaller, Menu::View, "Smaller", {{Key::Character, '-', true}}},
    {nullptr, "UI scale 100 %", Action::NormalSize, Menu::View, "Normal size", {{Key::Character, '0', true}}},
    {nullptr, "open every section of the panel", Action::ExpandAll, Menu::View, "Expand all sections"},
    {nullptr, "close every section of the panel", Action::CollapseAll, Menu::View, "Collapse all sections"},
    {nullptr,
     "presentation mode: full screen, large type, the lesson step's caption (again: back)",
     Action::Presentation,
     Menu::View,
     "Presentation",
     {{Key::F11}}},
    {nullptr,
     "the next step of the lessons (Space: presenting only)",
     Action::NextStep,
     Menu::View,
     "Next step",
     {{Key::PageDown}, whilePresenting(Key::Space)}},
    {nullptr,
     "the previous step (Backspace: presenting only)",
     Action::PreviousStep,
     Menu::View,
     "Previous step",
     {{Key::PageUp}, whilePresenting(Key::Backspace)}},
    {nullptr,
     "the first step of the first lesson",
     Action::FirstStep,
     Menu::View,
     "First step",
     {{Key::Home}}},
    {nullptr, "the last step of the last lesson", Action::LastStep, Menu::View, "Last step", {{Key::End}}},
};

// The command a key press runs, and for SelectLight / SoloLight the light (0-7); nullopt for none.
struct KeyAction {
  Action command;
  int light = -1;
};
// `presenting`: in presentation mode, where the keys marked `presenting` work too.
std::optional<KeyAction> actionForKey(const KeyEvent& e, bool presenting = false);
// The row of `action` (every action has one).
const Control& controlOf(Action action);
// A chord as the menus show it: "Ctrl+Shift+Z", "F12", "W"; for a digits chord "1-8", or with
// `digit` (1 to kMaxLights) that digit's key ("Shift+3").
std::string keyText(const KeyChord& chord, int digit = 0);
// The control's input as the menus, --help, docs/viewer.md and the panel show it: its shown chords
// ("Ctrl+Shift+Z, Ctrl+Y"), or its gesture ("left drag", untranslated); empty for a command that
// has no keys (a menu's item only).
std::string inputText(const Control& control);
// The keys of `action`'s row ("1-8" for SelectLight), for the panel's hints.
std::string keysOf(Action action);
// "wireframe (W)": a panel label with its shortcut, the label in the interface's language.
std::string withShortcut(const char* label, Action action);

// The unsaved-changes dialog's own keys: while it asks it takes every key (ViewerState::onDialogKey
// answers these, and nothing else runs), and its buttons' hints are made from them (withKey).
struct DialogKeys {
  KeyChord save{Key::Character, 's'};
  KeyChord discard{Key::Character, 'd'};
  KeyChord cancel{Key::Escape};
};
inline constexpr DialogKeys kDialogKeys{};
// Whether the press `e` is `chord` (the modifiers as the chord says, Alt never).
bool pressed(const KeyChord& chord, const KeyEvent& e);
// "Save (S)": a label, in the interface's language, with its key.
std::string withKey(const char* label, const KeyChord& chord);

// The table as text for --help: "  INPUT  ACTION" a line, the actions wrapped to `width` columns.
std::string controlsText(int width);
// The table as docs/viewer.md's Markdown: "| input | action | input | action |", two entries a row.
std::string controlsMarkdown();

}  // namespace eggshade
