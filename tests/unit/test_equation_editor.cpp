// The Your equation editor's state (app/state/equation_editor.hpp): the draft follows the scene
// until it is edited, and the watchdog stops drawing an equation after a frame over its limit
// until the next good compile.
#include <gtest/gtest.h>

#include "app/state/viewer_state.hpp"

namespace eggshade {
namespace {

TEST(EquationEditor, AnUneditedDraftFollowsTheScenesEquationAnEditedOneStays) {
  EquationEditor editor;
  editor.shipped = "shipped";
  UserEquation equation;
  editor.follow(equation);
  EXPECT_EQ(editor.draft, "shipped");
  equation.source = "mine";
  editor.follow(equation);  // a scene opened with an equation
  EXPECT_EQ(editor.draft, "mine");
  editor.draft = "mine, edited";
  equation.source = "another";
  editor.follow(equation);  // an undo while typing: the typing stays
  EXPECT_EQ(editor.draft, "mine, edited");
  EXPECT_TRUE(editor.edited());
}

TEST(EquationEditor, AFrameOverTheLimitSuspendsTheEquationUntilTheNextCompile) {
  ViewerState state(defaultScene());
  state.scene.equation.source = "uniform float k; // slider 0 1 0\n";
  auto ownLooks = [&] {
    const FramePlan plan = planFrame(state.drawnScene(), state.frameOptions(400, 300), 400, 300);
    int own = 0;
    for (const ViewRegion& r : plan.regions) own += r.look.ownEquation;
    return own;
  };
  state.view.comparison.layout = Layout::Single;
  ASSERT_EQ(ownLooks(), 1);
  EXPECT_FALSE(state.equation.frameTook(EquationEditor::kFrameLimitSeconds - 0.1));
  EXPECT_EQ(ownLooks(), 1);
  EXPECT_TRUE(state.equation.frameTook(EquationEditor::kFrameLimitSeconds + 0.5));
  EXPECT_EQ(state.equation.suspendedAfter, EquationEditor::kFrameLimitSeconds + 0.5);
  EXPECT_EQ(ownLooks(), 0) << "suspended: the shipped equation draws";
  EXPECT_FALSE(state.equation.frameTook(10)) << "said once";
  state.equation.draft = state.scene.equation.source;
  state.equation.compiled();
  EXPECT_EQ(ownLooks(), 1) << "compiled again: drawn again";
}

}  // namespace
}  // namespace eggshade
