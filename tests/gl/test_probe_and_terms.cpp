// The teaching tools' numbers must be the pixels' own: the probe's breakdown reproduces the
// rendered pixel, and the term views add up to the full image.
#include <random>

#include "core/probe.hpp"
#include "support/gl_test.hpp"

namespace eggshade::testing {
namespace {

constexpr int kWidth = 320, kHeight = 240;

class ProbeAndTerms : public GlTest {};

std::vector<Scene> probeScenes() {
  Scene a = defaultScene();
  Scene b = defaultScene();
  b.subdivisions = 16;
  b.specularModel = SpecularModel::Phong;
  b.material.shininess = 60;
  b.camera = {140, -20, 18, 40};
  Scene c = defaultScene();
  c.srgb = true;
  c.lights.push_back(defaultLight(2));
  c.lights[2].azimuth = 170;
  c.lights[2].diffuse = {0.2, 0.9, 0.3};
  c.camera.azimuth = 60;
  return {a, b, c};
}

TEST_F(ProbeAndTerms, PhongPixelsAreReproducedByTheProbeWithinOneStep) {
  std::mt19937 rng(6);
  std::uniform_int_distribution<int> px(0, kWidth - 1), py(0, kHeight - 1);
  for (Scene scene : probeScenes()) {
    scene.shading = Shading::Phong;
    const FramePlan plan = planFrame(scene, {}, kWidth, kHeight);
    const Image image = render(plan);
    int hits = 0;
    for (int k = 0; k < 400 && hits < 60; ++k) {
      const int x = px(rng), y = py(rng);
      const auto probe = probePixel(plan, meshes(), x, y);
      if (!probe) continue;
      ++hits;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(channel(image, x, y, c), probe->shaded[c] * 255, 1.0)
            << "pixel " << x << "," << y << " channel " << c;
    }
    EXPECT_GE(hits, 30);
  }
}

TEST_F(ProbeAndTerms, GouraudFlatAndAnalyticPixelsAreExplainedToo) {
  for (Shading shading : {Shading::Gouraud, Shading::Flat, Shading::Analytic}) {
    Scene scene = defaultScene();
    scene.subdivisions = 12;
    scene.shading = shading;
    const FramePlan plan = planFrame(scene, {}, kWidth, kHeight);
    const Image image = render(plan);
    int hits = 0;
    for (int y = 3; y < kHeight; y += 11)
      for (int x = 3; x < kWidth; x += 11) {
        const auto probe = probePixel(plan, meshes(), x, y);
        if (!probe) continue;
        ++hits;
        // Flat's normal comes from screen-space derivatives, which round a little differently.
        const double tolerance = shading == Shading::Flat ? 2.0 : 1.0;
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(channel(image, x, y, c), probe->shaded[c] * 255, tolerance)
              << toString(shading) << " pixel " << x << "," << y;
      }
    EXPECT_GT(hits, 50);
  }
}

TEST_F(ProbeAndTerms, ProbeNormalApproachesTheAnalyticNormal) {
  Scene scene = defaultScene();
  scene.subdivisions = 512;
  const FramePlan plan = planFrame(scene, {}, kWidth, kHeight);
  for (const auto& [x, y] : {std::pair{160, 120}, {140, 90}, {175, 160}, {160, 80}}) {
    const auto probe = probePixel(plan, meshes(), x, y);
    ASSERT_TRUE(probe.has_value());
    EXPECT_LT(glm::length(probe->normal - probe->surfaceNormal), 1e-3) << x << "," << y;
    EXPECT_LT(glm::length(probe->position - eggPosition(probe->u, probe->v)), 1e-3);
  }
  // The analytic shading's normal is the surface's at the point, on any mesh.
  scene.subdivisions = 8;
  scene.shading = Shading::Analytic;
  const FramePlan coarse = planFrame(scene, {}, kWidth, kHeight);
  const auto probe = probePixel(coarse, meshes(), 160, 120);
  ASSERT_TRUE(probe.has_value());
  EXPECT_EQ(probe->normal, probe->surfaceNormal);
  EXPECT_EQ(probe->normal, eggNormalAt(probe->position));
  EXPECT_FALSE(probePixel(plan, meshes(), 2, 2).has_value());
}

TEST_F(ProbeAndTerms, AmbientPlusDiffusePlusSpecularEqualsAll) {
  Scene scene = defaultScene();
  // Dim lights so that nothing clamps: then the three views must add up per pixel.
  for (Light& l : scene.lights) {
    l.diffuse *= 0.4;
    l.specular = {0.3, 0.3, 0.3};
  }
  scene.globalAmbient = {0.1, 0.1, 0.1};
  for (Shading shading : {Shading::Gouraud, Shading::Phong, Shading::Flat, Shading::Analytic}) {
    scene.shading = shading;
    const Image all = render(scene, kWidth, kHeight, kAllTerms);
    const Image a = render(scene, kWidth, kHeight, kAmbientTerm);
    const Image d = render(scene, kWidth, kHeight, kDiffuseTerm);
    const Image s = render(scene, kWidth, kHeight, kSpecularTerm);
    const Image mask = coverage(scene, kWidth, kHeight, 1);
    std::size_t compared = 0, off = 0, saturated = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        if (!mask.pixel(x, y)[0]) continue;
        ++compared;
        for (int c = 0; c < 3; ++c) {
          const int sum = channel(a, x, y, c) + channel(d, x, y, c) + channel(s, x, y, c);
          saturated += channel(all, x, y, c) == 255;
          off += std::abs(sum - channel(all, x, y, c)) > 2;  // three roundings of ±½ each
        }
      }
    EXPECT_GT(compared, 5000u);
    EXPECT_EQ(saturated, 0u) << "the scene should not clamp";
    EXPECT_EQ(off, 0u) << toString(shading) << ": ambient + diffuse + specular != all";
    // And the terms are really separate: the specular view is dark except at the highlights.
    EXPECT_NE(compareImages(s, all, 16, &mask).shareOver, 0.0);
  }
}

}  // namespace
}  // namespace eggshade::testing
