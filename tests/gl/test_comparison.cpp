// The comparison views: side by side is two single images of the halves' shadings, the
// difference view's pixels follow the gain and the legend's colours exactly (checked against an
// implementation of the documented colour scale written here, not the program's), its numbers
// are those of the two images, the reference is converged, and error against N shows Phong
// converging faster than Gouraud.
#include <algorithm>
#include <array>
#include <cstdlib>

#include "app/state/error_curve.hpp"
#include "core/difference.hpp"
#include "gl/offscreen_target.hpp"
#include "support/gl_test.hpp"

namespace eggshade::testing {
namespace {

class Comparison : public GlTest {
 protected:
  Image draw(const FramePlan& plan, int samples) {
    OffscreenTarget target(plan.width, plan.height, samples);
    renderer().draw(plan, meshes(), target.target());
    return target.read();
  }
  Image single(Scene scene, const ComparisonSide& side, int width, int height, int samples) {
    const EggLook look = lookOf(side, scene);
    scene.shading = look.shading;
    scene.subdivisions = look.subdivisions;
    scene.specularModel = look.specular;
    return draw(planFrame(scene, {}, width, height), samples);
  }
};

Image crop(const Image& image, int x, int width) {
  Image out(width, image.height);
  for (int y = 0; y < image.height; ++y)
    std::copy(image.pixel(x, y), image.pixel(x, y) + 4 * width, out.pixel(0, y));
  return out;
}

int largestDifference(const Image& a, const Image& b) {
  int worst = 0;
  for (std::size_t k = 0; k < a.rgba.size(); ++k)
    if (k % 4 != 3) worst = std::max(worst, std::abs(int(a.rgba[k]) - int(b.rgba[k])));
  return worst;
}

TEST_F(Comparison, SideBySideIsTwoSingleImagesOfTheHalvesShadings) {
  constexpr int kWidth = 640, kHeight = 400;
  const Scene scene = defaultScene();
  for (int samples : {1, 4})
    // A side with its own specular model (phong/blinn beside phong/phong, lesson 6) is the single
    // image with that model.
    for (auto [left, right] :
         {std::pair<ComparisonSide, ComparisonSide>{SideShading::Gouraud, SideShading::Phong},
          std::pair<ComparisonSide, ComparisonSide>{SideShading::Flat, SideShading::Reference},
          std::pair<ComparisonSide, ComparisonSide>{{SideShading::Phong, SpecularModel::Blinn},
                                                    {SideShading::Phong, SpecularModel::Phong}}}) {
      FrameOptions o;
      o.comparison.layout = Layout::Side;
      o.comparison.left = left;
      o.comparison.right = right;
      const Image side = draw(planFrame(scene, o, kWidth, kHeight), samples);
      const Image l = single(scene, left, kWidth / 2, kHeight, samples);
      const Image r = single(scene, right, kWidth / 2, kHeight, samples);
      const std::string name = toString(left) + "-" + toString(right) + "-" + std::to_string(samples);
      const int dl = largestDifference(crop(side, 0, kWidth / 2), l);
      const int dr = largestDifference(crop(side, kWidth / 2, kWidth / 2), r);
      std::printf("[%s] left half vs single: max %d, right half vs single: max %d\n", name.c_str(), dl, dr);
      if (dl > 1)
        ADD_FAILURE() << name
                      << " left: " << writeFailureImages(name + "-left", crop(side, 0, kWidth / 2), l);
      if (dr > 1)
        ADD_FAILURE() << name << " right: "
                      << writeFailureImages(name + "-right", crop(side, kWidth / 2, kWidth / 2), r);
    }
}

// The documented scale (docs/viewer.md, difference view), written again here.
std::array<int, 3> documentedHeat(int h) {
  const int stops[][4] = {{0, 0, 0, 0},       {51, 40, 0, 120},   {102, 170, 0, 140},
                          {153, 240, 40, 40}, {204, 255, 180, 0}, {255, 255, 255, 255}};
  for (int k = 1; k < 6; ++k)
    if (h <= stops[k][0]) {
      const int span = stops[k][0] - stops[k - 1][0], t = h - stops[k - 1][0];
      std::array<int, 3> c;
      for (int i = 0; i < 3; ++i)
        c[i] = (stops[k - 1][i + 1] * (span - t) + stops[k][i + 1] * t + span / 2) / span;
      return c;
    }
  return {255, 255, 255};
}

TEST_F(Comparison, TheDifferenceFollowsTheGainAndTheLegendExactly) {
  constexpr int kWidth = 480, kHeight = 400;
  Scene scene = defaultScene();
  scene.subdivisions = 12;
  for (int gain : {1, 4, 32}) {
    FrameOptions o;
    o.comparison.layout = Layout::Difference;
    o.comparison.diffGain = gain;
    const Image heat = draw(planFrame(scene, o, kWidth, kHeight), 1);
    ASSERT_TRUE(renderer().differenceStats()) << "a difference frame has numbers";
    const DifferenceStats s = *renderer().differenceStats();
    const Image a = single(scene, SideShading::Gouraud, kWidth, kHeight, 1);
    const Image b = single(scene, SideShading::Phong, kWidth, kHeight, 1);
    Image expected(kWidth, kHeight);
    std::size_t eggPixels = 0, over4 = 0, over16 = 0;
    double sum = 0;
    int max = 0;
    // The egg's pixels: those a white and a black background leave alike (no MSAA here).
    Scene black = scene, white = scene;
    black.background = Colour(0);
    white.background = Colour(1);
    const Image onBlack = single(black, SideShading::Gouraud, kWidth, kHeight, 1);
    const Image onWhite = single(white, SideShading::Gouraud, kWidth, kHeight, 1);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(channel(a, x, y, c) - channel(b, x, y, c)));
        const auto colour = documentedHeat(std::min(255, gain * d));
        for (int c = 0; c < 3; ++c) expected.pixel(x, y)[c] = static_cast<std::uint8_t>(colour[c]);
        expected.pixel(x, y)[3] = 255;
        if (channel(onBlack, x, y, 0) != channel(onWhite, x, y, 0)) continue;
        ++eggPixels, sum += d, max = std::max(max, d), over4 += d > 4, over16 += d > 16;
      }
    const std::string name = "difference-gain" + std::to_string(gain);
    if (largestDifference(heat, expected) != 0)
      ADD_FAILURE() << name << ": " << writeFailureImages(name, heat, expected);
    std::printf("[%s] %zu egg pixels, mean %.3f, max %d, over 4 %.4f, over 16 %.4f\n", name.c_str(),
                s.eggPixels, s.mean, s.max, s.shareOver4, s.shareOver16);
    EXPECT_EQ(s.eggPixels, eggPixels);
    EXPECT_NEAR(s.mean, sum / eggPixels, 1e-9);
    EXPECT_EQ(s.max, max);
    EXPECT_NEAR(s.shareOver4, double(over4) / eggPixels, 1e-12);
    EXPECT_NEAR(s.shareOver16, double(over16) / eggPixels, 1e-12);
    EXPECT_GT(s.max, 16) << "at N = 12 Gouraud and Phong differ visibly";
  }
}

