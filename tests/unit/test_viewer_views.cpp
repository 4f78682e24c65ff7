// The viewer's state's teaching views without a window: the terms (T), solo (Shift+digit), the
// normals view, the probe's picks and its point, and the comparison's layouts and sides (which egg
// G, P and F change, side by side and stacked).
#include <gtest/gtest.h>

#include <string>

#include "app/state/viewer_state.hpp"
#include "core/frame_plan.hpp"
#include "viewer_state_fixture.hpp"

namespace eggshade {
namespace {

TEST_F(ViewerStateTest, TCyclesTheTermsThroughAllFour) {
  EXPECT_EQ(state.view.comparison.terms, kAllTerms);
  const int expected[] = {kAmbientTerm, kDiffuseTerm, kSpecularTerm, kAllTerms};
  for (int mask : expected) {
    start = state.snapshot();
    state.handle(character('t'), false, false);
    EXPECT_EQ(state.view.comparison.terms, mask);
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
  state.view.comparison.layout = Layout::Wipe;
  state.view.split = 0.25;
  EXPECT_EQ(shadingAt(499), Shading::Gouraud);
  EXPECT_EQ(shadingAt(500), Shading::Phong);
  state.view.split = 0.0;  // never an empty half
  EXPECT_EQ(shadingAt(0), Shading::Gouraud);
  EXPECT_EQ(shadingAt(1), Shading::Phong);
}

TEST_F(ViewerStateTest, CAndDSwitchTheLayoutsAndBack) {
  state.handle(character('c'), false, false);
  EXPECT_EQ(state.view.comparison.layout, Layout::Side);
  state.handle(character('d'), false, false);
  EXPECT_EQ(state.view.comparison.layout, Layout::Difference);
  state.handle(character('d'), false, false);
  EXPECT_EQ(state.view.comparison.layout, Layout::Side) << "D again: back to the layout before it";
  state.handle(character('c'), false, false);
  EXPECT_EQ(state.view.comparison.layout, Layout::Single);
  EXPECT_FALSE(state.unsaved()) << "layouts are view options";
}

TEST_F(ViewerStateTest, InAComparisonGPFASetTheSideUnderThePointer) {
  state.setSceneArea(400, 0, 600, 700);  // beside a panel: halves 400-700 and 700-1000
  state.view.comparison.layout = Layout::Side;
  state.handle(CursorEvent{500, 300}, false, false);  // over the left egg
  state.handle(character('f'), false, false);
  EXPECT_EQ(state.view.comparison.left, SideShading::Flat);
  EXPECT_EQ(state.view.comparison.right, SideShading::Phong);
  EXPECT_EQ(state.scene.shading, Shading::Phong) << "the scene's own shading is not changed unseen";
  EXPECT_FALSE(state.unsaved());
  state.handle(CursorEvent{900, 300}, false, false);  // over the right egg
  state.handle(character('g'), false, false);
  EXPECT_EQ(state.view.comparison.left, SideShading::Flat);
  EXPECT_EQ(state.view.comparison.right, SideShading::Gouraud);
  state.handle(character('a'), false, false);  // still over the right egg
  EXPECT_EQ(state.view.comparison.left, SideShading::Flat);
  EXPECT_EQ(state.view.comparison.right, SideShading::Analytic);
  state.handle(CursorEvent{100, 300}, false, false);  // over the panel: both sides
  state.handle(character('p'), false, false);
  EXPECT_EQ(state.view.comparison.left, SideShading::Phong);
  EXPECT_EQ(state.view.comparison.right, SideShading::Phong);
  // In a wipe the divider decides.
  state.view.comparison.layout = Layout::Wipe;
  state.view.split = 0.25;  // at x = 550
  state.handle(CursorEvent{560, 300}, false, false);
  state.handle(character('g'), false, false);
  EXPECT_EQ(state.view.comparison.left, SideShading::Phong);
  EXPECT_EQ(state.view.comparison.right, SideShading::Gouraud);
}

// A tall window: side by side stacks the halves (core/frame_plan.cpp), and the egg under the
// pointer is the upper or the lower one, whatever the pointer's x.
TEST_F(ViewerStateTest, InATallWindowGPFSetTheEggUnderThePointerAboveOrBelow) {
  state.setWindowSize(760, 1040);
  state.setFramebufferSize(1520, 2080);   // a 2x screen
  state.setSceneArea(384, 0, 376, 1040);  // beside the panel
  state.view.comparison.layout = Layout::Side;
  const FramePlan plan = planFrame(state.scene, state.frameOptions(1520, 2080), 1520, 2080);
  ASSERT_EQ(plan.regions.size(), 2u);
  ASSERT_EQ(plan.regions[1].viewport, (PixelRect{768, 1040, 752, 1040})) << "the halves one above the other";
  state.handle(CursorEvent{450, 800}, false, false);  // the lower egg, left of the area's middle
  state.handle(character('f'), false, false);
  EXPECT_EQ(state.view.comparison.left, SideShading::Gouraud);
  EXPECT_EQ(state.view.comparison.right, SideShading::Flat);
  state.handle(CursorEvent{700, 200}, false, false);  // the upper egg, right of the middle
  state.handle(character('p'), false, false);
  EXPECT_EQ(state.view.comparison.left, SideShading::Phong);
  EXPECT_EQ(state.view.comparison.right, SideShading::Flat);
  state.handle(CursorEvent{100, 500}, false, false);  // over the panel: both
  state.handle(character('g'), false, false);
  EXPECT_EQ(state.view.comparison.left, SideShading::Gouraud);
  EXPECT_EQ(state.view.comparison.right, SideShading::Gouraud);
  // The difference view is one picture of both sides.
  state.view.comparison.layout = Layout::Difference;
  state.handle(CursorEvent{450, 800}, false, false);
  state.handle(character('f'), false, false);
  EXPECT_EQ(state.view.comparison.left, SideShading::Flat);
  EXPECT_EQ(state.view.comparison.right, SideShading::Flat);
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
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Bar) << "H folds it again";
  state.handle(character('h'), false, false);
  state.setWindowSize(600, 400);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Whole) << "opened stays open while small";
  // Hidden by ?panel=0 (the page) or the View menu's Panel: H shows the panel as it was.
  state.view.panelVisible = false;
  state.handle(character('h'), false, false);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Whole);
  state.setWindowSize(1000, 700);
  state.setWindowSize(640, 480);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Bar) << "folded again the next time";
  state.expandPanel();  // a click on the bar
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Whole);
}

