// The viewer's state logic without a window: input to camera and light changes, capture by the
// panel, selection, dirty tracking, the title's unsaved mark and the range checks; the teaching
// views (terms, solo, probe picks) and Open of a bad file.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <future>
#include <string>

#include "app/viewer_presets.hpp"
#include "app/viewer_state.hpp"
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
    state.clearRedraw();
  }
  void dragBy(MouseButton b, double dx, double dy, bool captured = false) {
    state.handle(press(b, 500, 300), captured, false);
    state.handle(CursorEvent{500 + dx / 2, 300 + dy / 2}, captured, false);
    state.handle(CursorEvent{500 + dx, 300 + dy}, captured, false);
    state.handle(release(b, 500 + dx, 300 + dy), captured, false);
  }
  ViewerState state;
};

TEST_F(ViewerStateTest, StartsCleanWithTheDefaultScene) {
  EXPECT_EQ(state.scene, defaultScene());
  EXPECT_FALSE(state.unsaved());
  EXPECT_FALSE(state.needsRedraw());
  EXPECT_EQ(state.selectedLight(), 0);
  EXPECT_EQ(state.windowTitle(), "eggshade - default scene");
}

TEST_F(ViewerStateTest, LeftDragOrbitsTheCamera) {
  dragBy(MouseButton::Left, 100, 50);
  EXPECT_DOUBLE_EQ(state.scene.camera.azimuth, -100 * controls::kOrbitDegreesPerPoint);
  EXPECT_DOUBLE_EQ(state.scene.camera.elevation, 15 + 50 * controls::kOrbitDegreesPerPoint);
  EXPECT_DOUBLE_EQ(state.scene.camera.distance, 25);
  EXPECT_EQ(state.scene.lights, defaultScene().lights);  // lights stay fixed in the world
  EXPECT_TRUE(state.needsRedraw());
  EXPECT_TRUE(state.unsaved());
  EXPECT_EQ(state.windowTitle(), "eggshade - default scene *");
}

