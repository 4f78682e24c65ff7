// The frame plan: regions, cameras and the lighting inputs every drawing and explaining part
// reads; the lights drawn (enabled, packed, solo applied) decided in one place.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <glm/matrix.hpp>
#include <iterator>

#include "core/egg.hpp"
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
  o.comparison.layout = Layout::Wipe;
  o.comparison.left = SideShading::Flat;
  o.comparison.right = SideShading::Gouraud;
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
  o.comparison.layout = Layout::Side;
  o.comparison.right = SideShading::Reference;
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

// A tall, narrow area (a window standing on end): the egg fits across the width of a half height,
// not across half the width, so the halves stand one above the other, and the region under a
// pixel is the upper or the lower one whatever its x.
TEST(FramePlan, SideBySideInATallAreaStacksTheHalvesAndRegionAtFollowsThem) {
  FrameOptions o;
  o.comparison.layout = Layout::Side;
  o.comparison.left = SideShading::Flat;
  o.comparison.right = SideShading::Gouraud;
  o.sceneArea = {100, 0, 600, 1200};  // beside a 100-pixel panel
  const Scene scene = defaultScene();
  ASSERT_FALSE(sideBySideFits(scene.camera, o.sceneArea));
  ASSERT_TRUE(stackedFits(scene.camera, o.sceneArea));
  const FramePlan plan = planFrame(scene, o, 700, 1200);
  ASSERT_EQ(plan.regions.size(), 2u);
  const ViewRegion &upper = plan.regions[0], &lower = plan.regions[1];
  EXPECT_EQ(upper.viewport, (PixelRect{100, 0, 600, 600}));
  EXPECT_EQ(lower.viewport, (PixelRect{100, 600, 600, 600}));
  EXPECT_EQ(upper.scissor, (PixelRect{0, 0, 700, 600})) << "the upper region owns what is above the middle";
  EXPECT_EQ(lower.scissor, (PixelRect{0, 600, 700, 600}));
  EXPECT_EQ(upper.camera.projection, viewProjection(scene.camera, 600, 600).projection);
  // Left of the middle column and right of it, in each half: the half decides, not x.
  EXPECT_EQ(plan.regionAt(200, 300), &upper);
  EXPECT_EQ(plan.regionAt(650, 300), &upper);
  EXPECT_EQ(plan.regionAt(200, 900), &lower);
  EXPECT_EQ(plan.regionAt(650, 900), &lower);
  EXPECT_EQ(plan.regionAt(400, 599), &upper);
  EXPECT_EQ(plan.regionAt(400, 600), &lower);
  EXPECT_EQ(plan.regionAt(650, 900)->look.shading, Shading::Gouraud);
  EXPECT_EQ(plan.regionAt(200, 300)->look.shading, Shading::Flat);
  EXPECT_FALSE(upper.shows(50, 300)) << "nothing of the egg under the panel";
  // The same area a little wider than tall is side by side again.
  o.sceneArea = {100, 0, 1000, 800};
  const FramePlan wide = planFrame(scene, o, 1100, 800);
  EXPECT_EQ(wide.regionAt(650, 700), &wide.regions[1]);
  EXPECT_EQ(wide.regionAt(550, 700), &wide.regions[0]);
}

TEST(FramePlan, TheDifferenceIsOneRegionComparingTwoLooks) {
  FrameOptions o;
  o.comparison.layout = Layout::Difference;
  o.comparison.left = SideShading::Gouraud;
  o.comparison.right = SideShading::Reference;
  o.comparison.diffGain = 99;  // kept in range: the command line and the panel only give 1-32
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
  // The sides that are the scene's shadings have that shading's names, written once.
  for (const ShadingName& n : kShadingNames) {
    const SideShading side = sideOf(n.shading);
    EXPECT_STREQ(toString(side), n.key);
    EXPECT_STREQ(displayName(side), n.name);
    EXPECT_EQ(lookOf(side, defaultScene()).shading, n.shading);
    EXPECT_FALSE(lookOf(side, defaultScene()).reference);
  }
  EXPECT_EQ(sideOf(Shading::Flat), SideShading::Flat);
  EXPECT_EQ(sideOf(Shading::Analytic), SideShading::Analytic);
  EXPECT_EQ(lookOf(SideShading::Reference, defaultScene()).shading, Shading::Phong);
}

