// The frame plan: regions, cameras and the lighting inputs every drawing and explaining part
// reads; the lights drawn (enabled, packed, solo applied) decided in one place.
#include <gtest/gtest.h>

#include "core/frame_plan.hpp"
#include "core/lighting.hpp"

namespace eggshade {
namespace {

TEST(FramePlan, ASingleViewIsOneRegionOverTheWholeTarget) {
  const Scene scene = defaultScene();
  const FramePlan plan = planFrame(scene, {}, 640, 400);
  ASSERT_EQ(plan.regions.size(), 1u);
  const ViewRegion& r = plan.regions[0];
  EXPECT_EQ(r.scissor, (PixelRect{0, 0, 640, 400}));
  EXPECT_EQ(r.viewport, r.scissor);
  EXPECT_EQ(r.look.shading, scene.shading);
  EXPECT_EQ(r.look.subdivisions, scene.subdivisions);
  EXPECT_FALSE(r.look.reference);
  EXPECT_EQ(r.camera.eye, viewProjection(scene.camera, 640, 400).eye);
  EXPECT_EQ(plan.subdivisions, scene.subdivisions);
  EXPECT_EQ(plan.background, scene.background);
  EXPECT_EQ(plan.regionAt(639, 399), &r);
  EXPECT_EQ(plan.regionAt(640, 10), nullptr);
  EXPECT_EQ(plan.regionAt(-1, 10), nullptr);
}

TEST(FramePlan, AWipeSplitsTheTargetWithOneCamera) {
  FrameOptions o;
  o.layout = Layout::Wipe;
  o.left = SideShading::Flat;
  o.right = SideShading::Gouraud;
  o.wipeSplit = 0.25;
  const FramePlan plan = planFrame(defaultScene(), o, 2000, 100);
  ASSERT_EQ(plan.regions.size(), 2u);
  EXPECT_EQ(plan.regions[0].scissor, (PixelRect{0, 0, 500, 100}));
  EXPECT_EQ(plan.regions[1].scissor, (PixelRect{500, 0, 1500, 100}));
  EXPECT_EQ(plan.regions[0].viewport, plan.regions[1].viewport) << "one camera over both parts";
  EXPECT_EQ(plan.regions[0].camera.projection, plan.regions[1].camera.projection);
  EXPECT_EQ(plan.regionAt(499, 0)->look.shading, Shading::Flat);
  EXPECT_EQ(plan.regionAt(500, 0)->look.shading, Shading::Gouraud);
  const PixelRect whole{0, 0, 2000, 100};
  EXPECT_EQ(wipeColumn(0.0, whole), 1) << "never an empty part";
  EXPECT_EQ(wipeColumn(1.0, whole), 1999);
  EXPECT_EQ(wipeColumn(0.5, PixelRect{400, 0, 1000, 100}), 900) << "a share of the scene area";
}

TEST(FramePlan, SideBySideFramesAWholeEggInEachHalfOfTheSceneArea) {
  FrameOptions o;
  o.layout = Layout::Side;
  o.right = SideShading::Reference;
  o.sceneArea = {400, 0, 1200, 800};  // beside a 400-pixel panel
  const Scene scene = defaultScene();
  const FramePlan plan = planFrame(scene, o, 1600, 800);
  ASSERT_EQ(plan.regions.size(), 2u);
  const ViewRegion &left = plan.regions[0], &right = plan.regions[1];
  EXPECT_EQ(left.viewport, (PixelRect{400, 0, 600, 800}));
  EXPECT_EQ(right.viewport, (PixelRect{1000, 0, 600, 800}));
  EXPECT_EQ(left.scissor, (PixelRect{0, 0, 1000, 800})) << "the left region owns what is under the panel";
  EXPECT_EQ(right.scissor, (PixelRect{1000, 0, 600, 800}));
  // Each half is the image `render` makes at the half's size: the same camera and aspect.
  const ViewProjection half = viewProjection(scene.camera, 600, 800);
  EXPECT_EQ(left.camera.projection, half.projection);
  EXPECT_EQ(right.camera.view, half.view);
  EXPECT_EQ(left.look.shading, Shading::Gouraud);
  EXPECT_EQ(left.look.subdivisions, scene.subdivisions);
  EXPECT_TRUE(right.look.reference);
  EXPECT_EQ(right.look.shading, Shading::Phong);
  EXPECT_EQ(right.look.subdivisions, kReferenceSubdivisions);
  EXPECT_FALSE(left.shows(100, 400)) << "nothing of the egg under the panel";
  EXPECT_TRUE(left.shows(700, 400));
}

TEST(FramePlan, TheDifferenceIsOneRegionComparingTwoLooks) {
  FrameOptions o;
  o.layout = Layout::Difference;
  o.left = SideShading::Gouraud;
  o.right = SideShading::Reference;
  o.diffGain = 99;  // kept in range: the command line and the panel only give 1-32
  const FramePlan plan = planFrame(defaultScene(), o, 640, 400);
  ASSERT_EQ(plan.regions.size(), 1u);
  EXPECT_TRUE(plan.regions[0].difference);
  EXPECT_EQ(plan.regions[0].look.shading, Shading::Gouraud);
  EXPECT_TRUE(plan.regions[0].compared.reference);
  EXPECT_EQ(plan.regions[0].gain, kMaxDiffGain);
}

TEST(FramePlan, LayoutAndSideNamesRoundTrip) {
  for (const LayoutName& n : kLayoutNames) {
    Layout parsed = Layout::Single;
    ASSERT_TRUE(parseLayout(n.key, parsed));
    EXPECT_EQ(parsed, n.layout);
    EXPECT_STREQ(toString(n.layout), n.key);
  }
  for (const SideShadingName& n : kSideShadingNames) {
    SideShading parsed = SideShading::Phong;
    ASSERT_TRUE(parseSideShading(n.key, parsed));
    EXPECT_EQ(parsed, n.side);
  }
  Layout unused;
  EXPECT_FALSE(parseLayout("split", unused));
  EXPECT_EQ(sideOf(Shading::Flat), SideShading::Flat);
}

TEST(FramePlan, PlansCompareByWhatTheyShow) {
  const Scene scene = defaultScene();
  const FramePlan a = planFrame(scene, {}, 320, 200);
  EXPECT_EQ(a, planFrame(scene, {}, 320, 200));
  Scene moved = scene;
  moved.lights[1].azimuth += 1;
  EXPECT_NE(a, planFrame(moved, {}, 320, 200));
  FrameOptions terms;
  terms.terms = kDiffuseTerm;
  EXPECT_NE(a, planFrame(scene, terms, 320, 200));
  EXPECT_NE(a, planFrame(scene, {}, 321, 200));
}

TEST(FramePlan, RegionRaysGoThroughTheRegionsCamera) {
  const FramePlan plan = planFrame(defaultScene(), {}, 400, 300);
  const Ray centre = regionRay(plan.regions[0], 200, 150);
  // The pixel right of the centre: the ray points almost at the origin.
  EXPECT_NEAR(glm::length(glm::cross(centre.direction, glm::normalize(-centre.origin))), 0, 1e-2);
}

TEST(LightingInputs, PackTheEnabledLightsInSceneOrder) {
  Scene s = defaultScene();
  s.lights.push_back(defaultLight(2));
  s.lights[0].enabled = false;
  const LightingInputs in = lightingInputs(s, kDiffuseTerm);
  ASSERT_EQ(in.lights.size(), 2u);
  EXPECT_EQ(in.lights[0].sceneIndex, 1);
  EXPECT_EQ(in.lights[1].sceneIndex, 2);
  EXPECT_EQ(in.lights[0].position, lightPosition(s.lights[1]));
  EXPECT_EQ(in.terms, kDiffuseTerm);
  EXPECT_EQ(in.globalAmbient, s.globalAmbient);
  EXPECT_EQ(in.specularModel, s.specularModel);
}

TEST(LightingInputs, SoloDrawsOneLightAndLeavesADisabledOneOff) {
  Scene s = defaultScene();
  const LightingInputs solo = lightingInputs(s, kAllTerms, 1);
  ASSERT_EQ(solo.lights.size(), 1u);
  EXPECT_EQ(solo.lights[0].sceneIndex, 1);
  s.lights[1].enabled = false;
  EXPECT_TRUE(lightingInputs(s, kAllTerms, 1).lights.empty())
      << "solo shows a light's contribution; it does not switch it on";
  EXPECT_EQ(lightingInputs(s, kAllTerms, -1), lightingInputs(s));
  EXPECT_EQ(lightingInputs(s, kAllTerms, 7), lightingInputs(s)) << "a solo of no light is no solo";
}

}  // namespace
}  // namespace eggshade