TEST_F(ViewerStateTest, OrbitElevationStaysInsideTheContractRange) {
  dragBy(MouseButton::Left, 0, 10000);
  EXPECT_DOUBLE_EQ(state.scene.camera.elevation, limits::kCameraElevationMax);
  dragBy(MouseButton::Left, 0, -20000);
  EXPECT_DOUBLE_EQ(state.scene.camera.elevation, -limits::kCameraElevationMax);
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
  EXPECT_FALSE(state.needsRedraw());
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

TEST_F(ViewerStateTest, MovesWithoutAPressChangeNothing) {
  state.handle(CursorEvent{10, 10}, false, false);
  state.handle(CursorEvent{900, 600}, false, false);
  EXPECT_EQ(state.scene, defaultScene());
  EXPECT_FALSE(state.needsRedraw());
}

TEST_F(ViewerStateTest, ScrollZoomsWithinTheCameraRange) {
  state.handle(ScrollEvent{0, 1, {}}, false, false);
  EXPECT_DOUBLE_EQ(state.scene.camera.distance, 25 * controls::kZoomPerNotch);
  for (int k = 0; k < 200; ++k) state.handle(ScrollEvent{0, 1, {}}, false, false);
  EXPECT_DOUBLE_EQ(state.scene.camera.distance, limits::kCameraDistanceMin);
  for (int k = 0; k < 400; ++k) state.handle(ScrollEvent{0, -1, {}}, false, false);
  EXPECT_DOUBLE_EQ(state.scene.camera.distance, limits::kCameraDistanceMax);
}

TEST_F(ViewerStateTest, ScrollOverThePanelIsThePanels) {
  state.handle(ScrollEvent{0, 3, {}}, true, false);
  EXPECT_EQ(state.scene, defaultScene());
  EXPECT_FALSE(state.needsRedraw());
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
  EXPECT_DOUBLE_EQ(state.scene.lights[0].elevation, limits::kLightElevationMax);
}

TEST_F(ViewerStateTest, CtrlScrollChangesTheSelectedLightsDistance) {
  ScrollEvent e{0, -1, {}};
  e.mods.ctrl = true;
  state.handle(e, false, false);
  EXPECT_DOUBLE_EQ(state.scene.lights[0].distance, 10 / controls::kZoomPerNotch);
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
  EXPECT_TRUE(state.needsRedraw());
  state.handle(character('f'), false, false);
  EXPECT_EQ(state.scene.shading, Shading::Flat);
  state.handle(character('p'), false, false);
  EXPECT_EQ(state.scene.shading, Shading::Phong);
  for (char c : {'c', 'w', 'n', 'l', 'h'}) state.handle(character(c), false, false);
  EXPECT_TRUE(state.view.compare);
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
  EXPECT_FALSE(state.needsRedraw());
}

TEST_F(ViewerStateTest, CtrlLettersAreNotShortcuts) {
  KeyEvent e = character('g');
  e.mods.ctrl = true;
  state.handle(e, false, false);
  EXPECT_EQ(state.scene.shading, Shading::Phong);
}

TEST_F(ViewerStateTest, EscapeQuitsAndF12AsksForAScreenshot) {
  KeyEvent f12;
  f12.key = Key::F12;
  state.handle(f12, false, false);
  EXPECT_TRUE(state.takeScreenshotRequest());
  EXPECT_FALSE(state.takeScreenshotRequest());
  KeyEvent esc;
  esc.key = Key::Escape;
  state.handle(esc, false, false);
  EXPECT_TRUE(state.quitRequested());
}

TEST_F(ViewerStateTest, EscapeWithUnsavedChangesAsksOnceThenQuits) {
  state.handle(character('g'), false, false);  // an edit: the scene is now unsaved
  ASSERT_TRUE(state.unsaved());
  KeyEvent esc;
  esc.key = Key::Escape;
  state.handle(esc, false, false);
  EXPECT_FALSE(state.quitRequested());
  EXPECT_NE(state.notice().find("unsaved changes"), std::string::npos);
  state.handle(esc, false, false);
  EXPECT_TRUE(state.quitRequested());
}

TEST_F(ViewerStateTest, ResetCameraRestoresTheDefaultCamera) {
  dragBy(MouseButton::Left, 100, 100);
  state.handle(ScrollEvent{0, 2, {}}, false, false);
  state.handle(character('r'), false, false);
  EXPECT_EQ(state.scene.camera, Camera{});
}

TEST_F(ViewerStateTest, DividerDragMovesTheSplitNotTheCamera) {
  state.handle(character('c'), false, false);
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

TEST_F(ViewerStateTest, AnimationTurnsTheLightsOnlyWhenOn) {
  state.animate(1.0);
  EXPECT_EQ(state.scene.lights, defaultScene().lights);
  EXPECT_FALSE(state.needsRedraw());
  state.view.animateLights = true;
  EXPECT_TRUE(state.needsRedraw());  // the one continuous redraw
  state.animate(1.0);
  EXPECT_DOUBLE_EQ(state.scene.lights[0].azimuth, -45 + controls::kAnimationDegreesPerSecond);
  EXPECT_DOUBLE_EQ(state.scene.lights[1].azimuth, 45 + controls::kAnimationDegreesPerSecond);
}

TEST_F(ViewerStateTest, SavingClearsTheUnsavedMarkAndNamesTheFile) {
  state.handle(character('g'), false, false);
  EXPECT_TRUE(state.unsaved());
  state.setSaved("/tmp/some dir/egg.json");
  EXPECT_FALSE(state.unsaved());
  EXPECT_EQ(state.windowTitle(), "eggshade - egg.json");
  EXPECT_EQ(state.recentFiles().front(), "/tmp/some dir/egg.json");
  state.handle(character('p'), false, false);
  EXPECT_EQ(state.windowTitle(), "eggshade - egg.json *");
  state.handle(character('g'), false, false);  // back to the saved state: nothing unsaved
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
  state.setRecentFiles({"a", "b", "c"});
  EXPECT_EQ(state.recentFiles(), (std::vector<std::string>{"a", "b", "c"}));
  state.addRecentFile("c");
  EXPECT_EQ(state.recentFiles(), (std::vector<std::string>{"c", "a", "b"}));
  for (int k = 0; k < 20; ++k) state.addRecentFile("f" + std::to_string(k));
  EXPECT_EQ(state.recentFiles().size(), ViewerState::kMaxRecent);
  EXPECT_EQ(state.recentFiles().front(), "f19");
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
  EXPECT_EQ(state.view.terms, terms::kAll);
  const int expected[] = {terms::kAmbient, terms::kDiffuse, terms::kSpecular, terms::kAll};
  for (int mask : expected) {
    state.clearRedraw();
    state.handle(character('t'), false, false);
    EXPECT_EQ(state.view.terms, mask);
    EXPECT_TRUE(state.needsRedraw());
  }
  EXPECT_STREQ(termsName(terms::kDiffuse), "diffuse");
  EXPECT_STREQ(termsName(terms::kAll), "all");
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
  const Scene drawn = state.drawnScene();
  ASSERT_EQ(drawn.lights.size(), 2u);
  EXPECT_FALSE(drawn.lights[0].enabled);
  EXPECT_TRUE(drawn.lights[1].enabled);
  // The user's scene is untouched: no unsaved mark, the other light still on.
  EXPECT_TRUE(state.scene.lights[0].enabled);
  EXPECT_FALSE(state.unsaved());
  EXPECT_EQ(state.windowTitle(), "eggshade - default scene");
  state.handle(shifted('1'), false, false);
  EXPECT_EQ(state.view.solo, 0) << "another light's solo replaces it";
  state.handle(shifted('1'), false, false);
  EXPECT_EQ(state.view.solo, -1);
  EXPECT_EQ(state.drawnScene(), state.scene);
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

TEST(SoloScene, LeavesADisabledSoloLightOffAndIgnoresBadIndices) {
  Scene s = defaultScene();
  s.lights[1].enabled = false;
  const Scene solo = soloScene(s, 1);
  EXPECT_FALSE(solo.lights[0].enabled);
  EXPECT_FALSE(solo.lights[1].enabled) << "solo shows a light's contribution; it does not switch it on";
  EXPECT_EQ(soloScene(s, -1), s);
  EXPECT_EQ(soloScene(s, 7), s);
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
  state.scene.shading = Shading::Flat;
  EXPECT_EQ(state.shadingAtPixel(10, 2000), Shading::Flat);
  state.view.compare = true;
  state.view.split = 0.25;
  EXPECT_EQ(state.splitPixel(2000), 500);
  EXPECT_EQ(state.shadingAtPixel(499, 2000), Shading::Gouraud);
  EXPECT_EQ(state.shadingAtPixel(500, 2000), Shading::Phong);
  state.view.split = 0.0;  // never an empty half
  EXPECT_EQ(state.splitPixel(2000), 1);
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
  state.scene.camera.azimuth = 33;  // an unsaved edit that must survive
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
  // open(2) of a FIFO blocks until a writer comes: the viewer's window would freeze (README,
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

TEST(RangeChecks, SayWhatTheyChange) {
  double shininess = 300;
  auto m = enforceRange("material.shininess", shininess, 0, 128);
  ASSERT_TRUE(m);
  EXPECT_EQ(shininess, 128);
  EXPECT_NE(m->find("300"), std::string::npos);
  EXPECT_NE(m->find("128"), std::string::npos);
  double ok = 20;
  EXPECT_FALSE(enforceRange("material.shininess", ok, 0, 128));
  EXPECT_EQ(ok, 20);
}

TEST(RangeChecks, SubdivisionsAreEvenAndBounded) {
  int n = 65;
  EXPECT_TRUE(enforceSubdivisions(n));
  EXPECT_EQ(n, 66);
  n = 2;
  EXPECT_TRUE(enforceSubdivisions(n));
  EXPECT_EQ(n, 4);
  n = 5000;
  EXPECT_TRUE(enforceSubdivisions(n));
  EXPECT_EQ(n, 2048);
  n = 64;
  EXPECT_FALSE(enforceSubdivisions(n));
}

TEST(RangeChecks, ColoursAreNonNegative) {
  Colour c{-1, 0.5, 3};
  EXPECT_TRUE(enforceColour("material.diffuse", c));
  EXPECT_EQ(c, Colour(0, 0.5, 3));  // above 1 is allowed
  EXPECT_FALSE(enforceColour("material.diffuse", c));
}

TEST(RangeChecks, AllZeroAttenuationIsUndone) {
  const Attenuation before{};
  Attenuation a{0, 0, 0};
  EXPECT_TRUE(enforceAttenuation("lights[0].attenuation", a, before));
  EXPECT_EQ(a.constant, before.constant);
  Attenuation negative{-1, 0.1, 0};
  EXPECT_TRUE(enforceAttenuation("lights[0].attenuation", negative, before));
  EXPECT_EQ(negative.constant, 0);
  EXPECT_EQ(negative.linear, 0.1);
}

TEST(RangeChecks, ValuesThatWouldOverflowTheRenderersFloatsAreBounded) {
  // The scene file's limits (README, "Robustness rules"), applied to what the panel types.
  Colour c{2e6, 0.5, 1e308};
  const auto colour = enforceColour("material.diffuse", c);
  ASSERT_TRUE(colour);
  EXPECT_EQ(c, Colour(1e6, 0.5, 1e6));
  EXPECT_NE(colour->find("1e6"), std::string::npos) << *colour;
  const Attenuation before{};
  Attenuation weak{0, 5e-324, 1e-13};
  EXPECT_TRUE(enforceAttenuation("lights[0].attenuation", weak, before));
  EXPECT_EQ(weak, before);
  Attenuation strong{1e7, 0, 0};
  EXPECT_TRUE(enforceAttenuation("lights[0].attenuation", strong, before));
  EXPECT_EQ(strong.constant, 1e6);
  Scene s = defaultScene();
  s.lights[1].distance = 1e308;
  EXPECT_FALSE(enforceScene(s).empty());
  EXPECT_EQ(s.lights[1].distance, 1e6);
}

TEST(RangeChecks, TheDefaultSceneNeedsNoChange) {
  Scene s = defaultScene();
  EXPECT_TRUE(enforceScene(s).empty());
  EXPECT_EQ(s, defaultScene());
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
    EXPECT_TRUE(enforceScene(s).empty()) << p.name;
    // A preset survives a scene file round trip, so a saved preset reloads as itself.
    EXPECT_EQ(parseScene(sceneToJson(s), "preset"), s) << p.name;
  }
}

}  // namespace
}  // namespace eggshade