TEST_F(Comparison, TheReferenceIsConverged) {
  constexpr int kWidth = 640, kHeight = 400;
  Scene scene = defaultScene();
  scene.shading = Shading::Phong;
  Scene finer = scene;
  scene.subdivisions = kReferenceSubdivisions;
  finer.subdivisions = 2 * kReferenceSubdivisions;
  const Image reference = draw(planFrame(scene, {}, kWidth, kHeight), 4);
  const Image twice = draw(planFrame(finer, {}, kWidth, kHeight), 4);
  const Image mask = coverage(scene, kWidth, kHeight, 2);
  const ImageDifference d = compareImages(reference, twice, 2, &mask);
  std::printf("[reference] N = 1024 vs 2048: mean %.4f, max %d, share over 2 %.5f\n", d.meanDifference,
              d.maxDifference, d.shareOver);
  EXPECT_LT(d.meanDifference, 0.1);
  EXPECT_GT(d.comparedPixels, 20000u);
}

TEST_F(Comparison, ErrorAgainstNShowsPhongConvergingFasterAndAnalyticBelowIt) {
  ErrorCurve curve;
  curve.start(defaultScene(), kAllTerms, -1);
  OffscreenTarget target(ErrorCurve::kWidth, ErrorCurve::kHeight, ErrorCurve::kSamples);
  const ErrorCurve::DrawImage drawImage = [&](const FramePlan& plan, EggMeshCache& curveMeshes) {
    renderer().draw(plan, curveMeshes, target.target());
    return target.read();
  };
  while (curve.running()) curve.step(drawImage);
  const auto& points = curve.points();
  ASSERT_EQ(points.size(), std::size(ErrorCurve::kSubdivisions));
  for (const auto& p : points) {
    std::printf(
        "[error] N = %4d: Gouraud mean %6.3f (%.3f over 16), Phong mean %6.3f (%.3f over 16), "
        "analytic mean %6.3f (%.3f over 16)\n",
        p.subdivisions, p.gouraud.mean, p.gouraud.shareOver16, p.phong.mean, p.phong.shareOver16,
        p.analytic.mean, p.analytic.shareOver16);
    if (p.subdivisions >= 8) {
      EXPECT_LT(p.phong.mean, p.gouraud.mean) << "N = " << p.subdivisions;
    }
    // The exact normal leaves only the facets' error: below Phong's where there is one to speak of.
    if (p.subdivisions <= 64) {
      EXPECT_LT(p.analytic.mean, p.phong.mean) << "N = " << p.subdivisions;
    }
  }
  EXPECT_LT(points.back().phong.mean, 0.5) << "at N = 256 Phong is within half a step of the reference";
  EXPECT_GT(points.front().gouraud.mean, 4 * points.back().gouraud.mean) << "Gouraud converges too";
  EXPECT_TRUE(curve.measured(defaultScene(), kAllTerms, -1));
  Scene other = defaultScene();
  other.material.shininess = 5;
  EXPECT_FALSE(curve.measured(other, kAllTerms, -1)) << "the curve says whose scene it is";
}

}  // namespace
}  // namespace eggshade::testing
