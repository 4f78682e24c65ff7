// Scene → lighting.glsl's compile-time constants.
#include "gl/lighting_variant.hpp"

#include <cassert>

namespace eggshade {

std::string LightingVariant::defines() const {
  assert(lightCount >= 0 && lightCount <= 8 && termMask >= 0 && termMask <= 7);
  return "#define LIGHT_COUNT " + std::to_string(lightCount) + "\n#define SPECULAR_MODEL " +
         (phongSpecular ? "1" : "0") + "\n#define TERM_MASK " + std::to_string(termMask) +
         "\n#define SRGB_OUTPUT " + (srgbOutput ? "1" : "0") + "\n";
}

std::string LightingVariant::describe() const {
  return std::to_string(lightCount) + (lightCount == 1 ? " light, " : " lights, ") +
         (phongSpecular ? "Phong" : "Blinn") + " specular, terms " + std::to_string(termMask) +
         (srgbOutput ? ", sRGB output" : ", linear output");
}

LightingVariant lightingVariant(const Scene& scene, int termMask) {
  LightingVariant v;
  for (const Light& light : scene.lights) v.lightCount += light.enabled ? 1 : 0;
  v.phongSpecular = scene.specular == SpecularModel::Phong;
  v.termMask = termMask;
  v.srgbOutput = scene.srgb;
  return v;
}

}  // namespace eggshade
