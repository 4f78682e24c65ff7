// Shared set-up of the GL image tests: one debug core context (and the fixed-function oracle's
// compatibility context) for the whole test program, renders into images, and comparisons that
// write the actual, expected and diff images on failure.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/image.hpp"
#include "core/scene.hpp"
#include "fixed_function.hpp"
#include "gl/debug.hpp"
#include "gl/renderer.hpp"
#include "platform/egl_context.hpp"

namespace eggshade::testing {

// A test whose body runs with the core context current; any KHR_debug error or glGetError()
// during the test fails it.
class GlTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  // The scene rendered by eggshade's renderer (no MSAA, so pixels are exactly comparable).
  Image render(const Scene& scene, int width, int height, int termMask = kAllTerms);
  // A plan rendered by eggshade's renderer, into a target of the plan's size without MSAA.
  Image render(const FramePlan& plan);
  // The scene rendered by Mesa's fixed-function pipeline from the same mesh.
  Image renderFixedFunction(const Scene& scene, int width, int height);
  // Pixels covered by the egg (drawn once with a black and once with a white background; a
  // pixel that changes is background), eroded by `margin` pixels to leave out the silhouette.
  Image coverage(const Scene& scene, int width, int height, int margin, bool fixedFunction = false);
  Renderer& renderer();
  // The test program's meshes: the ones the renderer draws and the probe explains.
  EggMeshCache& meshes();
};

struct Tolerance {
  double maxMean;       // mean of the per-pixel max channel difference, in 0–255 steps
  int threshold;        // a pixel "differs" when a channel differs by more than this
  double maxShareOver;  // the share of pixels that may differ
};

// Compares inside `mask`; on failure writes NAME-{actual,expected,diff}.png under the failure
// directory and prints their paths. Returns the measured statistics (also printed).
ImageDifference expectSimilar(const std::string& name, const Image& actual, const Image& expected,
                              const Image& mask, const Tolerance& tolerance);
// Writes the three images for a failure and returns a message naming them.
std::string writeFailureImages(const std::string& name, const Image& actual, const Image& expected);
// Pixel value (0–255) of channel c at (x, y).
inline int channel(const Image& image, int x, int y, int c) { return image.pixel(x, y)[c]; }
// Mask intersection.
Image intersect(const Image& a, const Image& b);

}  // namespace eggshade::testing
