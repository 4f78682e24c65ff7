// Runs shaders/lighting.glsl on the GPU at chosen points and reads the unclamped result back:
// how the tests keep the GLSL equation and the C++ one in agreement, without rasterisation.
#pragma once

#include <glm/vec3.hpp>
#include <map>
#include <vector>

#include "core/scene.hpp"
#include "gl/lighting_variant.hpp"
#include "gl/program.hpp"

namespace eggshade {

struct SurfaceSample {
  glm::vec3 position;
  glm::vec3 normal;
};

class GpuLightingProbe {
 public:
  explicit GpuLightingProbe(const ShaderLibrary& library = {});
  // lightingUnclamped(P, N, eye) of each sample, with the scene's uniforms and `termMask`: the
  // program is compiled for the scene's LightingVariant as the renderer's is (sRGB aside, which
  // comes after lightingUnclamped).
  std::vector<glm::vec3> evaluate(const Scene& scene, const std::vector<SurfaceSample>& samples,
                                  const glm::dvec3& eye, int termMask = 7);

 private:
  ShaderLibrary library_;
  std::map<LightingVariant, Program> programs_;
};

}  // namespace eggshade
