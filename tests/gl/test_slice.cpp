// The intensity slice against what it claims (docs/viewer.md, "Teaching tools"): a Gouraud curve is
// straight between the reported crossings and passes through their colours; a Phong curve at
// N = 64 follows the reference. Drawn by the renderer and sampled as the window and the command
// sample it (gl/slice_drawing.hpp).
#include "core/slice.hpp"
#include "gl/slice_drawing.hpp"
#include "support/gl_test.hpp"

namespace eggshade::testing {
namespace {

constexpr int kWidth = 400, kHeight = 300;

class IntensitySliceTest : public GlTest {
 protected:
  IntensitySlice slice(const Scene& scene, const SliceLine& line, int samples = 1) {
    const FramePlan plan = planFrame(scene, {}, kWidth, kHeight);
    const SliceLooks looks =
        sliceLooks(plan, 0, lookOf(SideShading::Gouraud, scene), lookOf(SideShading::Phong, scene));
    const SliceImages images =
        drawSliceImages(renderer(), meshes(), plan, plan.regions.front(), looks, samples);
    return sliceOf(images, plan, plan.regions.front(), meshes(), line);
  }
};

std::vector<Scene> sliceScenes() {
  Scene a = defaultScene();
  a.subdivisions = 8;
  Scene b = defaultScene();
  b.subdivisions = 16;
  b.material.shininess = 60;
  b.camera.azimuth = 35;
  return {a, b};
}
// A row, a column, and two slanted lines. On a row or a column every sample is a pixel centre:
// a straight line of 8-bit values has second differences of −1, 0 or 1 (its rounding). Between
// centres a sample mixes two rounded pixels (each ±0.5 step): ±2.
struct TestLine {
  SliceLine line;
  double straightness;
};
const TestLine kLines[] = {{{{0, 150}, {399, 150}}, 1.0},
                           {{{200, 0}, {200, 299}}, 1.0},
                           {{{0, 120}, {399, 170}}, 2.0},
                           {{{230, 0}, {170, 299}}, 2.0}};

// Second differences of a Gouraud curve, per channel, where three neighbouring samples lie on
// one triangle (no crossing between the first and the last, nor within a pixel of them): ±1
// step, the 8-bit rounding of a straight line. Sum over all of them: the curve has pieces.
TEST_F(IntensitySliceTest, GouraudIsStraightBetweenTheCrossings) {
  for (const Scene& scene : sliceScenes())
    for (const auto& [line, tolerance] : kLines) {
      const IntensitySlice s = slice(scene, line);
      const double pixel = 1.0 / (s.samples.size() - 1);
      int checked = 0;
      // Where the egg's surface turns away towards its outline, perspective-correct interpolation
      // bends the colour in the view's pixels (by up to 0.2 step per pixel at N = 16, measured
      // 10 pixels in from the outline on a 146-pixel chord, enough to round into a second
      // difference of 2): the samples in the outer eighth of the chord on each side are left out.
      const double enters = s.crossings.front().t, leaves = s.crossings.back().t;
      const double rim = (leaves - enters) / 8;
      for (std::size_t k = 1; k + 1 < s.samples.size(); ++k) {
        bool near = s.samples[k].t < enters + rim || s.samples[k].t > leaves - rim;
        for (const SliceCrossing& c : s.crossings)
          near |= c.t > s.samples[k - 1].t - pixel && c.t < s.samples[k + 1].t + pixel;
        if (near || !s.left.onEgg[k - 1] || !s.left.onEgg[k] || !s.left.onEgg[k + 1]) continue;
        ++checked;
        for (int ch = 0; ch < 3; ++ch) {
          const double second =
              s.left.values[k - 1][ch] - 2 * s.left.values[k][ch] + s.left.values[k + 1][ch];
          EXPECT_LE(std::abs(second), tolerance + 1e-9)
              << "N = " << scene.subdivisions << ", the line from " << line.from.x << "," << line.from.y
              << " to " << line.to.x << "," << line.to.y << ": sample " << k << " channel " << ch
              << " values " << s.left.values[k - 1][ch] << " " << s.left.values[k][ch] << " "
              << s.left.values[k + 1][ch];
        }
      }
      EXPECT_GT(checked, 20);
    }
}

// At each crossing away from the silhouette, the curve before it, continued to the crossing from
// its two last samples, reaches the colour Gouraud draws at the crossing: within 1.5 steps on a
// row or a column (the last sample's rounding, ±0.5, and the slope's, ±1 over up to one step),
// 2.5 on a slanted line (each sample mixes two rounded pixels).
TEST_F(IntensitySliceTest, GouraudPassesThroughTheCrossingsColours) {
  for (const Scene& scene : sliceScenes())
    for (const auto& [line, straightness] : kLines) {
      const double tolerance = straightness == 1.0 ? 1.5 : 2.5;
      const IntensitySlice s = slice(scene, line);
      const double step = 1.0 / (s.samples.size() - 1);
      int checked = 0;
      for (std::size_t n = 0; n < s.crossings.size(); ++n) {
        const SliceCrossing& c = s.crossings[n];
        if (c.silhouette) continue;
        // The two samples before the crossing, both after the previous crossing.
        const std::size_t k = static_cast<std::size_t>(c.t / step);
        if (k < 1 || k + 1 >= s.samples.size()) continue;
        const double previous = n > 0 ? s.crossings[n - 1].t : -1;
        if (s.samples[k - 1].t <= previous + step || !s.left.onEgg[k - 1] || !s.left.onEgg[k]) continue;
        ++checked;
        for (int ch = 0; ch < 3; ++ch) {
          const double v0 = s.left.values[k - 1][ch], v1 = s.left.values[k][ch];
          const double continued = v1 + (v1 - v0) * (c.t - s.samples[k].t) / step;
          EXPECT_NEAR(continued, c.colour[ch] * 255, tolerance)
              << "crossing at t = " << c.t << " channel " << ch;
        }
      }
      EXPECT_GT(checked, 3);
    }
}

// Phong at N = 64 against the reference along the same lines: within 2 steps wherever both
// images show the egg wholly and the sample is 3 pixels or more from the silhouette; with 4x
// multisampling too (the viewer's and the command's default: an outline pixel the egg covers in
// part mixes in the background, and is not on the egg).
TEST_F(IntensitySliceTest, PhongFollowsTheReferenceAtN64) {
  Scene scene = defaultScene();
  scene.subdivisions = 64;
  for (const TestLine& test : kLines)
    for (int samples : {1, 4}) {
      const IntensitySlice s = slice(scene, test.line, samples);
      const double pixel = 1.0 / (s.samples.size() - 1);
      int checked = 0;
      double worst = 0;
      for (std::size_t k = 0; k < s.samples.size(); ++k) {
        bool nearSilhouette = false;
        for (const SliceCrossing& c : s.crossings)
          nearSilhouette |= c.silhouette && std::abs(c.t - s.samples[k].t) < 3 * pixel;
        if (nearSilhouette || !s.right.onEgg[k] || !s.reference.onEgg[k]) continue;
        ++checked;
        for (int ch = 0; ch < 3; ++ch)
          worst = std::max(worst, std::abs(s.right.values[k][ch] - s.reference.values[k][ch]));
      }
      EXPECT_GT(checked, 50);
      EXPECT_LE(worst, 2.0) << samples << " samples";
    }
}

// Gouraud at N = 8 misses the highlight's peak the reference has on the row through it (the
// command's default line).
TEST_F(IntensitySliceTest, GouraudMissesThePeakAtN8) {
  Scene scene = defaultScene();
  scene.subdivisions = 8;
  const FramePlan plan = planFrame(scene, {}, kWidth, kHeight);
  const SliceLooks looks =
      sliceLooks(plan, 0, lookOf(SideShading::Gouraud, scene), lookOf(SideShading::Phong, scene));
  const SliceImages images = drawSliceImages(renderer(), meshes(), plan, plan.regions.front(), looks, 1);
  const IntensitySlice s = sliceOf(images, plan, plan.regions.front(), meshes(), defaultSliceLine(images));
  double gouraud = 0, reference = 0;
  for (std::size_t k = 0; k < s.samples.size(); ++k) {
    gouraud = std::max(gouraud, luminance(s.left.values[k]));
    reference = std::max(reference, luminance(s.reference.values[k]));
  }
  EXPECT_GT(reference - gouraud, 20);
}

}  // namespace
}  // namespace eggshade::testing
