// The viewer's state logic without a window: input to camera and light changes, capture by the
// panel, selection, what changes the picture (the loop redraws on a changed snapshot), the
// shortcuts; the teaching views (terms, solo, probe picks, the comparison's sides).
#include <gtest/gtest.h>

#include <string>

#include "app/state/viewer_state.hpp"
#include "core/frame_plan.hpp"
#include "viewer_state_fixture.hpp"

namespace eggshade {
namespace {

TEST_F(ViewerStateTest, StartsCleanWithTheDefaultScene) {
  EXPECT_EQ(state.scene, defaultScene());
  EXPECT_FALSE(state.unsaved());
  EXPECT_FALSE(pictureChanged());
  EXPECT_EQ(state.selectedLight(), 0);
  EXPECT_EQ(state.windowTitle(), "eggshade - default scene");
}

TEST_F(ViewerStateTest, LeftDragOrbitsTheCamera) {
  dragBy(MouseButton::Left, 100, 50);
  EXPECT_DOUBLE_EQ(state.scene.camera.azimuth, -100 * controls::kOrbitDegreesPerPoint);
  EXPECT_DOUBLE_EQ(state.scene.camera.elevation, 15 + 50 * controls::kOrbitDegreesPerPoint);
  EXPECT_DOUBLE_EQ(state.scene.camera.distance, 25);
  EXPECT_EQ(state.scene.lights, defaultScene().lights);  // lights stay fixed in the world
  EXPECT_TRUE(pictureChanged());
  // The view: saved with the scene, but no unsaved mark (docs/viewer.md "What counts as unsaved").
  EXPECT_FALSE(state.unsaved());
  EXPECT_EQ(state.windowTitle(), "eggshade - default scene");
}

TEST_F(ViewerStateTest, OrbitElevationStaysInsideTheContractRange) {
  dragBy(MouseButton::Left, 0, 10000);
  EXPECT_DOUBLE_EQ(state.scene.camera.elevation, rules::kCameraElevation.max);
  dragBy(MouseButton::Left, 0, -20000);
  EXPECT_DOUBLE_EQ(state.scene.camera.elevation, -rules::kCameraElevation.max);
}

TEST_F(ViewerStateTest, AzimuthWrapsInsteadOfGrowing) {
  dragBy(MouseButton::Left, -1000, 0);  // +400 degrees
  EXPECT_NEAR(state.scene.camera.azimuth, 40, 1e-9);
}

TEST_F(ViewerStateTest, APressOnThePanelNeverStartsAnOrbit) {
  // Pressed while ImGui wants the mouse, then moved over the scene where ImGui no longer does.
  state.handle(press(MouseButton::Left, 100, 300), true, false);
  state.handle(CursorEvent{600, 350}, false, false);
  state.handle(CursorEvent{800, 400}, false, false);
  state.handle(release(MouseButton::Left, 800, 400), false, false);
  EXPECT_EQ(state.scene, defaultScene());
  EXPECT_FALSE(pictureChanged());
  // The next press on the scene works as usual.
  dragBy(MouseButton::Left, 10, 0);
  EXPECT_NE(state.scene.camera.azimuth, 0);
}

TEST_F(ViewerStateTest, ADragStartedOnTheSceneContinuesOverThePanel) {
  state.handle(press(MouseButton::Left, 500, 300), false, false);
  state.handle(CursorEvent{100, 300}, true, false);  // now over the panel
  state.handle(release(MouseButton::Left, 100, 300), true, false);
  EXPECT_DOUBLE_EQ(state.scene.camera.azimuth, 400 * controls::kOrbitDegreesPerPoint);  // -(-400) points
}

TEST_F(ViewerStateTest, ALeftPressOnAMarkerMovesThatLightAndNotTheCamera) {
  const Scene before = state.scene;
  // The loop's placer says where the light shows for a pointer point; here: x and y as degrees.
  state.setMarkerPlacer([](int light, double x, double y) -> std::optional<glm::dvec2> {
    EXPECT_EQ(light, 1);
    return glm::dvec2(x, y);
  });
  state.handle(press(MouseButton::Left, 500, 300), false, false, 1);  // on light 1's marker
  EXPECT_EQ(state.draggedLight(), 1);
  EXPECT_EQ(state.grabbedLight(), 1);
  EXPECT_EQ(state.scene, before);
  state.handle(CursorEvent{400.04, 20}, false, false);
  EXPECT_DOUBLE_EQ(state.scene.lights[1].azimuth, 40);  // wrapped and rounded as a drag's values are
  EXPECT_DOUBLE_EQ(state.scene.lights[1].elevation, 20);
  state.handle(CursorEvent{30, 120}, false, false);  // the last move before the release counts
  state.handle(release(MouseButton::Left, 30, 120), false, false);
  EXPECT_EQ(state.draggedLight(), -1);
  EXPECT_EQ(state.selectedLight(), 1);  // the grabbed light is the selected one now
  EXPECT_EQ(state.scene.camera, before.camera);
  EXPECT_DOUBLE_EQ(state.scene.lights[1].azimuth, 30);
  EXPECT_DOUBLE_EQ(state.scene.lights[1].elevation, rules::kLightElevation.max);  // clamped
  EXPECT_EQ(state.scene.lights[0], before.lights[0]);
  state.handle(CursorEvent{10, 10}, false, false);  // no drag: nothing
  EXPECT_DOUBLE_EQ(state.scene.lights[1].azimuth, 30);
  // A press on the panel over a marker is the panel's; a left press elsewhere orbits.
  state.handle(press(MouseButton::Left, 500, 300), true, false, -1);
  EXPECT_EQ(state.draggedLight(), -1);
  state.handle(release(MouseButton::Left, 500, 300), true, false);
  dragBy(MouseButton::Left, 10, 0);
  EXPECT_NE(state.scene.camera.azimuth, before.camera.azimuth);
}

TEST_F(ViewerStateTest, MovesWithoutAPressChangeNothing) {
  state.handle(CursorEvent{10, 10}, false, false);
  state.handle(CursorEvent{900, 600}, false, false);
  EXPECT_EQ(state.scene, defaultScene());
  EXPECT_FALSE(pictureChanged());
}

TEST_F(ViewerStateTest, ScrollZoomsWithinTheCameraRange) {
  state.handle(ScrollEvent{0, 1, {}}, false, false);
  EXPECT_DOUBLE_EQ(state.scene.camera.distance, 25 * controls::kZoomPerNotch);
  for (int k = 0; k < 200; ++k) state.handle(ScrollEvent{0, 1, {}}, false, false);
  EXPECT_DOUBLE_EQ(state.scene.camera.distance, rules::kCameraDistance.min);
  for (int k = 0; k < 400; ++k) state.handle(ScrollEvent{0, -1, {}}, false, false);
  EXPECT_DOUBLE_EQ(state.scene.camera.distance, rules::kCameraDistance.max);
}

TEST_F(ViewerStateTest, ScrollOverThePanelIsThePanels) {
  state.handle(ScrollEvent{0, 3, {}}, true, false);
  EXPECT_EQ(state.scene, defaultScene());
  EXPECT_FALSE(pictureChanged());
}

TEST_F(ViewerStateTest, RightDragMovesTheSelectedLightOnly) {
  state.handle(character('2'), false, false);
  EXPECT_EQ(state.selectedLight(), 1);
  dragBy(MouseButton::Right, 100, -50);
  const Light& blue = state.scene.lights[1];
  EXPECT_DOUBLE_EQ(blue.azimuth, 45 + 100 * controls::kLightDegreesPerPoint);
  EXPECT_DOUBLE_EQ(blue.elevation, 30 + 50 * controls::kLightDegreesPerPoint);
  EXPECT_EQ(state.scene.lights[0], defaultScene().lights[0]);
  EXPECT_EQ(state.scene.camera, defaultScene().camera);
}

TEST_F(ViewerStateTest, LightElevationIsClampedToItsRange) {
  dragBy(MouseButton::Right, 0, -10000);
  EXPECT_DOUBLE_EQ(state.scene.lights[0].elevation, rules::kLightElevation.max);
}

TEST_F(ViewerStateTest, CtrlScrollChangesTheSelectedLightsDistance) {
  ScrollEvent e{0, -1, {}};
  e.mods.ctrl = true;
  state.handle(e, false, false);
  // Stored as the distance slider shows it (two decimals): 11.11, not 11.111111111111111.
  EXPECT_EQ(state.scene.lights[0].distance, 11.11);
  EXPECT_DOUBLE_EQ(state.scene.camera.distance, 25);
}

TEST_F(ViewerStateTest, KeysSelectOnlyExistingLights) {
  state.handle(character('5'), false, false);
  EXPECT_EQ(state.selectedLight(), 0);
  state.handle(character('2'), false, false);
  EXPECT_EQ(state.selectedLight(), 1);
}

TEST_F(ViewerStateTest, ShortcutsChangeShadingAndToggles) {
  state.handle(character('g'), false, false);
  EXPECT_EQ(state.scene.shading, Shading::Gouraud);
  EXPECT_TRUE(pictureChanged());
  state.handle(character('f'), false, false);
  EXPECT_EQ(state.scene.shading, Shading::Flat);
  state.handle(character('a'), false, false);
  EXPECT_EQ(state.scene.shading, Shading::Analytic);
  state.handle(character('p'), false, false);
  EXPECT_EQ(state.scene.shading, Shading::Phong);
  for (char c : {'c', 'w', 'n', 'l', 'h'}) state.handle(character(c), false, false);
  EXPECT_EQ(state.view.comparison.layout, Layout::Side);
  EXPECT_TRUE(state.view.wireframe);
  EXPECT_TRUE(state.view.normals);
  EXPECT_FALSE(state.view.lightMarkers);
  EXPECT_FALSE(state.view.panelVisible);
}

TEST_F(ViewerStateTest, KeyRepeatDoesNotFlickerAToggle) {
  KeyEvent w = character('w');
  state.handle(w, false, false);
  w.repeat = true;
  state.handle(w, false, false);
  state.handle(w, false, false);
  EXPECT_TRUE(state.view.wireframe);
}

TEST_F(ViewerStateTest, KeysTypedIntoThePanelAreIgnored) {
  state.handle(character('g'), false, true);
  KeyEvent esc;
  esc.key = Key::Escape;
  state.handle(esc, false, true);
  EXPECT_EQ(state.scene.shading, Shading::Phong);
  EXPECT_FALSE(state.quitRequested());
  EXPECT_FALSE(pictureChanged());
}

TEST_F(ViewerStateTest, CtrlLettersAreNotShortcuts) {
  KeyEvent e = character('g');
  e.mods.ctrl = true;
  state.handle(e, false, false);
  EXPECT_EQ(state.scene.shading, Shading::Phong);
}

TEST_F(ViewerStateTest, EscapeNeverQuitsCtrlQDoesAndF12AsksForAScreenshot) {
  KeyEvent f12;
  f12.key = Key::F12;
  state.handle(f12, false, false);
  EXPECT_TRUE(state.takeScreenshotRequest());
  EXPECT_FALSE(state.takeScreenshotRequest());
  KeyEvent esc;
  esc.key = Key::Escape;
  state.handle(esc, false, false);
  EXPECT_FALSE(state.quitRequested());
  KeyEvent quit = character('q');
  quit.mods.ctrl = true;
  state.handle(quit, false, false);
  EXPECT_TRUE(state.quitRequested());
}

TEST_F(ViewerStateTest, EscapeDismissesTheToastsAndNothingElse) {
  state.toasts.post("eggshade: error: x.json: not found", ToastKind::Error);
  state.toasts.update(0);
  const ViewerState::Snapshot before = state.snapshot();
  KeyEvent esc;
  esc.key = Key::Escape;
  state.handle(esc, false, false);
  EXPECT_TRUE(state.toasts.shown().empty());
  EXPECT_FALSE(state.quitRequested());
  ViewerState::Snapshot after = state.snapshot();
  after.toasts = before.toasts;
  EXPECT_TRUE(after == before);     // the view, the scene and the panel stay as they were
  state.handle(esc, false, false);  // nothing open: nothing happens
  EXPECT_FALSE(state.quitRequested());
  EXPECT_FALSE(state.unsavedDialog());
}

TEST_F(ViewerStateTest, CtrlQWithUnsavedChangesOpensTheDialogAndEscCancelsIt) {
  state.scene.material.shininess = 40;  // an edit: the scene is now unsaved
  ASSERT_TRUE(state.unsaved());
  KeyEvent quit = character('q');
  quit.mods.ctrl = true;
  state.handle(quit, false, false);
  EXPECT_FALSE(state.quitRequested());
  ASSERT_TRUE(state.unsavedDialog());
  EXPECT_EQ(state.unsavedDialog()->kind, ViewerState::PendingAction::Kind::Quit);
  EXPECT_TRUE(pictureChanged());  // the dialog is part of what is drawn
  // Esc is the dialog's Cancel: the innermost thing open closes first, nothing quits.
  KeyEvent esc;
  esc.key = Key::Escape;
  state.handle(esc, false, false);
  EXPECT_FALSE(state.unsavedDialog());
  EXPECT_FALSE(state.quitRequested());
  state.handle(esc, false, false);  // and Esc again does not open it
  EXPECT_FALSE(state.unsavedDialog());
  // D is "quit without saving".
  state.handle(quit, false, false);
  state.handle(character('d'), false, false);
  EXPECT_TRUE(state.quitRequested());
}

TEST_F(ViewerStateTest, ResetCameraRestoresTheDefaultCamera) {
  dragBy(MouseButton::Left, 100, 100);
  state.handle(ScrollEvent{0, 2, {}}, false, false);
  state.handle(character('r'), false, false);
  EXPECT_EQ(state.scene.camera, Camera{});
}

TEST_F(ViewerStateTest, DividerDragMovesTheSplitNotTheCamera) {
  state.view.comparison.layout = Layout::Wipe;                     // the comparison with a divider
  state.handle(press(MouseButton::Left, 502, 300), false, false);  // within the grab width of 500
  state.handle(CursorEvent{750, 300}, false, false);
  state.handle(release(MouseButton::Left, 750, 300), false, false);
  EXPECT_DOUBLE_EQ(state.view.split, 0.75);
  EXPECT_DOUBLE_EQ(state.scene.camera.azimuth, 0);
  state.handle(press(MouseButton::Left, 748, 300), false, false);
  state.handle(CursorEvent{5000, 300}, false, false);
  EXPECT_DOUBLE_EQ(state.view.split, controls::kSplitMax);
}

TEST_F(ViewerStateTest, AddAndRemoveLightsKeepTheSelectionValid) {
  while (state.addLight()) {
  }
  EXPECT_EQ(state.scene.lights.size(), static_cast<std::size_t>(kMaxLights));
  EXPECT_EQ(state.selectedLight(), kMaxLights - 1);
  EXPECT_FALSE(state.addLight());
  state.removeLight(kMaxLights - 1);
  EXPECT_EQ(state.selectedLight(), kMaxLights - 2);
  while (!state.scene.lights.empty()) state.removeLight(0);
  EXPECT_EQ(state.selectedLight(), -1);
  dragBy(MouseButton::Right, 50, 50);  // no light to move: nothing happens, nothing breaks
  ScrollEvent e{0, 1, {}};
  e.mods.ctrl = true;
  state.handle(e, false, false);
  EXPECT_TRUE(state.scene.lights.empty());
}

TEST_F(ViewerStateTest, AnimationTurnsTheDrawnLightsOnlyWhenOnAndLeavesTheSceneAlone) {
  state.animate(1.0);
  EXPECT_EQ(state.drawnScene().lights, defaultScene().lights);
  EXPECT_FALSE(pictureChanged());
  state.view.animateLights = true;
  EXPECT_TRUE(pictureChanged());  // and every animate() below changes it again: the one continuous redraw
  start = state.snapshot();
  state.animate(1.0);
  EXPECT_TRUE(pictureChanged());
  EXPECT_DOUBLE_EQ(state.drawnScene().lights[0].azimuth, -45 + controls::kAnimationDegreesPerSecond);
  EXPECT_DOUBLE_EQ(state.drawnScene().lights[1].azimuth, 45 + controls::kAnimationDegreesPerSecond);
  // A view state: the scene's lights, its file and its unsaved mark are untouched...
  EXPECT_EQ(state.scene.lights, defaultScene().lights);
  EXPECT_FALSE(state.unsaved());
  // ... and stopping brings the lights back where they were.
  state.view.animateLights = false;
  state.animate(0.1);
  EXPECT_EQ(state.drawnScene().lights, defaultScene().lights);
  state.view.animateLights = true;
  EXPECT_EQ(state.drawnScene().lights, defaultScene().lights);  // a new start begins from there
}

}  // namespace
}  // namespace eggshade
