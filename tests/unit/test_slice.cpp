// The slice's samples and crossings, on the CPU: the samples cover the line, and the crossings
// are exactly where the triangle under the line changes, as the probe's own ray casting sees it.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "core/probe.hpp"
#include "core/slice.hpp"

namespace eggshade {
namespace {

TEST(SliceSamples, OnePerColumnEndsIncluded) {
  const auto samples = sliceSamples({{10, 20}, {14, 22}});
  ASSERT_EQ(samples.size(), 5u);
  EXPECT_EQ(samples.front().pixel, glm::ivec2(10, 20));
  EXPECT_EQ(samples.back().pixel, glm::ivec2(14, 22));
  EXPECT_DOUBLE_EQ(samples[2].t, 0.5);
  EXPECT_EQ(samples[1].pixel, glm::ivec2(11, 21));  // 20.5 lies in pixel 21 (centres at integers)
  EXPECT_EQ(sliceSamples({{3, 3}, {3, 3}}).size(), 1u);
  EXPECT_EQ(sliceSamples({{0, 0}, {2, -9}}).size(), 10u);  // steep: one per row
}

TEST(SliceSamples, OutsideTheImageReadsBlack) {
  Image image(2, 2);
  for (auto& b : image.rgba) b = 200;
  const auto values = sampleImage(image, sliceSamples({{-1, 0}, {2, 0}}));
  ASSERT_EQ(values.size(), 4u);
  EXPECT_EQ(values[0], glm::dvec3(0));
  EXPECT_EQ(values[1], glm::dvec3(200));
  EXPECT_EQ(values[3], glm::dvec3(0));
}

// Between pixel centres a value is interpolated: half-way between a row of 0 and one of 100.
TEST(SliceSamples, BetweenCentresTheValueIsInterpolatedAndOnlyWholeCoverageIsTheEggs) {
  Image image(3, 2);
  for (int x = 0; x < 3; ++x) image.pixel(x, 1)[0] = 100;
  const auto values = sampleImage(image, sliceSamples({{0, 0}, {2, 1}}));
  ASSERT_EQ(values.size(), 3u);
  EXPECT_DOUBLE_EQ(values[1].x, 50);
  Image coverage(3, 2);
  coverage.pixel(1, 1)[0] = 255;
  EXPECT_EQ(sampleCoverage(coverage, sliceSamples({{1, 0}, {1, 1}})), (std::vector<bool>{false, true}));
  EXPECT_EQ(sampleCoverage(coverage, sliceSamples({{0, 0}, {2, 1}}))[1], false);  // (1, 0.5) reads (1, 0) too
  coverage.pixel(1, 1)[0] = 254;  // a multisampled outline pixel: partly the background's
  EXPECT_EQ(sampleCoverage(coverage, sliceSamples({{1, 1}, {1, 1}})), (std::vector<bool>{false}));
}

// The default scene at N = GetParam() in a 320×240 view, its plan and mesh.
class SliceCrossings : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    Scene scene = defaultScene();
    scene.subdivisions = GetParam();
    plan = planFrame(scene, {}, 320, 240);
  }
  FramePlan plan;
  EggMeshCache meshes;
  const EggMesh& mesh() { return meshes.get(GetParam()); }
};

// Along the row through the egg's middle and a slanted line, every pair of neighbouring pixel
// centres whose probed triangles differ has a crossing between them, and no crossing lies
// between two centres on one triangle.
TEST_P(SliceCrossings, AreWhereTheTriangleUnderTheLineChanges) {
  const EggMesh& mesh = this->mesh();
  for (const SliceLine& line : {SliceLine{{0, 120}, {319, 120}}, SliceLine{{60, 20}, {260, 220}}}) {
    const auto crossings = sliceCrossings(plan.regions.front(), mesh, plan.lighting, line);
    const auto samples = sliceSamples(line);
    ASSERT_GT(crossings.size(), 2u);
    EXPECT_TRUE(crossings.front().silhouette);
    EXPECT_TRUE(crossings.back().silhouette);
    for (std::size_t k = 1; k < crossings.size(); ++k) EXPECT_GT(crossings[k].t, crossings[k - 1].t);
    auto triangleAt = [&](const glm::ivec2& at) -> long {
      const auto p = probePixel(plan, meshes, at.x, at.y);
      return p ? static_cast<long>(p->triangle) : -1;
    };
    int changes = 0;
    for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
      // Only where the samples are pixel centres themselves (the row, the diagonal).
      auto onCentre = [](const SliceSample& s) { return glm::length(s.at - glm::dvec2(s.pixel)) < 1e-9; };
      if (!onCentre(samples[k]) || !onCentre(samples[k + 1])) continue;
      const long a = triangleAt(samples[k].pixel), b = triangleAt(samples[k + 1].pixel);
      int between = 0;
      for (const SliceCrossing& c : crossings) between += c.t > samples[k].t && c.t < samples[k + 1].t;
      EXPECT_EQ(between > 0, a != b) << "between t = " << samples[k].t << " and " << samples[k + 1].t
                                     << " triangles " << a << " " << b << " at " << samples[k].at.x << ","
                                     << samples[k].at.y;
      changes += a != b;
    }
    EXPECT_GT(changes, 2);
  }
}

