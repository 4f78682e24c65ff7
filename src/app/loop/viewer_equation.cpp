// The viewer's side of the user's equation (docs/equation.md): compiling the panel's draft and a
// scene's equation as they come, and the watchdog of the frames that draw it.
#include <cstdio>

#include "app/loop/viewer_loop.hpp"
#include "app/state/messages.hpp"
#include "core/lighting.hpp"
#include "gl/renderer.hpp"

namespace eggshade {

void Viewer::serviceEquation() {
  EquationEditor& editor = state_.equation;
  if (editor.shipped.empty()) editor.shipped = ShaderLibrary().text("equation.glsl");
  editor.follow(state_.scene.equation);
  // Compiled for the variant the scene draws with now; another (a light added, the specular
  // model switched) is compiled when first drawn.
  const LightingInputs lighting =
      lightingInputs(state_.scene, state_.view.comparison.terms, state_.view.solo);
  if (editor.compileRequested) {
    editor.compileRequested = false;
    editor.problems = renderer_->compileEquation(editor.draft, lighting);
    if (!editor.problems.empty()) return;  // the last good equation keeps drawing
    state_.scene.equation = withSource(state_.scene.equation, editor.draft);
    editor.compiled();
    state_.nameChange(tr("your equation"));
    state_.toasts.post(tr("Your equation compiled: it draws the single view and the side custom."));
    return;
  }
  // A scene's own equation that came another way (a file opened, an undo, --equation): its
  // problems show in the editor; the renderer draws the shipped one in its place meanwhile.
  const std::string& source = state_.scene.equation.source;
  if (source == editor.checkedSource) return;
  editor.checkedSource = source;
  editor.problems =
      source.empty() ? std::vector<EquationProblem>{} : renderer_->compileEquation(source, lighting);
}

void Viewer::watchEquation(const FramePlan& plan, double seconds) {
  if (plan.equation.empty() || !state_.equation.frameTook(seconds)) return;
  char text[400];
  std::snprintf(text, sizeof text,
                tr("A frame with your equation took %.1f s: the shipped equation draws instead. Compile "
                   "again (Ctrl+Enter) to try yours."),
                state_.equation.suspendedAfter);
  state_.toasts.postLasting(text, ToastKind::Error);
}

}  // namespace eggshade
