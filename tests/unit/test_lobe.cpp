// The specular lobe at a probed point (core/lobe): its factors are the equation's at those view
// directions (for a view at angle a from N in the plane of N and L, with L at -i and R at +i:
// Phong's max(R·V, 0)^n is max(cos(a - i), 0)^n and Blinn's max(N·H, 0)^n is cos((a - i) / 2)^n),
// both peak at the mirror direction, the view's own values are the probe's, and on a coarse mesh
// the highlight falls between the corners Gouraud lit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/frame_plan.hpp"
#include "core/lobe.hpp"
#include "core/probe.hpp"
#include "core/scene.hpp"

namespace eggshade {
namespace {

constexpr double kRadians = std::numbers::pi / 180;
constexpr int kWidth = 400, kHeight = 300;

struct Probed {
  FramePlan plan;
  EggMeshCache meshes;
  std::optional<ProbeResult> probe;
};

Probed probeAt(const Scene& scene, int x, int y) {
  Probed p;
  p.plan = planFrame(scene, {}, kWidth, kHeight);
  p.probe = probePixel(p.plan, p.meshes, x, y);
  return p;
}

TEST(SpecularLobe, TheFactorsAreTheEquationsForAViewTurnedInThePlaneOfNAndL) {
  Scene scene = defaultScene();
  scene.material.shininess = 30;
  Probed p = probeAt(scene, kWidth / 2, kHeight / 2);
  ASSERT_TRUE(p.probe);
  for (std::size_t light = 0; light < p.plan.lighting.lights.size(); ++light) {
    const std::optional<SpecularLobe> lobe =
        specularLobe(*p.probe, p.meshes.get(p.probe->subdivisions), p.plan.lighting, light);
    ASSERT_TRUE(lobe);
    ASSERT_EQ(lobe->angles.size(), std::size_t(kLobeSamples));
    const bool lit = p.probe->lighting.lights[light].nDotL > 0;
    for (std::size_t k = 0; k < lobe->angles.size(); ++k) {
      const double a = lobe->angles[k] * kRadians, fromMirror = a - lobe->incidence * kRadians;
      const double phong = lit ? std::pow(std::max(std::cos(fromMirror), 0.0), 30) : 0;
      const double blinn = lit ? std::pow(std::cos(fromMirror / 2), 30) : 0;
      EXPECT_NEAR(lobe->phong[k], phong, 1e-9) << "light " << light << " at " << lobe->angles[k];
      EXPECT_NEAR(lobe->blinn[k], blinn, 1e-9) << "light " << light << " at " << lobe->angles[k];
      EXPECT_NEAR(lobe->diffuse[k], std::max(std::cos(a), 0.0), 1e-12);
    }
    // The camera's own direction: the probe's own numbers for the scene's model (Blinn).
    ASSERT_EQ(p.plan.lighting.specularModel, SpecularModel::Blinn);
    EXPECT_NEAR(lobe->blinnAtView, specularFactor(p.probe->lighting.lights[light], 30), 1e-12);
    EXPECT_EQ(lobe->light, p.plan.lighting.lights[light].sceneIndex);
    EXPECT_NEAR(lobe->incidence, std::acos(p.probe->lighting.lights[light].nDotL) / kRadians, 1e-9);
  }
}

TEST(SpecularLobe, BothModelsPeakAtTheMirrorDirectionAndBlinnsIsTheWider) {
  Probed p = probeAt(defaultScene(), kWidth / 2, kHeight / 2);
  ASSERT_TRUE(p.probe);
  const std::optional<SpecularLobe> lobe = probeLobe(*p.probe, p.meshes, p.plan.lighting);
  ASSERT_TRUE(lobe);
  const auto peak = [](const std::vector<double>& values) {
    return std::max_element(values.begin(), values.end()) - values.begin();
  };
  // The sample nearest the mirror direction R, at the incidence on the other side of N from L.
  const std::size_t mirror = std::size_t(std::lround((lobe->incidence + 90) / kLobeStepDegrees));
  ASSERT_LT(mirror, lobe->angles.size());
  EXPECT_LE(std::abs(lobe->angles[mirror] - lobe->incidence), 0.5 * kLobeStepDegrees);
  EXPECT_EQ(peak(lobe->phong), std::ptrdiff_t(mirror));
  EXPECT_EQ(peak(lobe->blinn), std::ptrdiff_t(mirror));
  EXPECT_GT(lobe->phong[mirror], std::pow(std::cos(0.5 * kLobeStepDegrees * kRadians), 20) - 1e-12);
  for (std::size_t k = 0; k < lobe->angles.size(); ++k) EXPECT_GE(lobe->blinn[k], lobe->phong[k] - 1e-12);
}

TEST(SpecularLobe, OnACoarseMeshTheHighlightFallsBetweenTheCornersGouraudLit) {
  // Gouraud's lost highlight (docs/viewer.md, lesson 4): at N = 8 and a narrow lobe, the pixel
  // whose own view is nearest the mirror direction has corners far from theirs.
  Scene scene = defaultScene();
  scene.subdivisions = 8;
  scene.material.shininess = 100;
  scene.lights.resize(1);
  const FramePlan plan = planFrame(scene, {}, kWidth, kHeight);
  EggMeshCache meshes;
  std::optional<SpecularLobe> best;
  for (int y = 0; y < kHeight; y += 3)
    for (int x = 0; x < kWidth; x += 3)
      if (const auto probe = probePixel(plan, meshes, x, y))
        if (const auto lobe = specularLobe(*probe, meshes.get(probe->subdivisions), plan.lighting, 0))
          if (!best || lobe->blinnAtView > best->blinnAtView) best = lobe;
  ASSERT_TRUE(best);
  EXPECT_GT(best->blinnAtView, 0.9);
  for (const LobeCorner& c : best->corners) {
    EXPECT_LT(c.blinn, 0.5 * best->blinnAtView)
        << "a corner at " << c.fromMirror << " degrees from its mirror";
    // Each corner's factor is its angle's on the lobe (Phong's: cos(angle)^n).
    EXPECT_NEAR(c.phong, std::pow(std::max(std::cos(c.fromMirror * kRadians), 0.0), 100), 1e-9);
  }
}

TEST(SpecularLobe, TheDefaultLightIsTheBrightestInSpecular) {
  Probed p = probeAt(defaultScene(), kWidth / 2, kHeight / 2);
  ASSERT_TRUE(p.probe);
  const std::optional<std::size_t> light = brightestSpecularLight(*p.probe);
  ASSERT_TRUE(light);
  for (const LightContribution& c : p.probe->lighting.lights) {
    const Colour& s = p.probe->lighting.lights[*light].specular;
    EXPECT_GE(s.x + s.y + s.z, c.specular.x + c.specular.y + c.specular.z);
  }
}

}  // namespace
}  // namespace eggshade
