// A test harness for the GLSL twins of the C++: runs shaders/lighting.glsl (the lighting
// equation) or shaders/egg.glsl (the egg's analytic normal) on the GPU at chosen inputs and reads
// the float results back, without rasterising the egg.
#pragma once

#include <glm/vec3.hpp>
#include <map>
#include <vector>

#include "core/lighting.hpp"
#include "gl/lighting_variant.hpp"
#include "gl/program.hpp"

namespace eggshade::testing {

struct SurfaceSample {
  glm::vec3 position;
  glm::vec3 normal;
};

class GlslLightingEvaluator {
 public:
  // lighting.glsl from `library` (the embedded one by default), the harness's own two shaders
  // from tests/support/shaders.
  explicit GlslLightingEvaluator(const ShaderLibrary& library = {});
  // lightingUnclamped(P, N, eye) of each sample with `inputs` (the program is compiled for their
  // LightingVariant as the renderer's is; the sRGB encoding comes after lightingUnclamped).
  std::vector<glm::vec3> evaluate(const LightingInputs& inputs, const std::vector<SurfaceSample>& samples,
                                  const glm::dvec3& eye);

 private:
  ShaderLibrary library_;
  std::map<LightingVariant, Program> programs_;
};

// Which function of egg.glsl GlslEggEvaluator runs on each input (the numbers of
// tests/support/shaders/glsl_egg.vert's u_function).
enum class EggFunction {
  Normal = 0,      // eggNormal(input.xy as (u, v))
  NormalAt = 1,    // eggNormalAt(input as a point)
  Parameters = 2,  // eggParameters(input as a point), as (u, v, 0)
};

class GlslEggEvaluator {
 public:
  // The embedded egg.glsl, the harness's glsl_egg.vert and glsl_lighting.frag.
  GlslEggEvaluator();
  std::vector<glm::vec3> evaluate(EggFunction function, const std::vector<glm::vec3>& inputs);

 private:
  Program program_;
};

// Draws one point per sample (attributes 0 and 1: position and normal) with `program`, whose
// vertex stage puts point k at pixel (k mod u_targetWidth, k / u_targetWidth) of a float target
// (it sets those two uniforms; the program's others are set already), and reads the results back.
std::vector<glm::vec3> drawSamplePoints(Program& program, const std::vector<SurfaceSample>& samples);

}  // namespace eggshade::testing
