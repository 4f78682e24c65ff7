// Looks keys up in the controls table and lays the table out as --help's text and docs/viewer.md's
// Markdown.
#include "app/state/controls.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <iterator>
#include <vector>

#include "app/state/messages.hpp"

namespace eggshade {
namespace {

bool matches(const KeyChord& chord, const KeyEvent& e) {
  if (chord.key == Key::Other || chord.key != e.key || e.mods.alt) return false;
  if (chord.ctrl != e.mods.ctrl || chord.shift != e.mods.shift) return false;
  if (chord.key != Key::Character) return true;
  if (chord.digits) return e.character >= '1' && e.character <= '8';
  return chord.character == e.character;
}

// Columns on a terminal: UTF-8 code points (→ and − are one each).
std::size_t displayWidth(const std::string& text) {
  return std::size_t(std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

// The rows --help and docs/viewer.md list: those with an input.
std::vector<const Control*> listed() {
  std::vector<const Control*> rows;
  for (const Control& c : kControls)
    if (c.input) rows.push_back(&c);
  return rows;
}

}  // namespace

std::optional<KeyAction> actionForKey(const KeyEvent& e) {
  for (const Control& c : kControls)
    for (const KeyChord& chord : c.keys)
      if (matches(chord, e)) {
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

std::string withShortcut(const char* label, Action action) {
  const Control& c = controlOf(action);
  return std::string(tr(label)) + (c.input ? std::string(" (") + c.input + ")" : std::string());
}

std::string controlsText(int width) {
  std::size_t inputWidth = 0;
  for (const Control* c : listed()) inputWidth = std::max(inputWidth, displayWidth(std::string(c->input)));
  const std::size_t indent = 2 + inputWidth + 2;
  const std::size_t room = width > int(indent) + 20 ? std::size_t(width) - indent : 20;
  std::string text;
  for (const Control* c : listed()) {
    std::string line =
        "  " + std::string(c->input) + std::string(inputWidth - displayWidth(c->input) + 2, ' ');
    // The action wrapped at spaces into what is left of the line, continued under itself.
    std::string rest = c->action;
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
  const auto cell = [](const char* text) {
    std::string out;
    for (const char* p = text; *p; ++p) out += *p == '|' ? std::string("\\|") : std::string(1, *p);
    return out;
  };
  const std::vector<const Control*> rows = listed();
  std::string text = "| input | action | input | action |\n|---|---|---|---|\n";
  for (std::size_t k = 0; k < rows.size(); k += 2) {
    text += "| " + cell(rows[k]->input) + " | " + cell(rows[k]->action) + " |";
    if (k + 1 < rows.size())
      text += " " + cell(rows[k + 1]->input) + " | " + cell(rows[k + 1]->action) + " |";
    text += "\n";
  }
  return text;
}

}  // namespace eggshade