// Each crossing lies on its edge where it says, and its colour is its vertices' interpolated.
TEST_P(SliceCrossings, LieOnTheirEdgesWithTheInterpolatedColour) {
  const EggMesh& mesh = this->mesh();
  const ViewRegion& region = plan.regions.front();
  for (const SliceCrossing& c : sliceCrossings(region, mesh, plan.lighting, {{0, 110}, {319, 130}})) {
    ASSERT_GE(c.along, 0.0);
    ASSERT_LE(c.along, 1.0);
    const glm::dvec3 a(mesh.vertices[c.vertices[0]].position), b(mesh.vertices[c.vertices[1]].position);
    const glm::dvec3 point = a + c.along * (b - a);
    // The world point on the edge projects to the crossing's pixel position.
    const glm::dvec4 clip = region.camera.projection * region.camera.view * glm::dvec4(point, 1);
    const glm::dvec2 at((clip.x / clip.w * 0.5 + 0.5) * 320 - 0.5, (0.5 - clip.y / clip.w * 0.5) * 240 - 0.5);
    EXPECT_NEAR(glm::length(at - c.at), 0, 1e-6);
    for (int k = 0; k < 3; ++k) {
      const double low = std::min(c.vertexColours[0][k], c.vertexColours[1][k]);
      const double high = std::max(c.vertexColours[0][k], c.vertexColours[1][k]);
      EXPECT_GE(c.colour[k], low - 1e-12);
      EXPECT_LE(c.colour[k], high + 1e-12);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Subdivisions, SliceCrossings, ::testing::Values(8, 16, 64));

// The default line's row: the brightest pixel the egg covers wholly, the background and a pixel
// it covers in part left out; where a highlight saturates, the middle of its rows.
TEST(SliceDefaults, TheBrightestRowAndChannels) {
  Image image(3, 6), coverage(3, 6);
  for (int y = 1; y < 6; ++y)
    for (int x = 0; x < 3; ++x) coverage.pixel(x, y)[0] = 255;
  coverage.pixel(0, 1)[0] = 128;  // an outline pixel the egg covers in part
  image.pixel(1, 0)[0] = 250;     // the background (a light one), not the egg's
  image.pixel(0, 1)[0] = 250;     // in part the egg's
  image.pixel(1, 2)[1] = 200;     // green weighs most in luminance
  image.pixel(2, 3)[0] = 220;
  EXPECT_EQ(brightestRow(image, coverage), 2);
  image.pixel(0, 3)[1] = image.pixel(0, 5)[1] = 255;  // saturated over rows 3 to 5
  EXPECT_EQ(brightestRow(image, coverage), 4);
  EXPECT_EQ(brightestRow(image, Image(3, 6)), 3);  // no egg: the middle row
  EXPECT_EQ(horizontalSlice(3, 2), (SliceLine{{0, 2}, {2, 2}}));
  EXPECT_DOUBLE_EQ(channelValueOfSteps({10, 20, 30}, SliceChannel::Blue), 30);
  EXPECT_NEAR(channelValueOfSteps(glm::dvec3(255), SliceChannel::Luminance), 255, 1e-9);
  EXPECT_NEAR(channelValue(Colour(1, 1, 1), SliceChannel::Luminance), 255, 1e-9);
}

}  // namespace
}  // namespace eggshade
