// Light markers on screen: the arrow at a view's edge (none for a marker that shows, the right way
// for a light behind the eye, a wipe's halves as one view), picking, and the markers' size.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "core/camera.hpp"
#include "core/light_markers.hpp"

namespace eggshade {
namespace {

constexpr int kWidth = 800, kHeight = 600;

ViewProjection defaultCamera() { return viewProjection(defaultScene().camera, kWidth, kHeight); }

// The eye's right and up in world space (the camera looks at the origin).
glm::dvec3 eyeRight(const ViewProjection& c) {
  return glm::normalize(glm::cross(-c.eye, glm::dvec3(0, 1, 0)));
}
glm::dvec3 eyeUp(const ViewProjection& c) { return glm::normalize(glm::cross(eyeRight(c), -c.eye)); }

TEST(LightMarkers, NoArrowForALightWhoseMarkerShows) {
  const ViewProjection camera = defaultCamera();
  const PixelRect whole{0, 0, kWidth, kHeight};
  EXPECT_FALSE(edgeArrow(camera, whole, whole, glm::dvec3(6, 3, 0), 10));
}

TEST(LightMarkers, AnArrowPointsToALightOutOfViewInFront) {
  const ViewProjection camera = defaultCamera();
  const PixelRect whole{0, 0, kWidth, kHeight};
  // Far to the right of the egg, in front of the eye.
  const auto arrow = edgeArrow(camera, whole, whole, 60.0 * eyeRight(camera), 10);
  ASSERT_TRUE(arrow);
  EXPECT_GT(arrow->direction.x, 0.99);
  EXPECT_NEAR(arrow->tip.x, kWidth - 10, 1e-6);  // at the right edge, inset
  EXPECT_NEAR(glm::length(arrow->direction), 1, 1e-12);
}

TEST(LightMarkers, AnArrowForALightBehindTheEyePointsToItsSide) {
  const ViewProjection camera = defaultCamera();
  const PixelRect whole{0, 0, kWidth, kHeight};
  // Behind the eye, to its upper left: the arrow points up and left (y grows downwards), not to
  // the lower right where the perspective divide mirrors it.
  const glm::dvec3 behind = 1.5 * camera.eye - 5.0 * eyeRight(camera) + 5.0 * eyeUp(camera);
  const auto arrow = edgeArrow(camera, whole, whole, behind, 10);
  ASSERT_TRUE(arrow);
  EXPECT_LT(arrow->direction.x, -0.3);
  EXPECT_LT(arrow->direction.y, -0.3);
  EXPECT_LT(arrow->tip.x, kWidth / 2.0);
  EXPECT_LT(arrow->tip.y, kHeight / 2.0);
  // Behind and to the lower right: the other way.
  const glm::dvec3 lowerRight = 1.5 * camera.eye + 5.0 * eyeRight(camera) - 2.0 * eyeUp(camera);
  const auto other = edgeArrow(camera, whole, whole, lowerRight, 10);
  ASSERT_TRUE(other);
  EXPECT_GT(other->direction.x, 0.5);
  EXPECT_GT(other->direction.y, 0.1);
}

TEST(LightMarkers, AWipeShowsTheMarkersOfBothHalvesWithoutArrows) {
  FrameOptions o;
  o.comparison.layout = Layout::Wipe;
  Scene scene = defaultScene();
  const FramePlan plan = planFrame(scene, o, kWidth, kHeight);
  ASSERT_EQ(plan.regions.size(), 2u);
  // Both default lights show; each in the half that owns its pixel.
  const std::vector<MarkerSpot> spots = markerSpots(plan);
  ASSERT_EQ(spots.size(), plan.lighting.lights.size());
  for (const MarkerSpot& spot : spots) {
    const ViewRegion& r = plan.regions[spot.region];
    EXPECT_TRUE(r.shows(int(spot.centre.x), int(spot.centre.y)));
    // The viewport (both halves) shows it: no arrow.
    EXPECT_FALSE(edgeArrow(r.camera, r.viewport, r.viewport,
                           plan.lighting.lights[std::size_t(spot.light)].position, 10));
  }
}

TEST(LightMarkers, APressNearAMarkerPicksItsLight) {
  const Scene scene = defaultScene();
  const FramePlan plan = planFrame(scene, {}, kWidth, kHeight);
  const std::vector<MarkerSpot> spots = markerSpots(plan);
  ASSERT_FALSE(spots.empty());
  const MarkerSpot& spot = spots.front();
  EXPECT_EQ(markerAt(plan, spot.centre.x + 3, spot.centre.y - 2, 10), spot.light);
  EXPECT_EQ(markerAt(plan, spot.centre.x + 30, spot.centre.y, 10), -1);
  EXPECT_EQ(markerAt(plan, kWidth / 2.0, kHeight / 2.0, 10), -1);  // the egg's middle
}

TEST(LightMarkers, AGrabbedMarkerGoesUnderThePointerOnItsSphere) {
  Scene scene = defaultScene();
  const FramePlan plan = planFrame(scene, {}, kWidth, kHeight);
  const ViewRegion& r = plan.regions[0];
  const glm::dvec3 light = lightPosition(scene.lights[0]);  // in front of the egg, upper left
  const std::vector<MarkerSpot> spots = markerSpots(plan);
  ASSERT_FALSE(spots.empty());
  // At its own marker: its own angles.
  const glm::dvec2 same = lightAnglesUnder(r, spots[0].centre.x, spots[0].centre.y, light);
  EXPECT_NEAR(same.x, scene.lights[0].azimuth, 1e-6);
  EXPECT_NEAR(same.y, scene.lights[0].elevation, 1e-6);
  // 40 pixels to the right: a light at those angles shows there, at the same distance.
  const glm::dvec2 moved = lightAnglesUnder(r, spots[0].centre.x + 40, spots[0].centre.y, light);
  scene.lights[0].azimuth = moved.x, scene.lights[0].elevation = moved.y;
  const std::vector<MarkerSpot> after = markerSpots(planFrame(scene, {}, kWidth, kHeight));
  ASSERT_FALSE(after.empty());
  EXPECT_NEAR(after[0].centre.x, spots[0].centre.x + 40, 1e-6);
  EXPECT_NEAR(after[0].centre.y, spots[0].centre.y, 1e-6);
  // Far outside the sphere's outline: on the outline, still at the light's distance.
  const glm::dvec2 outside = lightAnglesUnder(r, 0, kHeight / 2.0, light);
  EXPECT_LT(outside.x, -45);  // swung round to the left
  EXPECT_TRUE(std::isfinite(outside.y));
}

TEST(LightMarkers, AMarkerBehindTheEggNeitherShowsNorIsPicked) {
  Scene scene = defaultScene();
  scene.lights.resize(1);
  scene.lights[0].azimuth = 180, scene.lights[0].elevation = 0, scene.lights[0].distance = 8;
  scene.lights[0].enabled = true;
  const FramePlan plan = planFrame(scene, {}, kWidth, kHeight);
  EXPECT_TRUE(markerSpots(plan).empty());
}

TEST(LightMarkers, AMarkersWorldRadiusLooksTheSameSizeAtAnyDistance) {
  const Scene scene = defaultScene();
  const FramePlan plan = planFrame(scene, {}, kWidth, kHeight);
  const ViewRegion& r = plan.regions[0];
  // On the view axis, 5, 17.5 and 50 units in front of the eye (which is 25 from the origin).
  for (double k : {0.8, 0.3, -1.0}) {
    const glm::dvec3 centre = k * r.camera.eye;
    const double radius = markerWorldRadius(r, centre, 5);
    const PixelRect box = sphereBox(r, centre, radius);
    // sphereBox adds two pixels each side; the sphere itself is 10 pixels across.
    EXPECT_NEAR(box.width - 4, 10, 2.5) << k;
    EXPECT_NEAR(box.height - 4, 10, 2.5) << k;
  }
  EXPECT_EQ(markerWorldRadius(r, 2.0 * r.camera.eye, 5), 0);  // behind the eye
}

}  // namespace
}  // namespace eggshade
