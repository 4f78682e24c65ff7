// Presentation mode and the lessons' steps without a window (docs/viewer.md "Presentation mode"):
// PgDn and PgUp through every step of every lesson in order, Home and End, Space and Backspace only
// while presenting, F11 and Esc, the panel folded, a step's growing N, the steps' texts in both
// languages, and the presentation's UI scale from the monitor's size.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "../support/key_events.hpp"
#include "app/state/lessons.hpp"
#include "app/state/viewer_state.hpp"

namespace eggshade {
namespace {

KeyEvent named(Key key) {
  KeyEvent e;
  e.key = key;
  return e;
}

// Every (lesson, step) in the order PgDn goes through them.
std::vector<std::pair<int, int>> everyStep() {
  std::vector<std::pair<int, int>> all;
  for (int l = 0; l < lessonCount(); ++l)
    for (int s = 0; s < static_cast<int>(lessonSteps(l).size()); ++s) all.emplace_back(l, s);
  return all;
}

class PresentationTest : public ::testing::Test {
 protected:
  PresentationTest() : state(defaultScene()) { state.setWindowSize(1280, 800); }
  void press(Key key) { state.onKey(named(key), false); }
  std::pair<int, int> at() const { return {state.lesson(), state.step()}; }
  ViewerState state;
};

TEST(LessonSteps, EachLessonHasTwoToFourStepsWithBothLanguages) {
  for (int l = 0; l < lessonCount(); ++l) {
    SCOPED_TRACE(l);
    const std::vector<LessonStep>& steps = lessonSteps(l);
    EXPECT_GE(steps.size(), 2u);
    EXPECT_LE(steps.size(), 4u);
    for (const LessonStep& s : steps) {
      for (const LessonText* t : {&s.title, &s.text}) {
        EXPECT_GT(std::string(t->en).size(), 3u);
        EXPECT_GT(std::string(t->pl).size(), 3u);
        EXPECT_STRNE(t->en, t->pl) << "a Polish text left in English";
      }
    }
  }
}

TEST(PresentationKeys, TheTableShowsThemAndSpaceWorksOnlyWhilePresenting) {
  EXPECT_EQ(keysOf(Action::Presentation), "F11");
  EXPECT_EQ(keysOf(Action::NextStep), "PgDn, Space");
  EXPECT_EQ(keysOf(Action::PreviousStep), "PgUp, Backspace");
  EXPECT_EQ(keysOf(Action::FirstStep), "Home");
  EXPECT_EQ(keysOf(Action::LastStep), "End");
  EXPECT_FALSE(actionForKey(named(Key::Space)));
  EXPECT_FALSE(actionForKey(named(Key::Backspace)));
  EXPECT_EQ(actionForKey(named(Key::Space), true)->command, Action::NextStep);
  EXPECT_EQ(actionForKey(named(Key::PageDown))->command, Action::NextStep);
  EXPECT_EQ(actionForKey(named(Key::F11))->command, Action::Presentation);
}

TEST_F(PresentationTest, PageDownGoesThroughEveryStepInOrderAndStaysAtTheEnd) {
  for (const auto& expected : everyStep()) {
    press(Key::PageDown);
    EXPECT_EQ(at(), expected);
  }
  const std::pair<int, int> last = everyStep().back();
  press(Key::PageDown);
  EXPECT_EQ(at(), last);  // the end: it stays, a toast says so
  EXPECT_FALSE(state.toasts.shown().empty());
  // PgUp goes back through them all, to lesson 1's first step, and stays there.
  std::vector<std::pair<int, int>> back = everyStep();
  for (auto it = back.rbegin() + 1; it != back.rend(); ++it) {
    press(Key::PageUp);
    EXPECT_EQ(at(), *it);
  }
  press(Key::PageUp);
  EXPECT_EQ(at(), std::make_pair(0, 0));
}

TEST_F(PresentationTest, HomeAndEndGoToTheFirstAndLastStep) {
  press(Key::End);
  EXPECT_EQ(at(), everyStep().back());
  press(Key::Home);
  EXPECT_EQ(at(), std::make_pair(0, 0));
  EXPECT_EQ(state.step(), 0);
}

TEST_F(PresentationTest, PageUpOutsideALessonDoesNothing) {
  press(Key::PageUp);
  EXPECT_EQ(state.lesson(), -1);
  EXPECT_EQ(state.step(), -1);
}

TEST_F(PresentationTest, SpaceAndBackspaceStepOnlyWhilePresenting) {
  press(Key::Space);
  EXPECT_EQ(state.lesson(), -1);  // outside presentation mode Space does nothing
  press(Key::F11);
  EXPECT_TRUE(state.presenting());
  press(Key::Space);
  press(Key::Space);
  EXPECT_EQ(at(), std::make_pair(0, 1));
  press(Key::Backspace);
  EXPECT_EQ(at(), std::make_pair(0, 0));
  press(Key::F11);
  EXPECT_FALSE(state.presenting());
  press(Key::Space);
  EXPECT_EQ(at(), std::make_pair(0, 0));
}

TEST_F(PresentationTest, AStepSetsItsSceneAndViewAndTheStepBeforeComesBackExactly) {
  state.goToStep(0, 0);
  const Scene first = state.scene;
  const ViewOptions firstView = state.view;
  press(Key::PageDown);  // lesson 1, step 2: the ambient term alone
  EXPECT_EQ(state.view.comparison.terms, kAmbientTerm);
  press(Key::PageUp);
  EXPECT_EQ(state.scene, first);
  EXPECT_EQ(state.view, firstView);
}

TEST_F(PresentationTest, TheUsersSceneComesBackAfterTheSteps) {
  state.scene.material.shininess = 77;
  press(Key::End);
  press(Key::Home);
  state.leaveLesson();
  EXPECT_EQ(state.scene.material.shininess, 77);
}

TEST_F(PresentationTest, PresentingFoldsThePanelToItsBarAndEscLeavesLast) {
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Whole);
  state.run(Action::Presentation);
  EXPECT_EQ(state.isOn(Action::Presentation), true);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Bar);
  state.run(Action::Panel);  // H opens the bar
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Whole);
  state.run(Action::Panel);  // and folds it again
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Bar);
  state.run(Action::Panel);
  // Esc: the toasts first, then presentation mode; never a quit.
  state.toasts.post("a message");
  press(Key::Escape);
  EXPECT_TRUE(state.presenting());
  EXPECT_TRUE(state.toasts.shown().empty());
  press(Key::Escape);
  EXPECT_FALSE(state.presenting());
  EXPECT_FALSE(state.quitRequested());
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Whole);
  press(Key::Escape);
  EXPECT_FALSE(state.quitRequested());
}

