// The egg's analytic normal is written twice, in shaders/egg.glsl (the analytic shading's) and
// src/core/egg.cpp (the probe's, the mesh's): this test runs the GLSL on the GPU at random (u, v)
// and points, half of them near the poles u = 0, 1/2, 1 or on the seam, and compares it with
// the C++ at the same float inputs. The only difference is float against double: allowed 1e-4
// (measured: 1.5e-6 and 3.1e-6).
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <random>

#include "core/egg.hpp"
#include "support/gl_test.hpp"
#include "support/glsl_lighting.hpp"

namespace eggshade::testing {
namespace {

constexpr double kTolerance = 1e-4;
constexpr int kSamples = 10000;

class GlslEgg : public GlTest {};

// Random (u, v): half of them uniform, the others within 1e-7 to 1e-2 of a pole (on either side
// of u = 1/2) or exactly at one, and v now and then exactly 0 or 1 (the seam).
std::vector<glm::dvec2> randomParameters() {
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> unit(0, 1), exponent(-7, -2);
  std::vector<glm::dvec2> out;
  for (int k = 0; k < kSamples; ++k) {
    double u = unit(rng), v = unit(rng);
    if (k % 2 == 1) {
      const double pole = 0.5 * static_cast<int>(unit(rng) * 3);  // 0, 1/2 or 1
      const double offset = k % 10 == 1 ? 0.0 : std::pow(10.0, exponent(rng));
      u = pole == 0 ? offset : pole == 1 ? 1 - offset : pole + (unit(rng) < 0.5 ? -offset : offset);
    }
    if (k % 7 == 0) v = k % 14 == 0 ? 0.0 : 1.0;
    out.emplace_back(u, v);
  }
  return out;
}

// The largest |a − b| of two lists of vectors, with where it was.
struct Worst {
  double error = 0;
  std::size_t at = 0;
};
Worst largestDifference(const std::vector<glm::vec3>& gpu, const std::vector<glm::dvec3>& cpu) {
  Worst worst;
  for (std::size_t k = 0; k < gpu.size(); ++k) {
    const double error = glm::length(glm::dvec3(gpu[k]) - cpu[k]);
    if (!(error <= worst.error)) worst = {error, k};  // a NaN is the worst of all
  }
  return worst;
}

TEST_F(GlslEgg, TheNormalAtParametersIsTheCppOne) {
  GlslEggEvaluator glsl;
  std::vector<glm::vec3> inputs;
  std::vector<glm::dvec3> expected;
  for (const glm::dvec2& uv : randomParameters()) {
    inputs.emplace_back(glm::vec2(uv), 0.0f);
    expected.push_back(eggNormal(inputs.back().x, inputs.back().y));  // what the GPU is given, exactly
  }
  const std::vector<glm::vec3> gpu = glsl.evaluate(EggFunction::Normal, inputs);
  const Worst worst = largestDifference(gpu, expected);
  std::printf("[eggNormal] largest |GLSL - C++| %.2g at (u, v) = (%.9g, %.9g)\n", worst.error,
              inputs[worst.at].x, inputs[worst.at].y);
  EXPECT_LE(worst.error, kTolerance) << "at (u, v) = (" << inputs[worst.at].x << ", " << inputs[worst.at].y
                                     << "): GLSL " << gpu[worst.at].x << ", " << gpu[worst.at].y << ", "
                                     << gpu[worst.at].z;
}

TEST_F(GlslEgg, TheNormalAtAPointIsTheCppOneOnTheSurfaceAndInsideIt) {
  GlslEggEvaluator glsl;
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> depth(0.9, 1.0);
  std::vector<glm::vec3> points;
  std::vector<glm::dvec3> normals, parameters;
  int k = 0;
  for (const glm::dvec2& uv : randomParameters()) {
    glm::dvec3 p = eggPosition(uv.x, uv.y);
    // Every other point inside the surface, as a mesh triangle's points are: moved towards the
    // axis at the same height.
    if (k++ % 2) p = {p.x * depth(rng), p.y, p.z * depth(rng)};
    points.emplace_back(p);
    const glm::dvec3 given(points.back());  // what the GPU is given, exactly
    normals.push_back(eggNormalAt(given));
    double u = 0, v = 0;
    eggParameters(given, u, v);
    parameters.emplace_back(u, v, 0);
  }
  const auto gpuN = glsl.evaluate(EggFunction::NormalAt, points);
  const Worst normal = largestDifference(gpuN, normals);
  std::printf("[eggNormalAt] largest |GLSL - C++| %.2g at (%.9g, %.9g, %.9g)\n", normal.error,
              points[normal.at].x, points[normal.at].y, points[normal.at].z);
  EXPECT_LE(normal.error, kTolerance);
  // The parameters themselves: v jumps from 1 to 0 across the seam and u from u to 1 − u, so they
  // agree only where both twins pick the same half, which the same float inputs make them do.
  const Worst uv = largestDifference(glsl.evaluate(EggFunction::Parameters, points), parameters);
  std::printf("[eggParameters] largest |GLSL - C++| %.2g at (%.9g, %.9g, %.9g)\n", uv.error, points[uv.at].x,
              points[uv.at].y, points[uv.at].z);
  EXPECT_LE(uv.error, kTolerance);
}

}  // namespace
}  // namespace eggshade::testing