// A comparison side: a shading, optionally "/" and its own specular model (docs/command-line.md).
TEST(FramePlan, ComparisonSidesNameAShadingAndOptionallyASpecularModel) {
  ComparisonSide side;
  ASSERT_TRUE(parseComparisonSide("phong/blinn", side));
  EXPECT_EQ(side, ComparisonSide(SideShading::Phong, SpecularModel::Blinn));
  ASSERT_TRUE(parseComparisonSide("reference/phong", side));
  EXPECT_EQ(side, ComparisonSide(SideShading::Reference, SpecularModel::Phong));
  ASSERT_TRUE(parseComparisonSide("analytic/phong", side));
  EXPECT_EQ(side, ComparisonSide(SideShading::Analytic, SpecularModel::Phong));
  ASSERT_TRUE(parseComparisonSide("gouraud", side));
  EXPECT_EQ(side, ComparisonSide(SideShading::Gouraud));
  for (const char* bad : {"phong/", "phong/gouraud", "/blinn", "blinn", "phong/blinn/phong", "Phong"})
    EXPECT_FALSE(parseComparisonSide(bad, side)) << bad;
  EXPECT_EQ(side, ComparisonSide(SideShading::Gouraud));  // a refused side leaves it
  for (const std::string& key : comparisonSideKeys()) {
    ASSERT_TRUE(parseComparisonSide(key, side)) << key;
    EXPECT_EQ(toString(side), key);
  }
  EXPECT_EQ(comparisonSideKeys().size(), 3 * std::size(kSideShadingNames));  // alone, /blinn, /phong
  // Without its own model a side is lit with the scene's; with one, with that.
  Scene scene = defaultScene();
  scene.specularModel = SpecularModel::Phong;
  EXPECT_EQ(lookOf(SideShading::Gouraud, scene).specular, SpecularModel::Phong);
  EXPECT_EQ(lookOf({SideShading::Phong, SpecularModel::Blinn}, scene).specular, SpecularModel::Blinn);
  FrameOptions o;
  o.comparison.layout = Layout::Side;
  o.comparison.left = {SideShading::Phong, SpecularModel::Blinn};
  o.comparison.right = {SideShading::Phong, SpecularModel::Phong};
  const FramePlan plan = planFrame(scene, o, 640, 400);
  ASSERT_EQ(plan.regions.size(), 2u);
  EXPECT_EQ(plan.regions[0].look.specular, SpecularModel::Blinn);
  EXPECT_EQ(plan.regions[1].look.specular, SpecularModel::Phong);
  EXPECT_EQ(plan.regions[0].look.shading, Shading::Phong);
}

TEST(FramePlan, PlansCompareByWhatTheyShow) {
  const Scene scene = defaultScene();
  const FramePlan a = planFrame(scene, {}, 320, 200);
  EXPECT_EQ(a, planFrame(scene, {}, 320, 200));
  Scene moved = scene;
  moved.lights[1].azimuth += 1;
  EXPECT_NE(a, planFrame(moved, {}, 320, 200));
  FrameOptions terms;
  terms.comparison.terms = kDiffuseTerm;
  EXPECT_NE(a, planFrame(scene, terms, 320, 200));
  EXPECT_NE(a, planFrame(scene, {}, 321, 200));
}

TEST(FramePlan, RegionRaysGoThroughTheRegionsCamera) {
  const FramePlan plan = planFrame(defaultScene(), {}, 400, 300);
  const Ray centre = regionRay(plan.regions[0], 200, 150);
  // The pixel right of the centre: the ray points almost at the origin.
  EXPECT_NEAR(glm::length(glm::cross(centre.direction, glm::normalize(-centre.origin))), 0, 1e-2);
}

// The pixel a world point falls on through the region's camera.
glm::dvec2 onScreen(const ViewRegion& r, const glm::dvec3& p) {
  const glm::dvec4 clip = r.camera.projection * r.camera.view * glm::dvec4(p, 1.0);
  return {r.viewport.x + (clip.x / clip.w * 0.5 + 0.5) * r.viewport.width,
          r.viewport.y + (0.5 - clip.y / clip.w * 0.5) * r.viewport.height};
}

