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
  EXPECT_EQ(r.shading, scene.shading);
  EXPECT_EQ(r.camera.eye, viewProjection(scene.camera, 640, 400).eye);
  EXPECT_EQ(plan.subdivisions, scene.subdivisions);
  EXPECT_EQ(plan.background, scene.background);
  EXPECT_EQ(plan.regionAt(639, 399), &r);
  EXPECT_EQ(plan.regionAt(640, 10), nullptr);
  EXPECT_EQ(plan.regionAt(-1, 10), nullptr);
}

TEST(FramePlan, AWipeSplitsTheTargetWithOneCamera) {
  FrameOptions o;
  o.wipe = true;
  o.left = Shading::Flat;
  o.right = Shading::Gouraud;
  o.wipeSplit = 0.25;
  const FramePlan plan = planFrame(defaultScene(), o, 2000, 100);
  ASSERT_EQ(plan.regions.size(), 2u);
  EXPECT_EQ(plan.regions[0].scissor, (PixelRect{0, 0, 500, 100}));
  EXPECT_EQ(plan.regions[1].scissor, (PixelRect{500, 0, 1500, 100}));
  EXPECT_EQ(plan.regions[0].viewport, plan.regions[1].viewport) << "one camera over both parts";
  EXPECT_EQ(plan.regionAt(499, 0)->shading, Shading::Flat);
  EXPECT_EQ(plan.regionAt(500, 0)->shading, Shading::Gouraud);
  EXPECT_EQ(wipeColumn(0.0, 2000), 1) << "never an empty part";
  EXPECT_EQ(wipeColumn(1.0, 2000), 1999);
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
