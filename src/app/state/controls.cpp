// Looks keys up in the controls table and lays the table out as --help's text and docs/viewer.md's
// Markdown.
#include "app/state/controls.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "app/state/messages.hpp"

namespace eggshade {
namespace {

// Columns on a terminal: UTF-8 code points (→ and − are one each).
std::size_t displayWidth(const std::string& text) {
  return std::size_t(std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

// The rows --help and docs/viewer.md list, with their inputs: those that have one.
struct Listed {
  std::string input;
  const Control* control;
};
std::vector<Listed> listed() {
  std::vector<Listed> rows;
  for (const Control& c : kControls)
    if (std::string input = inputText(c); !input.empty()) rows.push_back({std::move(input), &c});
  return rows;
}

}  // namespace

bool pressed(const KeyChord& chord, const KeyEvent& e) {
  if (chord.key == Key::Other || chord.key != e.key || e.mods.alt) return false;
  if (chord.ctrl != e.mods.ctrl || chord.shift != e.mods.shift) return false;
  if (chord.key != Key::Character) return true;
  if (chord.digits) return e.character >= '1' && e.character < '1' + kMaxLights;
  return chord.character == e.character;
}

std::optional<KeyAction> actionForKey(const KeyEvent& e, bool presenting) {
  for (const Control& c : kControls)
    for (const KeyChord& chord : c.keys)
      if (pressed(chord, e) && (presenting || !chord.presenting)) {
        if (e.repeat && !c.repeats) return std::nullopt;  // holding a toggle key must not make it flicker
        return KeyAction{c.command, chord.digits ? e.character - '1' : -1};
      }
  return std::nullopt;
}

const Control& controlOf(Action action) {
  const auto found = std::find_if(std::begin(kControls), std::end(kControls),
                                  [&](const Control& c) { return c.command == action; });
  assert(found != std::end(kControls) && "every action has a row in kControls");
  return *found;
}

std::string keyText(const KeyChord& chord, int digit) {
  std::string text = std::string(chord.ctrl ? "Ctrl+" : "") + (chord.shift ? "Shift+" : "");
  switch (chord.key) {
    case Key::F12: return text + "F12";
    case Key::F11: return text + "F11";
    case Key::Escape: return text + "Esc";
    case Key::PageDown: return text + "PgDn";
    case Key::PageUp: return text + "PgUp";
    case Key::Home: return text + "Home";
    case Key::End: return text + "End";
    case Key::Space: return text + "Space";
    case Key::Backspace: return text + "Backspace";
    case Key::Character:
    case Key::Other: break;
  }
  if (chord.digits) return text + (digit > 0 ? std::to_string(digit) : "1-" + std::to_string(kMaxLights));
  const char c = chord.character;
  return text + (c >= 'a' && c <= 'z' ? char(c - 'a' + 'A') : c);
}

std::string inputText(const Control& control) {
  if (control.gesture) return control.gesture;
  std::string text;
  for (const KeyChord& chord : control.keys)
    if (chord.key != Key::Other && !chord.alias) text += (text.empty() ? "" : ", ") + keyText(chord);
  return text;
}

std::string keysOf(Action action) { return inputText(controlOf(action)); }

std::string withShortcut(const char* label, Action action) {
  const std::string keys = keysOf(action);
  return std::string(tr(label)) + (keys.empty() ? std::string() : " (" + keys + ")");
}

std::string withKey(const char* label, const KeyChord& chord) {
  return std::string(tr(label)) + " (" + keyText(chord) + ")";
}

std::string controlsText(int width) {
  const std::vector<Listed> rows = listed();
  std::size_t inputWidth = 0;
  for (const Listed& row : rows) inputWidth = std::max(inputWidth, displayWidth(row.input));
  const std::size_t indent = 2 + inputWidth + 2;
  const std::size_t room = width > int(indent) + 20 ? std::size_t(width) - indent : 20;
  std::string text;
  for (const Listed& row : rows) {
    std::string line = "  " + row.input + std::string(inputWidth - displayWidth(row.input) + 2, ' ');
    // The action wrapped at spaces into what is left of the line, continued under itself.
    std::string rest = row.control->action;
    while (displayWidth(rest) > room) {
      std::size_t cut = rest.rfind(' ', room);
      if (cut == std::string::npos || cut == 0) cut = rest.find(' ');
      if (cut == std::string::npos) break;
      text += line + rest.substr(0, cut) + "\n";
      rest = rest.substr(cut + 1);
      line = std::string(indent, ' ');
    }
    text += line + rest + "\n";
  }
  return text;
}

std::string controlsMarkdown() {
  // "|" inside a cell is escaped, as GitHub's tables want.
  const auto cell = [](const std::string& text) {
    std::string out;
    for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  const std::vector<Listed> rows = listed();
  std::string text = "| input | action | input | action |\n|---|---|---|---|\n";
  for (std::size_t k = 0; k < rows.size(); k += 2) {
    text += "| " + cell(rows[k].input) + " | " + cell(rows[k].control->action) + " |";
    if (k + 1 < rows.size())
      text += " " + cell(rows[k + 1].input) + " | " + cell(rows[k + 1].control->action) + " |";
    text += "\n";
  }
  return text;
}

}  // namespace eggshade
