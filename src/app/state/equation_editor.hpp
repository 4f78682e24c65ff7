// The "Your equation" editor's state (docs/equation.md): the draft being typed, the problems of
// the last compile, and the watchdog that stops drawing an equation whose frames take too long.
// No GL: the loop compiles (gl/renderer.hpp) and reports here; the panel shows and edits it.
#pragma once

#include <string>
#include <vector>

#include "core/equation.hpp"
#include "core/scene.hpp"

namespace eggshade {

struct EquationEditor {
  // A frame drawing the user's equation that takes longer than this is the watchdog's: GL cannot
  // stop a shader that runs long, so the equation stops being drawn after such a frame.
  static constexpr double kFrameLimitSeconds = 2.0;

  std::string shipped;    // shaders/equation.glsl as embedded: where a first draft starts (the loop's)
  std::string draft;      // the editor's text
  std::string draftBase;  // the text the draft was started from (the scene's equation, or shipped)
  bool compileRequested = false;  // Ctrl+Enter or Compile: the loop compiles the draft
  // The last compile's problems, at the draft's lines (or the scene's, for one it loaded).
  std::vector<EquationProblem> problems;
  std::string checkedSource = "\x01";  // the scene's source the loop last compiled (none yet)
  bool suspended = false;              // the watchdog stopped drawing it (FrameOptions::equationSuspended)
  double suspendedAfter = 0;           // the frame's seconds that did

  // Keeps the draft on the scene's equation while it is not edited: a scene opened, an undo or a
  // lesson that changes the equation shows the new text; a draft being edited stays as typed.
  void follow(const UserEquation& equation) {
    const std::string& now = equation.empty() ? shipped : equation.source;
    if (draft == draftBase && draftBase != now) draft = draftBase = now;
  }
  bool edited() const { return draft != draftBase; }
  // The watchdog: a frame that drew the equation took `seconds`. True when it suspends it now.
  bool frameTook(double seconds) {
    if (suspended || seconds <= kFrameLimitSeconds) return false;
    suspended = true;
    suspendedAfter = seconds;
    return true;
  }
  bool operator==(const EquationEditor&) const = default;
  // A compile of the draft that succeeded: the draft is the scene's equation now.
  void compiled() {
    draftBase = draft;
    checkedSource = draft;
    problems.clear();
    suspended = false;
  }
};

}  // namespace eggshade
