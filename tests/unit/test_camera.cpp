// Camera and light placement: the spherical convention of docs/conventions.md and the pixel rays.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/camera.hpp"
#include "core/egg.hpp"
#include "core/raycast.hpp"

namespace eggshade {
namespace {

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double eps = 1e-12) {
  EXPECT_LT(glm::length(a - b), eps) << "(" << a.x << "," << a.y << "," << a.z << ") vs (" << b.x << ","
                                     << b.y << "," << b.z << ")";
}

TEST(Spherical, ContractConvention) {
  expectNear(sphericalPosition(0, 0, 1), {0, 0, 1});   // azimuth 0, elevation 0: +z
  expectNear(sphericalPosition(90, 0, 2), {2, 0, 0});  // azimuth 90: +x
  expectNear(sphericalPosition(-90, 0, 1), {-1, 0, 0});
  expectNear(sphericalPosition(180, 0, 1), {0, 0, -1});
  expectNear(sphericalPosition(0, 90, 3), {0, 3, 0});
  expectNear(sphericalPosition(45, 30, 10), 10.0 * glm::dvec3(std::cos(M_PI / 6) * std::sin(M_PI / 4), 0.5,
                                                              std::cos(M_PI / 6) * std::cos(M_PI / 4)));
  expectNear(sphericalPosition(360 + 45, 30, 10), sphericalPosition(45, 30, 10), 1e-9);
}

TEST(Spherical, DefaultLightsAreLeftRedAndRightBlue) {
  const Scene s = defaultScene();
  EXPECT_LT(lightPosition(s.lights[0]).x, 0);  // red on the viewer's left (camera at +z)
  EXPECT_GT(lightPosition(s.lights[1]).x, 0);
  EXPECT_NEAR(glm::length(lightPosition(s.lights[0])), 10, 1e-12);
}

TEST(ViewProjection, CameraLooksAtTheOriginWithYUp) {
  Camera c;
  c.azimuth = 30;
  c.elevation = 20;
  c.distance = 25;
  const ViewProjection vp = viewProjection(c, 1280, 800);
  expectNear(vp.eye, sphericalPosition(30, 20, 25));
  const glm::dvec4 origin = vp.view * glm::dvec4(0, 0, 0, 1);
  expectNear(glm::dvec3(origin), {0, 0, -25}, 1e-9);  // straight ahead, 25 away
  const glm::dvec4 up = vp.view * glm::dvec4(0, 1, 0, 0);
  EXPECT_GT(up.y, 0.9);  // world up stays up on screen
  EXPECT_NEAR(up.x, 0, 1e-12);
}

TEST(PixelRay, CentreRayHitsTheOriginAndCornersSpanTheFov) {
  Camera c;
  c.elevation = 0;
  const int w = 101, h = 51;  // odd sizes: a pixel centre lies on the axis
  const ViewProjection vp = viewProjection(c, w, h);
  const Ray centre = pixelRay(vp, w, h, 50, 25);
  expectNear(centre.direction, {0, 0, -1}, 1e-9);
  const Ray top = pixelRay(vp, w, h, 50, -0.5);  // the top edge of the image
  EXPECT_NEAR(std::atan2(top.direction.y, -top.direction.z), glm::radians(c.fov / 2), 1e-9);
}

TEST(Raycast, HitsTheFrontOfTheEggOnTheAxis) {
  const auto hit = intersectEgg({{0, 0, 25}, {0, 0, -1}});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->position.x, 0, 1e-9);
  EXPECT_NEAR(hit->position.y, 0, 1e-9);
  EXPECT_GT(hit->position.z, 3);
  EXPECT_NEAR(hit->t, 25 - hit->position.z, 1e-6);
  EXPECT_GT(hit->u, 0.5);  // z > 0 lies on the u > 1/2 half
  EXPECT_NEAR(hit->v, 0.5, 1e-9);
  EXPECT_GT(hit->normal.z, 0.9);
  EXPECT_FALSE(intersectEgg({{0, 0, 25}, {0, 1, 0}}).has_value());
  EXPECT_FALSE(intersectEgg({{10, 0, 25}, {0, 0, -1}}).has_value());
}

TEST(Raycast, ParametersInvertThePosition) {
  for (double u : {0.05, 0.2, 0.45, 0.55, 0.8, 0.95})
    for (double v : {0.0, 0.1, 0.5, 0.9}) {
      double uu = 0, vv = 0;
      eggParameters(eggPosition(u, v), uu, vv);
      expectNear(eggPosition(uu, vv), eggPosition(u, v), 1e-9);
    }
}

}  // namespace
}  // namespace eggshade
