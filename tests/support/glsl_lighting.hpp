// A test harness for the GLSL twin of the lighting equation: runs shaders/lighting.glsl on the
// GPU at chosen points and reads the unclamped result back, without rasterising the egg.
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

}  // namespace eggshade::testing
