// The viewer's state logic without a window: input to camera and light changes, capture by the
// panel, selection, what changes the picture (the loop redraws on a changed snapshot), the title's
// unsaved mark and the checks of typed values; the teaching views (terms, solo, probe picks) and
// Open of a bad file or a FIFO.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <string>

#include "app/state/data_paths.hpp"
#include "app/state/viewer_presets.hpp"
#include "app/state/viewer_state.hpp"
#include "core/frame_plan.hpp"
#include "core/scene_json.hpp"

namespace eggshade {

namespace {

MouseButtonEvent press(MouseButton b, double x, double y) { return {b, true, x, y, {}}; }
MouseButtonEvent release(MouseButton b, double x, double y) { return {b, false, x, y, {}}; }
KeyEvent character(char c) {
  KeyEvent e;
  e.key = Key::Character;
  e.character = c;
  return e;
}

class ViewerStateTest : public ::testing::Test {
 protected:
  ViewerStateTest() : state(defaultScene()) {
    state.setWindowSize(1000, 700);
    start = state.snapshot();
  }
  // What the loop compares: a changed snapshot is a new picture to draw.
  bool pictureChanged() const { return state.snapshot() != start; }
  void dragBy(MouseButton b, double dx, double dy, bool captured = false) {
    state.handle(press(b, 500, 300), captured, false);
    state.handle(CursorEvent{500 + dx / 2, 300 + dy / 2}, captured, false);
    state.handle(CursorEvent{500 + dx, 300 + dy}, captured, false);
    state.handle(release(b, 500 + dx, 300 + dy), captured, false);
  }
  ViewerState state;
  ViewerState::Snapshot start;
};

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
  state.handle(character('p'), false, false);
  EXPECT_EQ(state.scene.shading, Shading::Phong);
  for (char c : {'c', 'w', 'n', 'l', 'h'}) state.handle(character(c), false, false);
  EXPECT_EQ(state.view.layout, Layout::Side);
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
  state.view.layout = Layout::Wipe;                                // the comparison with a divider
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

TEST_F(ViewerStateTest, SavingClearsTheUnsavedMarkAndNamesTheFile) {
  state.scene.material.shininess = 40;
  EXPECT_TRUE(state.unsaved());
  state.setSaved("/tmp/some dir/egg.json");
  EXPECT_FALSE(state.unsaved());
  EXPECT_EQ(state.windowTitle(), "eggshade - egg.json");
  EXPECT_EQ(state.recentFiles().front(), "/tmp/some dir/egg.json");
  state.scene.material.shininess = 41;
  EXPECT_EQ(state.windowTitle(), "eggshade - egg.json *");
  state.scene.material.shininess = 40;  // back to the saved state: nothing unsaved
  EXPECT_EQ(state.windowTitle(), "eggshade - egg.json");
  state.handle(character('g'), false, false);  // the shading mode is the view
  EXPECT_EQ(state.windowTitle(), "eggshade - egg.json");
}

TEST_F(ViewerStateTest, LoadingReplacesTheSceneAndResetsTheSelection) {
  state.handle(character('2'), false, false);
  Scene one = defaultScene();
  one.lights.resize(1);
  state.loaded(one, "one.json");
  EXPECT_EQ(state.scene, one);
  EXPECT_EQ(state.selectedLight(), 0);
  EXPECT_FALSE(state.unsaved());
}

TEST_F(ViewerStateTest, RecentFilesAreMostRecentFirstWithoutDuplicates) {
  state.setRecentFiles({"/s/a", "/s/b", "/s/c"});
  EXPECT_EQ(state.recentFiles(), (std::vector<std::string>{"/s/a", "/s/b", "/s/c"}));
  state.addRecentFile("/s/c");
  EXPECT_EQ(state.recentFiles(), (std::vector<std::string>{"/s/c", "/s/a", "/s/b"}));
  for (int k = 0; k < 20; ++k) state.addRecentFile("/s/f" + std::to_string(k));
  EXPECT_EQ(state.recentFiles().size(), ViewerState::kMaxRecent);
  EXPECT_EQ(state.recentFiles().front(), "/s/f19");
}

TEST_F(ViewerStateTest, RecentFilesAreKeptAbsoluteSoTheyOpenFromAnywhere) {
  const std::string cwd = std::filesystem::current_path().string();
  state.addRecentFile("scenes/../egg.json");
  EXPECT_EQ(state.recentFiles().front(), cwd + "/egg.json");
  state.addRecentFile(cwd + "/egg.json");  // the same file: no duplicate
  EXPECT_EQ(state.recentFiles().size(), 1u);
}

KeyEvent shifted(char c) {
  KeyEvent e = character(c);
  e.mods.shift = true;
  return e;
}
MouseButtonEvent ctrlPress(double x, double y) {
  MouseButtonEvent e = press(MouseButton::Left, x, y);
  e.mods.ctrl = true;
  return e;
}

TEST_F(ViewerStateTest, TCyclesTheTermsThroughAllFour) {
  EXPECT_EQ(state.view.terms, kAllTerms);
  const int expected[] = {kAmbientTerm, kDiffuseTerm, kSpecularTerm, kAllTerms};
  for (int mask : expected) {
    start = state.snapshot();
    state.handle(character('t'), false, false);
    EXPECT_EQ(state.view.terms, mask);
    EXPECT_TRUE(pictureChanged());
  }
  EXPECT_STREQ(termsName(kDiffuseTerm), "diffuse");
  EXPECT_STREQ(termsName(kAllTerms), "all");
  EXPECT_STREQ(termsName(3), "custom");
  EXPECT_EQ(state.scene, defaultScene()) << "terms are a view option, not part of the scene";
  EXPECT_FALSE(state.unsaved());
}

TEST_F(ViewerStateTest, VTogglesTheNormalsViewWithoutTouchingTheScene) {
  state.handle(character('v'), false, false);
  EXPECT_TRUE(state.view.normalsView);
  state.handle(character('v'), false, false);
  EXPECT_FALSE(state.view.normalsView);
  EXPECT_FALSE(state.unsaved());
}

TEST_F(ViewerStateTest, ShiftDigitSolosALightAndAgainShowsAll) {
  state.handle(shifted('2'), false, false);
  EXPECT_EQ(state.view.solo, 1);
  EXPECT_EQ(state.selectedLight(), 0) << "solo is not selection";
  const FramePlan drawn = planFrame(state.scene, state.frameOptions(100, 100), 100, 100);
  ASSERT_EQ(drawn.lighting.lights.size(), 1u) << "the other light is drawn off";
  EXPECT_EQ(drawn.lighting.lights[0].sceneIndex, 1);
  // The user's scene is untouched: no unsaved mark, the other light still on.
  EXPECT_TRUE(state.scene.lights[0].enabled);
  EXPECT_FALSE(state.unsaved());
  EXPECT_EQ(state.windowTitle(), "eggshade - default scene");
  state.handle(shifted('1'), false, false);
  EXPECT_EQ(state.view.solo, 0) << "another light's solo replaces it";
  state.handle(shifted('1'), false, false);
  EXPECT_EQ(state.view.solo, -1);
  EXPECT_EQ(planFrame(state.scene, state.frameOptions(100, 100), 100, 100),
            planFrame(state.scene, {}, 100, 100));
  state.handle(shifted('5'), false, false);  // no fifth light
  EXPECT_EQ(state.view.solo, -1);
  state.handle(character('2'), false, false);  // without Shift: selection, as before
  EXPECT_EQ(state.selectedLight(), 1);
  EXPECT_EQ(state.view.solo, -1);
}

TEST_F(ViewerStateTest, SoloFollowsItsLightWhenLightsAreRemoved) {
  state.addLight();  // three lights
  state.toggleSolo(2);
  state.removeLight(0);
  EXPECT_EQ(state.view.solo, 1) << "the soloed light moved down one place";
  state.removeLight(1);
  EXPECT_EQ(state.view.solo, -1) << "its light is gone";
  state.toggleSolo(0);
  state.loaded(defaultScene(), "x.json");
  EXPECT_EQ(state.view.solo, -1) << "a loaded scene starts with all its lights";
}

TEST_F(ViewerStateTest, CtrlClickAsksForAProbeAndDoesNotOrbit) {
  const Camera before = state.scene.camera;
  state.handle(ctrlPress(420, 310), false, false);
  state.handle(CursorEvent{500, 400}, false, false);
  state.handle(release(MouseButton::Left, 500, 400), false, false);
  EXPECT_EQ(state.scene.camera, before);
  const auto request = state.takeProbeRequest();
  ASSERT_TRUE(request);
  EXPECT_EQ(request->x, 420);
  EXPECT_EQ(request->y, 310);
  EXPECT_FALSE(state.takeProbeRequest()) << "taken once";
  // A plain click orbits and probes nothing, unless probe mode is on.
  state.handle(press(MouseButton::Left, 420, 310), false, false);
  state.handle(release(MouseButton::Left, 420, 310), false, false);
  EXPECT_FALSE(state.takeProbeRequest());
  state.view.probeMode = true;
  state.handle(press(MouseButton::Left, 430, 320), false, false);
  state.handle(release(MouseButton::Left, 430, 320), false, false);
  EXPECT_TRUE(state.takeProbeRequest());
}

TEST_F(ViewerStateTest, AProbeClickOnThePanelIsThePanels) {
  state.handle(ctrlPress(100, 100), true, false);
  EXPECT_FALSE(state.takeProbeRequest());
}

TEST_F(ViewerStateTest, TheProbedPointIsViewStateAndEndsWithTheScene) {
  state.setProbe({glm::dvec3(1, 2, 3), glm::dvec3(0, 0, 1), 0.25, 0.5});
  ASSERT_TRUE(state.probe());
  EXPECT_FALSE(state.unsaved());
  // Moving the camera or a light keeps the point: the panel re-probes it.
  dragBy(MouseButton::Left, 50, 0);
  dragBy(MouseButton::Right, 50, 0);
  ASSERT_TRUE(state.probe());
  EXPECT_EQ(state.probe()->position, glm::dvec3(1, 2, 3));
  state.loaded(defaultScene(), "other.json");
  EXPECT_FALSE(state.probe());
  state.setProbe({});
  state.resetAll();
  EXPECT_FALSE(state.probe());
}

TEST(FramebufferPixel, ScalesWindowPointsToHiDpiPixels) {
  int x = -1, y = -1;
  ASSERT_TRUE(framebufferPixel(10.6, 20.2, 1000, 700, 1000, 700, x, y));
  EXPECT_EQ(x, 10);
  EXPECT_EQ(y, 20);
  ASSERT_TRUE(framebufferPixel(10.6, 20.2, 1000, 700, 2000, 1400, x, y));  // a 2x screen
  EXPECT_EQ(x, 21);
  EXPECT_EQ(y, 40);
  ASSERT_TRUE(framebufferPixel(999.99, 699.99, 1000, 700, 2000, 1400, x, y));
  EXPECT_EQ(x, 1999);
  EXPECT_EQ(y, 1399);
  EXPECT_FALSE(framebufferPixel(-1, 5, 1000, 700, 1000, 700, x, y));
  EXPECT_FALSE(framebufferPixel(5, 700, 1000, 700, 1000, 700, x, y));
  EXPECT_FALSE(framebufferPixel(5, 5, 1000, 700, 0, 0, x, y)) << "minimised";
}

TEST_F(ViewerStateTest, TheProbeUsesTheShadingOfTheHalfUnderIt) {
  auto shadingAt = [&](int x) {
    return planFrame(state.scene, state.frameOptions(2000, 10), 2000, 10).regionAt(x, 5)->look.shading;
  };
  state.scene.shading = Shading::Flat;
  EXPECT_EQ(shadingAt(10), Shading::Flat);
  state.view.layout = Layout::Wipe;
  state.view.split = 0.25;
  EXPECT_EQ(shadingAt(499), Shading::Gouraud);
  EXPECT_EQ(shadingAt(500), Shading::Phong);
  state.view.split = 0.0;  // never an empty half
  EXPECT_EQ(shadingAt(0), Shading::Gouraud);
  EXPECT_EQ(shadingAt(1), Shading::Phong);
}

TEST_F(ViewerStateTest, CAndDSwitchTheLayoutsAndBack) {
  state.handle(character('c'), false, false);
  EXPECT_EQ(state.view.layout, Layout::Side);
  state.handle(character('d'), false, false);
  EXPECT_EQ(state.view.layout, Layout::Difference);
  state.handle(character('d'), false, false);
  EXPECT_EQ(state.view.layout, Layout::Side) << "D again: back to the layout before it";
  state.handle(character('c'), false, false);
  EXPECT_EQ(state.view.layout, Layout::Single);
  EXPECT_FALSE(state.unsaved()) << "layouts are view options";
}

TEST_F(ViewerStateTest, InAComparisonGPFSetTheSideUnderThePointer) {
  state.setSceneArea(400, 0, 600, 700);  // beside a panel: halves 400-700 and 700-1000
  state.view.layout = Layout::Side;
  state.handle(CursorEvent{500, 300}, false, false);  // over the left egg
  state.handle(character('f'), false, false);
  EXPECT_EQ(state.view.left, SideShading::Flat);
  EXPECT_EQ(state.view.right, SideShading::Phong);
  EXPECT_EQ(state.scene.shading, Shading::Phong) << "the scene's own shading is not changed unseen";
  EXPECT_FALSE(state.unsaved());
  state.handle(CursorEvent{900, 300}, false, false);  // over the right egg
  state.handle(character('g'), false, false);
  EXPECT_EQ(state.view.left, SideShading::Flat);
  EXPECT_EQ(state.view.right, SideShading::Gouraud);
  state.handle(CursorEvent{100, 300}, false, false);  // over the panel: both sides
  state.handle(character('p'), false, false);
  EXPECT_EQ(state.view.left, SideShading::Phong);
  EXPECT_EQ(state.view.right, SideShading::Phong);
  // In a wipe the divider decides.
  state.view.layout = Layout::Wipe;
  state.view.split = 0.25;  // at x = 550
  state.handle(CursorEvent{560, 300}, false, false);
  state.handle(character('g'), false, false);
  EXPECT_EQ(state.view.left, SideShading::Phong);
  EXPECT_EQ(state.view.right, SideShading::Gouraud);
}

TEST_F(ViewerStateTest, TheSceneAreaGoesToTheFrameInFramebufferPixels) {
  state.setSceneArea(376, 0, 624, 700);
  const FrameOptions o = state.frameOptions(2000, 1400);  // a 2x screen
  EXPECT_EQ(o.sceneArea, (PixelRect{752, 0, 1248, 1400}));
  EXPECT_DOUBLE_EQ(state.dividerX(), 376 + 0.5 * 624);
}

TEST_F(ViewerStateTest, ASmallWindowFoldsThePanelToABarThatHOpens) {
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Whole);
  state.setWindowSize(640, 480);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Bar);
  state.handle(character('h'), false, false);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Whole) << "H opens the bar";
  state.handle(character('h'), false, false);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Hidden);
  state.handle(character('h'), false, false);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Whole) << "opened stays open while small";
  state.setWindowSize(1000, 700);
  state.setWindowSize(640, 480);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Bar) << "folded again the next time";
  state.expandPanel();  // a click on the bar
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Whole);
}

