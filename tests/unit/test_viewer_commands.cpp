// The viewer's commands without a window: undo and redo (a drag is one step, the unsaved mark
// follows the history, a bounded list, wheel steps merged, a lesson's own history), applying a
// light rig, the unsaved-changes dialog for quitting, closing and opening, the file shortcuts,
// values from a drag rounded to what the sliders show, the UI scale steps. The toasts, the undo
// history's names, the rigs and the file browser have their own files.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../support/key_events.hpp"
#include "app/state/light_rigs.hpp"
#include "app/state/toasts.hpp"
#include "app/state/undo_history.hpp"
#include "app/state/viewer_state.hpp"
#include "core/egg.hpp"
#include "core/scene_json.hpp"
#include "core/scene_rules.hpp"

namespace eggshade {
namespace {

MouseButtonEvent press(MouseButton b, double x, double y) { return {b, true, x, y, {}}; }
MouseButtonEvent release(MouseButton b, double x, double y) { return {b, false, x, y, {}}; }
KeyEvent quitKey() { return character('q', true); }  // Ctrl+Q

class ViewerCommandsTest : public ::testing::Test {
 protected:
  ViewerCommandsTest() : state(defaultScene()) { state.setWindowSize(1000, 700); }
  // A drag as the loop sees it: the loop commits after every frame, and a frame may fall
  // between any two of the drag's events.
  void dragBy(MouseButton b, double dx, double dy, int steps = 10) {
    state.handle(press(b, 500, 300), false, false);
    commit();
    for (int k = 1; k <= steps; ++k) {
      state.handle(CursorEvent{500 + dx * k / steps, 300 + dy * k / steps}, false, false);
      commit();
    }
    state.handle(release(b, 500 + dx, 300 + dy), false, false);
    commit();
  }
  void key(const KeyEvent& e) {
    state.handle(e, false, false);
    commit();
  }
  void commit(bool interacting = false) { state.commitChange(interacting, clock += 2.0); }
  ViewerState state;
  double clock = 0;
};

TEST_F(ViewerCommandsTest, AnOrbitIsOneStepAndUndoGivesBackTheSceneExactly) {
  const Scene before = state.scene;
  dragBy(MouseButton::Left, 137, -41, 25);
  const Scene after = state.scene;
  ASSERT_NE(after, before);
  EXPECT_EQ(state.history().undoCount(), 1u);
  EXPECT_EQ(state.history().undoName(), "camera");
  EXPECT_TRUE(state.undo());
  EXPECT_EQ(state.scene, before);  // exactly: the same doubles, so the same image
  EXPECT_FALSE(state.unsaved());
  EXPECT_EQ(state.windowTitle(), "eggshade - default scene");
  EXPECT_TRUE(state.redo());
  EXPECT_EQ(state.scene, after);
  EXPECT_FALSE(state.redo());  // nothing more to redo
}

TEST_F(ViewerCommandsTest, KeysUndoAndRedo) {
  key(character('g'));
  key(character('f'));
  key(character('z', true));  // Ctrl+Z
  EXPECT_EQ(state.scene.shading, Shading::Gouraud);
  key(character('z', true));
  EXPECT_EQ(state.scene.shading, Shading::Phong);
  key(character('z', true, true));  // Ctrl+Shift+Z
  EXPECT_EQ(state.scene.shading, Shading::Gouraud);
  key(character('y', true));  // Ctrl+Y
  EXPECT_EQ(state.scene.shading, Shading::Flat);
  EXPECT_NE(state.toasts.shown().back().text.find("redo"), std::string::npos);  // said on screen
}

TEST_F(ViewerCommandsTest, AWidgetHeldIsOneStepWhenReleased) {
  // A slider dragged in the panel: many values while it is held, one step at the release.
  for (int k = 1; k <= 30; ++k) {
    state.scene.material.shininess = 20 + k;
    commit(true);
  }
  EXPECT_EQ(state.history().undoCount(), 0u);
  commit(false);
  EXPECT_EQ(state.history().undoCount(), 1u);
  EXPECT_EQ(state.history().undoName(), "material");
  state.undo();
  EXPECT_EQ(state.scene.material.shininess, 20);
}

TEST_F(ViewerCommandsTest, UndoWaitsForADragToEnd) {
  state.handle(press(MouseButton::Left, 500, 300), false, false);
  state.handle(CursorEvent{520, 300}, false, false);
  EXPECT_FALSE(state.undo());
  state.handle(release(MouseButton::Left, 520, 300), false, false);
  EXPECT_TRUE(state.undo());  // the drag, not yet committed, is the step taken back
  EXPECT_EQ(state.scene, defaultScene());
}

TEST_F(ViewerCommandsTest, TheUnsavedMarkFollowsTheHistory) {
  state.scene.material.shininess = 30;
  commit();
  EXPECT_TRUE(state.unsaved());
  state.setSaved("/tmp/egg.json");  // saved with shininess 30
  EXPECT_FALSE(state.unsaved());
  state.scene.material.shininess = 40;
  commit();
  EXPECT_TRUE(state.unsaved());
  state.undo();  // back to what was saved: no mark
  EXPECT_FALSE(state.unsaved());
  EXPECT_EQ(state.windowTitle(), "eggshade - egg.json");
  state.undo();  // before the save: differs from the file again
  EXPECT_TRUE(state.unsaved());
  EXPECT_EQ(state.windowTitle(), "eggshade - egg.json *");
  state.redo();
  EXPECT_FALSE(state.unsaved());
}

TEST_F(ViewerCommandsTest, ANewChangeDropsTheRedoStepsAndTheHistoryIsBounded) {
  key(character('g'));
  state.undo();
  EXPECT_TRUE(state.history().canRedo());
  key(character('f'));
  EXPECT_FALSE(state.history().canRedo());
  for (int k = 0; k < 500; ++k) {
    state.scene.material.shininess = k % 100 + 1;
    commit();
  }
  EXPECT_EQ(state.history().undoCount(), UndoHistory::kDefaultLimit);
  while (state.history().canUndo()) state.undo();
  EXPECT_NE(state.scene, defaultScene());  // the oldest steps went
}

TEST_F(ViewerCommandsTest, WheelNotchesCloseTogetherAreOneStep) {
  for (int k = 0; k < 5; ++k) {
    state.handle(ScrollEvent{0, 1, {}}, false, false);
    state.commitChange(false, 10.0 + 0.1 * k);
  }
  EXPECT_EQ(state.history().undoCount(), 1u);
  state.handle(ScrollEvent{0, 1, {}}, false, false);
  state.commitChange(false, 20.0);  // after a pause: a step of its own
  EXPECT_EQ(state.history().undoCount(), 2u);
  state.undo();
  state.undo();
  EXPECT_EQ(state.scene.camera.distance, 25);
}

TEST_F(ViewerCommandsTest, ViewOptionsAndTheAnimationAreNotSteps) {
  for (char c : {'w', 'n', 'l', 'v', 't', 'c', 'h'}) key(character(c));
  state.view.animateLights = true;
  for (int k = 0; k < 10; ++k) {
    state.animate(0.1);
    commit();
  }
  EXPECT_FALSE(state.history().canUndo());
  EXPECT_FALSE(state.unsaved());
}

TEST_F(ViewerCommandsTest, ALessonHasItsOwnHistoryAndLeavingItGivesTheUsersBack) {
  dragBy(MouseButton::Left, 80, 0);  // the user's own step
  const Scene mine = state.scene;
  ASSERT_EQ(state.history().undoCount(), 1u);
  state.startLesson(3);
  commit();
  // Starting the lesson is no step, and undo in it never goes back to the user's scene.
  EXPECT_EQ(state.history().undoCount(), 0u);
  EXPECT_FALSE(state.undo());
  const Scene lesson = state.scene;
  dragBy(MouseButton::Left, 0, 40);  // an edit inside the lesson: one step of its own
  EXPECT_EQ(state.history().undoCount(), 1u);
  EXPECT_TRUE(state.undo());
  EXPECT_EQ(state.scene, lesson);
  EXPECT_EQ(state.lesson(), 3);
  dragBy(MouseButton::Left, 0, 40);
  state.leaveLesson();
  commit();
  EXPECT_EQ(state.scene, mine);
  // The user's history is back as it was: its step undoes the orbit from before the lesson.
  EXPECT_EQ(state.history().undoCount(), 1u);
  EXPECT_EQ(state.history().redoCount(), 0u);
  EXPECT_TRUE(state.undo());
  EXPECT_EQ(state.scene, defaultScene());
  EXPECT_FALSE(state.unsaved());
}

TEST_F(ViewerCommandsTest, ResetAllInALessonIsAStepOfTheUsersHistory) {
  dragBy(MouseButton::Left, 80, 0);
  const Scene mine = state.scene;
  state.startLesson(1);
  commit();
  state.resetAll();
  commit();
  EXPECT_EQ(state.lesson(), -1);
  EXPECT_EQ(state.scene, defaultScene());
  EXPECT_EQ(state.history().undoCount(), 2u);  // the orbit, then the reset
  EXPECT_TRUE(state.undo());
  EXPECT_EQ(state.scene, mine);
}

TEST_F(ViewerCommandsTest, ShiftRResetsTheLightsAndRTheCamera) {
  dragBy(MouseButton::Right, 80, 30);
  dragBy(MouseButton::Left, 50, 20);
  key(character('r', false, true));
  EXPECT_EQ(state.scene.lights, defaultScene().lights);
  EXPECT_FALSE(state.scene.camera == Camera{});
  EXPECT_EQ(state.history().undoName(), "reset lights");
  key(character('r'));
  EXPECT_EQ(state.scene.camera, Camera{});
  state.undo();
  state.undo();
  EXPECT_NE(state.scene.lights, defaultScene().lights);  // both resets taken back
}

TEST_F(ViewerCommandsTest, UndoKeepsTheSelectionAndSoloOnLightsThatExist) {
  state.addLight();
  commit();
  state.selectLight(2);
  state.toggleSolo(2);
  state.undo();
  EXPECT_EQ(state.scene.lights.size(), 2u);
  EXPECT_EQ(state.selectedLight(), 1);
  EXPECT_EQ(state.view.solo, -1);
}

TEST_F(ViewerCommandsTest, ARightDragStoresAngleSlidersValues) {
  // -45 + 80 points × 0.4° = -13: stored as -13, not -13.000000000000114 (the file says -13.0).
  dragBy(MouseButton::Right, 80, 0, 7);
  EXPECT_EQ(state.scene.lights[0].azimuth, -13.0);
  EXPECT_EQ(formatNumber(state.scene.lights[0].azimuth), "-13.0");
  // Many small moves do not accumulate rounding: each value is a 0.1° step.
  dragBy(MouseButton::Right, 333, -77, 333);
  for (double v : {state.scene.lights[0].azimuth, state.scene.lights[0].elevation})
    EXPECT_EQ(v, roundToDecimals(v, 1)) << formatNumber(v);
  EXPECT_EQ(state.scene.lights[0].elevation, roundToDecimals(30 + 77 * controls::kLightDegreesPerPoint, 1));
}

TEST_F(ViewerCommandsTest, AnOrbitAndTheWheelStoreWhatTheirSlidersShow) {
  state.scene.camera.azimuth = 12.345;  // typed: kept exactly until dragged
  dragBy(MouseButton::Left, 3, 1, 3);
  EXPECT_EQ(state.scene.camera.azimuth, 11.1);  // 12.345 - 1.2 = 11.145, shown as 11.1
  EXPECT_EQ(state.scene.camera.elevation, 15.4);
  for (int k = 0; k < 7; ++k) state.handle(ScrollEvent{0, 1, {}}, false, false);
  EXPECT_EQ(state.scene.camera.distance, roundToDecimals(state.scene.camera.distance, 2));
  const std::string json = sceneToJson(state.scene);
  EXPECT_EQ(json.find("0000000"), std::string::npos) << json;
  EXPECT_EQ(json.find("9999999"), std::string::npos) << json;
}

TEST(Rounding, NearestDecimalAndNoNegativeZero) {
  EXPECT_EQ(roundToDecimals(-13.000000000000114, 1), -13.0);
  EXPECT_EQ(roundToDecimals(0.1234, 3), 0.123);
  EXPECT_EQ(formatNumber(roundToDecimals(0.30000000000000004, 1)), "0.3");
  EXPECT_FALSE(std::signbit(roundToDecimals(-0.04, 1)));
  EXPECT_EQ(formatNumber(-0.0), "0.0");
  EXPECT_EQ(formatValue(-0.0), "0");
  Scene s = defaultScene();
  s.camera.azimuth = -0.0;
  s.lights[0].ambient = Colour(-0.0, 0, 0);
  EXPECT_EQ(sceneToJson(s).find("-0"), std::string::npos);
}

TEST_F(ViewerCommandsTest, TheCloseButtonQuitsACleanSceneAndAsksForAnUnsavedOne) {
  state.handle(CloseEvent{}, false, false);
  EXPECT_TRUE(state.quitRequested());
  ViewerState edited(defaultScene());
  edited.scene.material.shininess = 64;
  edited.handle(CloseEvent{}, false, false);
  EXPECT_FALSE(edited.quitRequested());
  ASSERT_TRUE(edited.unsavedDialog());
  edited.answerUnsavedDialog(ViewerState::DialogAnswer::Discard);
  EXPECT_TRUE(edited.quitRequested());
}

TEST_F(ViewerCommandsTest, TheDialogTakesEveryKeyUntilAnswered) {
  key(character('g'));
  state.scene.material.shininess = 64;  // the work: unsaved
  key(quitKey());
  ASSERT_TRUE(state.unsavedDialog());
  key(character('f'));  // not a shading key now
  key(character('z', true));
  EXPECT_EQ(state.scene.shading, Shading::Gouraud);
  EXPECT_TRUE(state.unsavedDialog());
}

TEST_F(ViewerCommandsTest, SaveInTheDialogSavesFirstAndQuitsOnceSaved) {
  state.scene.material.shininess = 64;
  key(quitKey());
  key(character('s'));  // Save: the scene has no file yet, so Save As
  EXPECT_FALSE(state.unsavedDialog());
  auto request = state.takeFileRequest();
  ASSERT_TRUE(request);
  EXPECT_EQ(request->kind, ViewerState::FileRequest::Kind::SaveAs);
  EXPECT_FALSE(state.quitRequested());
  state.setSaved("/tmp/saved.json");  // the panel saved it
  EXPECT_TRUE(state.quitRequested());
  // A save that fails (or a Save As cancelled) drops the quit.
  ViewerState other(defaultScene(), "/tmp/x.json");
  other.scene.srgb = true;
  other.requestClose();
  other.answerUnsavedDialog(ViewerState::DialogAnswer::Save);
  EXPECT_EQ(other.takeFileRequest()->kind, ViewerState::FileRequest::Kind::Save);
  other.saveFailed();
  other.setSaved("/tmp/x.json");  // a later, unrelated save
  EXPECT_FALSE(other.quitRequested());
}

TEST_F(ViewerCommandsTest, ADroppedFileOpensAtOnceOrAfterTheDialog) {
  state.handle(DropEvent{{"/tmp/dropped.json", "/tmp/other.json"}, {}}, false, false);
  auto request = state.takeFileRequest();
  ASSERT_TRUE(request);
  EXPECT_EQ(request->kind, ViewerState::FileRequest::Kind::Open);
  EXPECT_EQ(request->path, "/tmp/dropped.json");
  state.scene.material.shininess = 64;
  state.handle(DropEvent{{"/tmp/dropped.json"}, {}}, false, false);
  EXPECT_FALSE(state.takeFileRequest());
  ASSERT_TRUE(state.unsavedDialog());
  EXPECT_EQ(state.unsavedDialog()->kind, ViewerState::PendingAction::Kind::Open);
  state.answerUnsavedDialog(ViewerState::DialogAnswer::Discard);
  request = state.takeFileRequest();
  ASSERT_TRUE(request);
  EXPECT_EQ(request->path, "/tmp/dropped.json");
  EXPECT_FALSE(state.quitRequested());
}

TEST_F(ViewerCommandsTest, ADropThatIsNotALocalFileOpensNothingAndSaysWhy) {
  // The drop's own URI list decides (GLFW's decoding would open ".../good" for good%00.json).
  state.handle(DropEvent{{"/tmp/good"}, {"file:///tmp/good%00.json"}}, false, false);
  EXPECT_FALSE(state.takeFileRequest());
  ASSERT_FALSE(state.toasts.shown().empty());
  EXPECT_NE(state.toasts.shown().back().text.find("%00"), std::string::npos);
  state.handle(DropEvent{{"http:/example.com/a.json"}, {"http://example.com/a.json"}}, false, false);
  EXPECT_FALSE(state.takeFileRequest());
  EXPECT_NE(state.toasts.shown().back().text.find("http:"), std::string::npos);
  // Without the list (another platform), GLFW's path must at least be absolute.
  state.handle(DropEvent{{"http:/example.com/a.json"}, {}}, false, false);
  EXPECT_FALSE(state.takeFileRequest());
  state.handle(DropEvent{{"/tmp/ignored.json"}, {"file://localhost/tmp/with%20space.json"}}, false, false);
  const auto request = state.takeFileRequest();
  ASSERT_TRUE(request);
  EXPECT_EQ(request->path, "/tmp/with space.json");
}

TEST_F(ViewerCommandsTest, FileAndScaleShortcuts) {
  using Kind = ViewerState::FileRequest::Kind;
  key(character('s', true));
  EXPECT_EQ(state.takeFileRequest()->kind, Kind::SaveAs);  // no file yet
  state.setSaved("/tmp/egg.json");
  key(character('s', true));
  EXPECT_EQ(state.takeFileRequest()->kind, Kind::Save);
  key(character('s', true, true));
  EXPECT_EQ(state.takeFileRequest()->kind, Kind::SaveAs);
  key(character('o', true));
  EXPECT_EQ(state.takeFileRequest()->kind, Kind::Browse);
  key(character('=', true));
  key(character('=', true));  // two presses before the loop applies them: two steps
  auto scale = state.takeUiScaleRequest();
  ASSERT_TRUE(scale);
  EXPECT_FALSE(scale->reset);
  EXPECT_EQ(scale->steps, 2);
  key(character('-', true));
  EXPECT_EQ(state.takeUiScaleRequest()->steps, -1);
  key(character('0', true));
  key(character('+', true));  // 100 %, then one step up
  scale = state.takeUiScaleRequest();
  EXPECT_TRUE(scale->reset);
  EXPECT_EQ(scale->steps, 1);
  EXPECT_FALSE(state.takeUiScaleRequest());
  EXPECT_EQ(state.scene.shading, Shading::Phong);  // Ctrl+letters are no scene shortcuts
}

TEST(UiScale, StepsThroughTheSettings) {
  EXPECT_EQ(steppedUiScale(1.0f, +1), 1.25f);
  EXPECT_EQ(steppedUiScale(steppedUiScale(1.0f, +1), +1), 1.5f);  // Ctrl+= twice: 150 %
  EXPECT_EQ(steppedUiScale(1.25f, +2), 1.75f);
  EXPECT_EQ(steppedUiScale(1.0f, -1), 0.875f);
  EXPECT_EQ(steppedUiScale(0.75f, -1), 0.75f);
  EXPECT_EQ(steppedUiScale(3.0f, +1), 3.0f);
  EXPECT_EQ(steppedUiScale(2.5f, 0), 1.0f);
}

TEST_F(ViewerCommandsTest, TheViewIsSavedAndUndoableButMarksNothingUnsaved) {
  // docs/viewer.md "What counts as unsaved": orbit, zoom, R and G/P/F are the view.
  dragBy(MouseButton::Left, 80, 40);
  state.handle(ScrollEvent{0, 2, {}}, false, false);
  commit();
  key(character('f'));
  commit();
  EXPECT_FALSE(state.scene.camera == defaultScene().camera);
  EXPECT_EQ(state.scene.shading, Shading::Flat);
  EXPECT_FALSE(state.unsaved());
  EXPECT_EQ(state.windowTitle(), "eggshade - default scene");
  EXPECT_TRUE(state.history().canUndo()) << "the view's changes are still undo steps";
  key(quitKey());
  EXPECT_TRUE(state.quitRequested()) << "an orbit then Ctrl+Q quits without the dialog";
  // The scene itself does mark it: a light moved.
  ViewerState edited(defaultScene());
  edited.setWindowSize(1000, 700);
  edited.handle(press(MouseButton::Right, 500, 300), false, false);
  edited.handle(CursorEvent{560, 280}, false, false);
  edited.handle(release(MouseButton::Right, 560, 280), false, false);
  EXPECT_TRUE(edited.unsaved());
  // What a save writes is the whole scene, the view included (the panel saves userScene()).
  EXPECT_EQ(state.userScene().shading, Shading::Flat);
  EXPECT_TRUE(state.userScene().camera == state.scene.camera);
  EXPECT_TRUE(ViewerState::sameWork(state.scene, defaultScene()));
  Scene other = defaultScene();
  other.specularModel = SpecularModel::Phong;
  EXPECT_FALSE(ViewerState::sameWork(other, defaultScene()));
}

TEST_F(ViewerCommandsTest, InALessonSaveIsACopyNeverTheUsersFile) {
  using Kind = ViewerState::FileRequest::Kind;
  using Target = ViewerState::SaveTarget;
  ViewerState mine(defaultScene(), "/tmp/mine.json");
  mine.handle(character('s', true), false, false);  // outside a lesson: the user's scene
  auto request = mine.takeFileRequest();
  ASSERT_TRUE(request);
  EXPECT_EQ(request->kind, Kind::Save);
  EXPECT_EQ(request->target, Target::UserScene);
  mine.startLesson(3);
  for (bool shift : {false, true}) {
    mine.handle(character('s', true, shift), false, false);
    request = mine.takeFileRequest();
    ASSERT_TRUE(request);
    EXPECT_EQ(request->kind, Kind::SaveAs) << "a new name, never the user's file";
    EXPECT_EQ(request->target, Target::LessonCopy);
  }
  // Saving the copy leaves the user's scene, its file and its mark as they were.
  mine.savedLessonCopy("/tmp/lesson-4.json");
  EXPECT_EQ(mine.scenePath(), "/tmp/mine.json");
  EXPECT_FALSE(mine.unsaved());
  EXPECT_EQ(mine.recentFiles().front(), "/tmp/lesson-4.json");
  mine.leaveLesson();
  EXPECT_EQ(mine.scene, defaultScene());
}

TEST_F(ViewerCommandsTest, TheDialogInALessonIsAboutAndSavesTheUsersScene) {
  ViewerState mine(defaultScene(), "/tmp/mine.json");
  mine.scene.material.shininess = 77;  // the user's edit
  mine.handle(character('f'), false, false);
  const Scene edited = mine.scene;
  mine.startLesson(0);
  ASSERT_NE(mine.scene, edited);
  EXPECT_EQ(mine.userScene(), edited);
  EXPECT_TRUE(mine.unsaved());
  mine.handle(character('q', true), false, false);
  ASSERT_TRUE(mine.unsavedDialog());
  mine.handle(character('s'), false, false);  // Save
  const auto request = mine.takeFileRequest();
  ASSERT_TRUE(request);
  EXPECT_EQ(request->kind, ViewerState::FileRequest::Kind::Save);
  EXPECT_EQ(request->target, ViewerState::SaveTarget::UserScene);
  EXPECT_FALSE(mine.quitRequested());
  mine.setSaved("/tmp/mine.json");  // the panel wrote userScene() there
  EXPECT_TRUE(mine.quitRequested());
  EXPECT_FALSE(mine.unsaved());
  mine.leaveLesson();
  EXPECT_EQ(mine.scene, edited);
  EXPECT_FALSE(mine.unsaved()) << "what was saved is the user's scene, not the lesson's";
}

}  // namespace
}  // namespace eggshade