TEST_F(ViewerStateTest, SmallIsDecidedInThePanelsUnits) {
  // A phone: 390×844 CSS pixels at a device pixel ratio of 3 are 1170×2532 canvas pixels.
  state.setScreenScale(3);
  state.setWindowSize(1170, 2532);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Bar);
  // A desktop window of the same pixels at 1×: room for the whole panel.
  state.setScreenScale(1);
  state.setWindowSize(1170, 2532);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Whole);
  // A large window at a 2× screen: still large.
  state.setScreenScale(2);
  state.setWindowSize(2560, 1600);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Whole);
}

TEST_F(ViewerStateTest, APortraitPhoneOpensThePanelAsASheetThatHFoldsAgain) {
  state.setScreenScale(3);
  state.setWindowSize(1170, 2532);  // upright
  ASSERT_EQ(state.panelMode(), ViewerState::PanelMode::Bar);
  state.run(Action::Panel);  // the page's Panel button, or H
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Sheet);
  state.setWindowSize(2532, 1170);  // turned on its side: small, wider than tall
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Whole);
  state.setWindowSize(1170, 2532);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Sheet);
  state.run(Action::Panel);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Bar);
  // A tablet upright (768×1024 CSS pixels at 2×) has room for the whole panel beside the eggs.
  state.setScreenScale(2);
  state.setWindowSize(1536, 2048);
  EXPECT_EQ(state.panelMode(), ViewerState::PanelMode::Whole);
}