TEST_F(ViewerStateTest, ALessonStartsFromItsExampleScene) {
  // The example scenes as the viewer finds them (app/state/data_paths.hpp): here the build tree's.
  const std::filesystem::path file = exampleScenesDirectory() / "lost-highlight.json";
  ASSERT_TRUE(std::filesystem::is_regular_file(file)) << file;
  Scene expected = loadSceneFile(file.string());
  expected.subdivisions = 8;  // what lesson 4 is about, on top of its example
  state.startLesson(3);
  EXPECT_EQ(state.scene, expected);
  EXPECT_NE(state.scene.lights, defaultScene().lights);
  EXPECT_EQ(state.view.layout, Layout::Side);
  state.startLesson(1);  // a lesson without an example starts from the defaults' lights (dimmed)
  ASSERT_EQ(state.scene.lights.size(), defaultScene().lights.size());
  for (std::size_t k = 0; k < state.scene.lights.size(); ++k) {
    EXPECT_EQ(state.scene.lights[k].azimuth, defaultScene().lights[k].azimuth);
    EXPECT_EQ(state.scene.lights[k].diffuse, 0.7 * defaultScene().lights[k].diffuse);
  }
}

TEST_F(ViewerStateTest, ALessonSetsUpItsSceneAndLeavingItBringsTheOldOneBack) {
  state.scene.material.shininess = 33;  // the user's own edit
  state.view.wireframe = true;
  const Scene mine = state.scene;
  state.startLesson(3);  // Gouraud's lost highlight
  EXPECT_EQ(state.lesson(), 3);
  EXPECT_EQ(state.scene.subdivisions, 8);
  EXPECT_EQ(state.view.layout, Layout::Side);
  EXPECT_FALSE(state.view.wireframe);
  EXPECT_NE(state.windowTitle().find("lesson 4"), std::string::npos) << state.windowTitle();
  state.startLesson(4);  // another lesson keeps the scene from before the first
  state.scene.subdivisions = 40;
  state.leaveLesson();
  EXPECT_EQ(state.lesson(), -1);
  EXPECT_EQ(state.scene, mine);
  EXPECT_TRUE(state.view.wireframe);
  EXPECT_EQ(state.view.layout, Layout::Single);
  EXPECT_TRUE(state.unsaved()) << "the user's own edit is still unsaved";
  for (int k = 0; k < lessonCount(); ++k) {
    state.startLesson(k);
    EXPECT_NE(std::string(lesson(k).title.in(Language::Polish)), lesson(k).title.in(Language::English)) << k;
    // A lesson's scene is a valid scene file.
    EXPECT_EQ(parseScene(sceneToJson(state.scene), "lesson"), state.scene) << k;
  }
}

