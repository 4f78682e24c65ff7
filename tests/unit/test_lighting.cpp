// The C++ lighting equation, term by term, on hand-worked cases.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "core/camera.hpp"
#include "core/lighting.hpp"
#include "core/scene_rules.hpp"

namespace eggshade {
namespace {

// One white light straight above a point at the origin with normal +y, the eye at 45°.
Scene singleLight() {
  Scene s = defaultScene();
  s.lights = {defaultLight(0)};
  Light& l = s.lights[0];
  l.diffuse = {1, 1, 1};
  l.ambient = {0.1, 0.2, 0.3};
  l.azimuth = 0;
  l.elevation = 90;
  l.distance = 4;
  l.attenuation = {1, 0.5, 0.25};
  s.material.emission = {0.01, 0.02, 0.03};
  s.globalAmbient = {0.2, 0.2, 0.2};
  return s;
}

TEST(Lighting, TermsAndAttenuation) {
  const Scene s = singleLight();
  const glm::dvec3 P(0), N(0, 1, 0), eye(0, 5, 5);
  const LightingBreakdown b = evaluateLighting(lightingInputs(s), P, N, eye);
  ASSERT_EQ(b.lights.size(), 1u);
  const LightContribution& c = b.lights[0];
  EXPECT_NEAR(c.distance, 4, 1e-12);
  EXPECT_NEAR(c.attenuation, 1.0 / (1 + 0.5 * 4 + 0.25 * 16), 1e-12);
  EXPECT_NEAR(c.nDotL, 1, 1e-12);
  EXPECT_NEAR(c.diffuse.x, c.attenuation, 1e-12);
  EXPECT_NEAR(c.ambient.y, c.attenuation * 0.2, 1e-12);
  // Blinn: H halfway between L = +y and V = (0, 1, 1)/√2; N·H = cos 22.5°.
  EXPECT_NEAR(c.specularBase, std::cos(M_PI / 8), 1e-12);
  EXPECT_NEAR(c.specular.x, c.attenuation * std::pow(std::cos(M_PI / 8), 20), 1e-12);
  EXPECT_NEAR(b.total.x, 0.01 + 0.2 + c.ambient.x + c.diffuse.x + c.specular.x, 1e-12);
}

TEST(Lighting, PhongReflectionModel) {
  Scene s = singleLight();
  s.specularModel = SpecularModel::Phong;
  const LightingBreakdown b = evaluateLighting(lightingInputs(s), glm::dvec3(0), {0, 1, 0}, {0, 5, 5});
  // R = reflect(−L, N) = +y; R·V = cos 45°.
  EXPECT_NEAR(b.lights[0].specularBase, std::cos(M_PI / 4), 1e-12);
}

TEST(Lighting, SpecularIsGatedOnNDotLAndShininessZeroMeansOne) {
  Scene s = singleLight();
  s.material.shininess = 0;
  // Light behind the surface: no diffuse, no specular, ambient remains.
  const LightingBreakdown behind = evaluateLighting(lightingInputs(s), glm::dvec3(0), {0, -1, 0}, {0, -5, 5});
  EXPECT_EQ(behind.lights[0].diffuse, Colour(0));
  EXPECT_EQ(behind.lights[0].specular, Colour(0));
  EXPECT_GT(behind.lights[0].ambient.x, 0);
  // In front: spec = x^0 = 1 even where N·H is 0.
  const LightingBreakdown front = evaluateLighting(lightingInputs(s), glm::dvec3(0), {0, 1, 0}, {0, 5, 5});
  EXPECT_NEAR(front.lights[0].specular.x, front.lights[0].attenuation, 1e-12);
}

TEST(Lighting, DisabledLightsContributeNothing) {
  Scene s = singleLight();
  s.lights[0].enabled = false;
  const LightingBreakdown b = evaluateLighting(lightingInputs(s), glm::dvec3(0), {0, 1, 0}, {0, 5, 5});
  EXPECT_TRUE(b.lights.empty());
  EXPECT_NEAR(b.total.x, 0.01 + 0.2, 1e-12);
}

// Every value the scene reader accepts gives finite numbers (docs/robustness.md): the
// largest colours, the weakest attenuation, the farthest light, and the degenerate geometry of a
// light or the eye exactly at the point, or a light exactly opposite the eye.
bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void expectFinite(const LightingBreakdown& b, const char* what) {
  EXPECT_TRUE(finite(b.total)) << what;
  for (const LightContribution& c : b.lights) {
    EXPECT_TRUE(std::isfinite(c.distance) && std::isfinite(c.attenuation) && std::isfinite(c.nDotL) &&
                std::isfinite(c.specularBase))
        << what;
    EXPECT_TRUE(finite(c.toLight) && finite(c.specularVector) && finite(c.ambient) && finite(c.diffuse) &&
                finite(c.specular))
        << what;
  }
}

TEST(Lighting, EveryAcceptedExtremeGivesFiniteNumbers) {
  const double big = rules::kColourComponent.max;
  for (SpecularModel model : {SpecularModel::Blinn, SpecularModel::Phong}) {
    Scene s = defaultScene();
    s.specularModel = model;
    s.material = {{big, big, big}, {big, big, big}, {big, big, big}, {big, big, big}, 128};
    s.globalAmbient = {big, big, big};
    for (Light& l : s.lights) {
      l.ambient = l.diffuse = l.specular = {big, big, big};
      l.attenuation = {0, 0, rules::kAttenuationLargestMin};
    }
    s.lights[1].distance = rules::kLightDistance.max;
    const LightingInputs in = lightingInputs(s);
    const glm::dvec3 P = lightPosition(s.lights[0]);  // the light exactly at the point
    expectFinite(evaluateLighting(in, P, {0, 1, 0}, {0, 0, 25}), "light at the point");
    expectFinite(evaluateLighting(in, P, {0, 1, 0}, P), "light and eye at the point");
    // L = -V: the light exactly behind the point as seen from the eye.
    const glm::dvec3 Q(0, 0, 0), eye = -lightPosition(s.lights[0]);
    expectFinite(evaluateLighting(in, Q, {0, 1, 0}, eye), "light opposite the eye");
    expectFinite(evaluateLighting(in, Q, {0, 1, 0}, {0, 0, 25}), "the largest values");
    // A light at the point: its attenuation is that at the smallest distance, not infinite.
    EXPECT_DOUBLE_EQ(evaluateLighting(in, P, {0, 1, 0}, {0, 0, 25}).lights[0].attenuation,
                     1 / (rules::kAttenuationLargestMin * kMinLightingDistance * kMinLightingDistance));
  }
}

TEST(Lighting, OutputClampsAndEncodesSrgb) {
  Scene s = defaultScene();
  EXPECT_EQ(outputColour(lightingInputs(s), {2, -1, 0.5}), Colour(1, 0, 0.5));
  s.srgb = true;
  const Colour c = outputColour(lightingInputs(s), {0.5, 0.001, 1});
  EXPECT_NEAR(c.x, 0.735356983, 1e-6);
  EXPECT_NEAR(c.y, 0.01292, 1e-9);
  EXPECT_NEAR(c.z, 1.0, 1e-12);
}

}  // namespace
}  // namespace eggshade