TEST_F(PresentationTest, TheGrowingStepDrawsNFromFourTo64WhileTheSceneKeepsIt) {
  // Lesson 4's second step: N grows from 4 to 64.
  state.goToStep(3, 1);
  ASSERT_TRUE(state.animating());
  EXPECT_EQ(state.scene.subdivisions, 64);
  EXPECT_EQ(state.drawnScene().subdivisions, 4);
  int last = 4;
  for (int k = 0; k < 100 && state.animating(); ++k) {
    state.animate(0.1);
    const int n = state.drawnScene().subdivisions;
    EXPECT_EQ(n % 2, 0);
    EXPECT_GE(n, last);
    last = n;
  }
  EXPECT_FALSE(state.animating());
  EXPECT_EQ(state.drawnScene().subdivisions, 64);
  // The slider moved meanwhile: the growth stops and the scene's N is drawn.
  state.goToStep(3, 1);
  state.scene.subdivisions = 20;
  state.animate(0.1);
  EXPECT_FALSE(state.animating());
  EXPECT_EQ(state.drawnScene().subdivisions, 20);
}

TEST(PresentationScale, TextAbout1Of60OfTheScreenHeight) {
  // 1080 lines, size unknown (Xvfb): 18-pixel text, 15 pixels at 100 %: 125 %.
  EXPECT_FLOAT_EQ(presentationUiScale(1080, 0, 1, 15), 1.25f);
  // 2160 lines at content scale 2: the same.
  EXPECT_FLOAT_EQ(presentationUiScale(2160, 0, 2, 15), 1.25f);
  // A projector's 1440 lines: 24 pixels.
  EXPECT_FLOAT_EQ(presentationUiScale(1440, 0, 1, 15), 1.5f);
  // A small laptop screen (1080 lines, 170 mm): at least 4.5 mm, 29 pixels: 200 %.
  EXPECT_FLOAT_EQ(presentationUiScale(1080, 170, 1, 15), 2.0f);
  // A large monitor (1080 lines, 400 mm): 1/60 is already over 4.5 mm.
  EXPECT_FLOAT_EQ(presentationUiScale(1080, 400, 1, 15), 1.25f);
  // Never below 100 %, always one of the settings.
  EXPECT_FLOAT_EQ(presentationUiScale(600, 0, 1, 15), 1.0f);
}

}  // namespace
}  // namespace eggshade