TEST_F(ViewerStateTest, OFocusesTheOpenFieldAndShowsThePanel) {
  state.view.panelVisible = false;
  state.handle(character('o'), false, false);
  EXPECT_TRUE(state.view.panelVisible);
  EXPECT_TRUE(state.takeOpenFocusRequest());
  EXPECT_FALSE(state.takeOpenFocusRequest());
}

TEST_F(ViewerStateTest, OpeningABadFileKeepsTheSceneAndSaysWhy) {
  const std::string path = ::testing::TempDir() + "eggshade-bad-open.json";
  {
    std::ofstream out(path);
    out << R"({"lights":[{"attenuation":{"linear":-1}}]})";
  }
  state.scene.material.shininess = 33;  // an unsaved edit that must survive
  const Scene before = state.scene;
  const auto error = state.openFile(path);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find(path), std::string::npos) << *error;
  EXPECT_NE(error->find("lights[0].attenuation.linear"), std::string::npos) << *error;
  EXPECT_EQ(error->find('\n'), std::string::npos) << "one line";
  EXPECT_EQ(state.scene, before);
  EXPECT_TRUE(state.unsaved());
  EXPECT_EQ(state.scenePath(), "");
  EXPECT_TRUE(state.recentFiles().empty());
  EXPECT_TRUE(state.openFile(path + ".missing")) << "an unreadable file too";
  EXPECT_EQ(state.scene, before);
  // And a good file is opened.
  {
    std::ofstream out(path);
    out << R"({"material":{"shininess":64}})";
  }
  EXPECT_FALSE(state.openFile(path));
  EXPECT_EQ(state.scene.material.shininess, 64);
  EXPECT_EQ(state.scenePath(), path);
  EXPECT_FALSE(state.unsaved());
  std::remove(path.c_str());
}