// The intensity slice's line (docs/viewer.md "Teaching tools"): a Shift+drag draws it in shares of
// the view it starts in, never orbits and changes nothing saved; a Shift+click is the row through
// the point; with the slice tool a plain drag draws it.
TEST_F(ViewerStateTest, ShiftDragDrawsTheSliceLineAndDoesNotOrbit) {
  const Camera before = state.scene.camera;
  MouseButtonEvent down = press(MouseButton::Left, 460, 350);
  down.mods.shift = true;
  state.handle(down, false, false);
  state.handle(CursorEvent{500, 355}, false, false);
  state.handle(CursorEvent{620, 360}, false, false);
  state.handle(release(MouseButton::Left, 620, 360), false, false);
  EXPECT_EQ(state.scene.camera, before);
  ASSERT_TRUE(state.sliceLine());
  EXPECT_TRUE(state.view.slice);
  EXPECT_NEAR(state.sliceLine()->from.x, 460.5 / 1000, 1e-9);
  EXPECT_NEAR(state.sliceLine()->from.y, 350.5 / 700, 1e-9);
  EXPECT_NEAR(state.sliceLine()->to.x, 620.5 / 1000, 1e-9);
  EXPECT_NEAR(state.sliceLine()->to.y, 360.5 / 700, 1e-9);
  EXPECT_FALSE(state.unsaved());
  EXPECT_TRUE(pictureChanged());
  // In the view's pixels, ends at pixel centres.
  const SliceLine line = lineInViewport(*state.sliceLine(), {0, 0, 1000, 700});
  EXPECT_EQ(line, (SliceLine{{460, 350}, {620, 360}}));

  down.x = 300, down.y = 400;
  state.handle(down, false, false);
  state.handle(release(MouseButton::Left, 300, 400), false, false);
  ASSERT_TRUE(state.sliceLine());
  EXPECT_EQ(state.sliceLine()->from, glm::dvec2(0, 400.5 / 700));
  EXPECT_EQ(state.sliceLine()->to, glm::dvec2(1, 400.5 / 700));

  // A plain drag orbits, until the slice tool is on.
  state.clearSliceLine();
  dragBy(MouseButton::Left, 40, 0);
  EXPECT_FALSE(state.sliceLine());
  EXPECT_NE(state.scene.camera, before);
  const Camera orbited = state.scene.camera;
  state.view.sliceTool = true;
  dragBy(MouseButton::Left, 40, 0);
  EXPECT_TRUE(state.sliceLine());
  EXPECT_EQ(state.scene.camera, orbited);
  // Pressed on the panel, nothing.
  state.clearSliceLine();
  dragBy(MouseButton::Left, 40, 0, true);
  EXPECT_FALSE(state.sliceLine());
}

// A line drawn on the right egg stays on it when the window's size changes (it is kept in shares
// of that egg's view), and is shown on the one egg left when the layout becomes a single view.
TEST_F(ViewerStateTest, TheSliceLineFollowsItsEggThroughResizesAndLayouts) {
  state.view.comparison.layout = Layout::Side;
  MouseButtonEvent down = press(MouseButton::Left, 750, 350);
  down.mods.shift = true;
  state.handle(down, false, false);
  state.handle(CursorEvent{900, 350}, false, false);
  state.handle(release(MouseButton::Left, 900, 350), false, false);
  ASSERT_TRUE(state.sliceLine());
  EXPECT_EQ(state.sliceLine()->region, 1u);
  const auto planOf = [&](int w, int h) {
    return planFrame(state.drawnScene(), state.frameOptions(w, h), w, h);
  };
  const FramePlan before = planOf(1000, 700);
  const SliceLine first = lineInViewport(*state.sliceLine(), before.regions[1].viewport);
  state.setWindowSize(2000, 1400);
  const FramePlan bigger = planOf(2000, 1400);
  const SliceLine doubled = lineInViewport(*state.sliceLine(), bigger.regions[1].viewport);
  EXPECT_NEAR(doubled.from.x, 2 * first.from.x, 1.0);
  EXPECT_NEAR(doubled.to.x, 2 * first.to.x, 1.0);
  EXPECT_EQ(sliceRegion(bigger, state.sliceLine()), 1u);
  state.view.comparison.layout = Layout::Single;
  EXPECT_EQ(sliceRegion(planOf(2000, 1400), state.sliceLine()), 0u);
}

}  // namespace
}  // namespace eggshade