TEST(FramePlan, ASpheresBoxHoldsItsOutlineAndLittleMore) {
  // Spheres near and far, centred and off to a side, seen from several cameras: every point of
  // the surface lies in the box, and the box is at most the 2-pixel margin (and a pixel of
  // rounding) larger than the points' own extent.
  for (double camDistance : {12.0, 25.0, 60.0})
    for (double azimuth : {0.0, 40.0, 135.0}) {
      Scene scene = defaultScene();
      scene.camera.distance = camDistance;
      scene.camera.azimuth = azimuth;
      const FramePlan plan = planFrame(scene, {}, 900, 600);
      const ViewRegion& r = plan.regions[0];
      for (const glm::dvec3& centre : {glm::dvec3(0), glm::dvec3(4, 2, -3), glm::dvec3(-6, -1, 2)})
        for (double radius : {0.3, 5.5}) {
          const PixelRect box = sphereBox(r, centre, radius);
          double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
          for (int i = 0; i <= 90; ++i)
            for (int j = 0; j < 180; ++j) {
              const double polar = glm::pi<double>() * i / 90, around = 2 * glm::pi<double>() * j / 180;
              const glm::dvec3 p =
                  centre + radius * glm::dvec3(std::sin(polar) * std::cos(around), std::cos(polar),
                                               std::sin(polar) * std::sin(around));
              const glm::dvec2 s = onScreen(r, p);
              x0 = std::min(x0, s.x), y0 = std::min(y0, s.y), x1 = std::max(x1, s.x), y1 = std::max(y1, s.y);
            }
          SCOPED_TRACE(testing::Message()
                       << "camera " << camDistance << " at " << azimuth << ", radius " << radius);
          // Clipped to the region, as the box is.
          x0 = std::max(x0, 0.0), y0 = std::max(y0, 0.0), x1 = std::min(x1, 900.0), y1 = std::min(y1, 600.0);
          if (x1 <= x0 || y1 <= y0) continue;
          EXPECT_LE(box.x, x0);
          EXPECT_LE(box.y, y0);
          EXPECT_GE(box.x + box.width, x1);
          EXPECT_GE(box.y + box.height, y1);
          EXPECT_GE(box.x, std::max(0.0, x0 - 4));
          EXPECT_GE(box.y, std::max(0.0, y0 - 4));
          EXPECT_LE(box.x + box.width, std::min(900.0, x1 + 4));
          EXPECT_LE(box.y + box.height, std::min(600.0, y1 + 4));
        }
    }
}

TEST(FramePlan, TheEggsCapsuleHoldsItAndItsBoxIsTighterThanTheSpheres) {
  const EggCapsule c = eggBoundingCapsule(0);
  // The surface, sampled more finely than the capsule was fitted, lies inside it.
  for (const glm::dvec3& p : eggSurfaceSamples(300)) {
    const double along = std::max(0.0, std::abs(p.y) - c.halfLength);
    ASSERT_LE(std::hypot(std::hypot(p.x, p.z), along), c.radius) << p.x << " " << p.y << " " << p.z;
  }
  EXPECT_LT(c.radius, 4.0) << "the widest ring is about 3.5";
  EXPECT_NEAR(eggBoundingCapsule(0.4).radius, c.radius + 0.4, 1e-12);
  // Every projected surface point (and the normals' tips) falls in the box, from several cameras,
  // and the box is well inside the bounding sphere's.
  const std::vector<glm::dvec3> samples = eggSurfaceSamples(120);
  for (double azimuth : {0.0, 60.0, 200.0})
    for (double elevation : {-70.0, 0.0, 35.0}) {
      Scene scene = defaultScene();
      scene.camera.azimuth = azimuth;
      scene.camera.elevation = elevation;
      const FramePlan plan = planFrame(scene, {}, 900, 600);
      const ViewRegion& r = plan.regions[0];
      const PixelRect box = eggBox(r, 0.4), sphere = sphereBox(r, glm::dvec3(0), kEggBoundingRadius + 0.4);
      for (std::size_t k = 0; k < samples.size(); ++k) {
        const double u = double(k / 120) / 120, v = double(k % 120) / 120;
        for (double out : {0.0, 0.4}) {
          const glm::dvec2 s = onScreen(r, samples[k] + out * eggNormal(u, v));
          ASSERT_TRUE(box.contains(static_cast<int>(s.x), static_cast<int>(s.y)))
              << "azimuth " << azimuth << " elevation " << elevation;
        }
      }
      EXPECT_LT(double(box.width) * box.height, 0.8 * double(sphere.width) * sphere.height);
    }
}

TEST(FramePlan, ASphereAroundTheEyeCoversTheRegion) {
  Scene scene = defaultScene();
  const FramePlan plan = planFrame(scene, {}, 320, 200);
  const ViewRegion& r = plan.regions[0];
  const glm::dvec3 eye = glm::dvec3(glm::inverse(r.camera.view) * glm::dvec4(0, 0, 0, 1));
  EXPECT_EQ(sphereBox(r, eye, 1.0), (PixelRect{0, 0, 320, 200}));
  EXPECT_EQ(sphereBox(r, eye + glm::dvec3(0.5, 0, 0), 1.0), (PixelRect{0, 0, 320, 200}));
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