TEST_F(ViewerStateTest, OpeningAFifoNeitherBlocksNorChangesTheScene) {
  // open(2) of a FIFO blocks until a writer comes: the viewer's window would freeze (docs/robustness.md,
  // "Robustness rules"). It is refused before it is opened.
  const std::string path = ::testing::TempDir() + "eggshade-open-fifo.json";
  std::remove(path.c_str());
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  state.scene.camera.azimuth = 33;
  const Scene before = state.scene;
  auto opening = std::async(std::launch::async, [&] { return state.openFile(path); });
  if (opening.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    ADD_FAILURE() << "Open of a FIFO blocked";
    const int writer = ::open(path.c_str(), O_WRONLY | O_NONBLOCK);  // lets the reader go on
    if (writer >= 0) ::close(writer);
  }
  const auto error = opening.get();
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("is a FIFO (named pipe), not a regular file"), std::string::npos) << *error;
  EXPECT_EQ(state.scene, before);
  std::remove(path.c_str());
}

TEST(TypedValues, AreCheckedByTheScenesRulesAndRefusedWithTheirMessage) {
  double shininess = 300;
  auto m = acceptEdit("material.shininess", rules::kShininess, shininess, 20);
  ASSERT_TRUE(m);
  EXPECT_EQ(shininess, 20) << "refused: the previous value stays";
  EXPECT_EQ(*m, "material.shininess: must be a number 0-128 (got 300); kept 20");
  double ok = 128;
  EXPECT_FALSE(acceptEdit("material.shininess", rules::kShininess, ok, 20));
  EXPECT_EQ(ok, 128);
  double distance = 0;
  EXPECT_TRUE(acceptEdit("lights[0].distance", rules::kLightDistance, distance, 10));
  EXPECT_EQ(distance, 10);
  double azimuth = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(acceptEdit("camera.azimuth", rules::kAngle, azimuth, -45));
  EXPECT_EQ(azimuth, -45);
}

TEST(TypedValues, SubdivisionsAreEvenAndBounded) {
  for (int typed : {65, 2, 5000, -4}) {
    int n = typed;
    const auto m = acceptSubdivisionsEdit(n, 64);
    ASSERT_TRUE(m) << typed;
    EXPECT_EQ(n, 64) << typed;
    EXPECT_NE(m->find("an even integer 4-2048 (got " + std::to_string(typed) + ")"), std::string::npos) << *m;
  }
  int n = 66;
  EXPECT_FALSE(acceptSubdivisionsEdit(n, 64));
  EXPECT_EQ(n, 66);
}

TEST(TypedValues, ColoursAreNonNegative) {
  Colour c{-1, 0.5, 3};
  const auto m = acceptColourEdit("material.diffuse", c, Colour(1, 1, 1));
  ASSERT_TRUE(m);
  EXPECT_EQ(c, Colour(1, 1, 1));
  EXPECT_NE(m->find("material.diffuse: must be three finite numbers >= 0"), std::string::npos) << *m;
  Colour bright{0, 0.5, 3};  // above 1 is allowed
  EXPECT_FALSE(acceptColourEdit("material.diffuse", bright, Colour(1, 1, 1)));
  EXPECT_EQ(bright, Colour(0, 0.5, 3));
}

TEST(TypedValues, AllZeroOrNegativeAttenuationIsRefused) {
  const Attenuation before{};
  Attenuation a{0, 0, 0};
  const auto m = acceptAttenuationEdit("lights[0].attenuation", a, before);
  ASSERT_TRUE(m);
  EXPECT_EQ(a, before);
  EXPECT_NE(m->find("must not all be zero"), std::string::npos) << *m;
  Attenuation negative{-1, 0.1, 0};
  EXPECT_TRUE(acceptAttenuationEdit("lights[0].attenuation", negative, before));
  EXPECT_EQ(negative, before);
  Attenuation quadraticOnly{0, 0, 0.01};
  EXPECT_FALSE(acceptAttenuationEdit("lights[0].attenuation", quadraticOnly, before));
  EXPECT_EQ(quadraticOnly.quadratic, 0.01);
}

TEST(TypedValues, ValuesThatWouldOverflowTheRenderersFloatsAreRefused) {
  // The scene file's rules (docs/robustness.md), applied to what the panel types.
  Colour c{2e6, 0.5, 1e308};
  const auto colour = acceptColourEdit("material.diffuse", c, Colour(1, 1, 1));
  ASSERT_TRUE(colour);
  EXPECT_EQ(c, Colour(1, 1, 1));
  EXPECT_NE(colour->find("at most 1e6"), std::string::npos) << *colour;
  Colour edge{1e6, 0, 1e6};
  EXPECT_FALSE(acceptColourEdit("material.diffuse", edge, Colour(1, 1, 1)));
  const Attenuation before{};
  Attenuation weak{0, 5e-324, 1e-13};
  const auto tooWeak = acceptAttenuationEdit("lights[0].attenuation", weak, before);
  ASSERT_TRUE(tooWeak);
  EXPECT_EQ(weak, before);
  EXPECT_NE(tooWeak->find("nor all below 1e-12"), std::string::npos) << *tooWeak;
  Attenuation weakest{0, 0, 1e-12};
  EXPECT_FALSE(acceptAttenuationEdit("lights[0].attenuation", weakest, before));
  Attenuation strong{1e7, 0, 0};
  EXPECT_TRUE(acceptAttenuationEdit("lights[0].attenuation", strong, before));
  EXPECT_EQ(strong, before);
  double distance = 1e308;
  const auto far = acceptEdit("lights[1].distance", rules::kLightDistance, distance, 10);
  ASSERT_TRUE(far);
  EXPECT_EQ(distance, 10);
  EXPECT_NE(far->find("at most 1e6"), std::string::npos) << *far;
  double farthest = 1e6;
  EXPECT_FALSE(acceptEdit("lights[1].distance", rules::kLightDistance, farthest, 10));
}

TEST(MaterialPresets, AreValidSceneMaterialsAndStartWithTheReportsDefault) {
  const auto& presets = materialPresets();
  ASSERT_GE(presets.size(), 4u);
  EXPECT_STREQ(presets.front().name, "report default");
  Scene reference = defaultScene();
  EXPECT_TRUE(presets.front().material.shininess == reference.material.shininess);
  for (const MaterialPreset& p : presets) {
    Scene s = defaultScene();
    s.material = p.material;
    // Valid by the scene's rules (the parser checks them), and it survives a scene file round
    // trip, so a saved preset reloads as itself.
    EXPECT_EQ(parseScene(sceneToJson(s), "preset"), s) << p.name;
  }
}

}  // namespace
}  // namespace eggshade
