// LightingInputs → lighting.glsl's compile-time constants (and egg.glsl's one).
#include "gl/lighting_variant.hpp"

#include <cassert>

#include "core/egg.hpp"
#include "core/scene_rules.hpp"

namespace eggshade {

std::string LightingVariant::defines() const {
  assert(lightCount >= 0 && lightCount <= kMaxLights && termMask >= 0 && termMask <= kAllTerms);
  // MAX_LIGHTS sizes the uniform array: the scene's limit, not a number written in the GLSL;
  // MIN_LIGHTING_DISTANCE is the attenuation's least d, as Attenuation::factor takes it;
  // EGG_CENTRE_SHIFT is how far egg.glsl's surface is moved down (formatNumber writes "5.0": a
  // float literal, which GLSL ES needs, having no implicit conversions), EGG_BISECTIONS how many
  // halvings its eggParameters takes, as core's does.
  return "#define MAX_LIGHTS " + std::to_string(kMaxLights) + "\n#define MIN_LIGHTING_DISTANCE " +
         formatNumber(kMinLightingDistance) + "\n#define EGG_CENTRE_SHIFT " + formatNumber(kEggCentreShift) +
         "\n#define EGG_BISECTIONS " + std::to_string(kEggCentralBisections) + "\n#define LIGHT_COUNT " +
         std::to_string(lightCount) + "\n#define SPECULAR_MODEL " + (phongSpecular ? "1" : "0") +
         "\n#define TERM_MASK " + std::to_string(termMask) + "\n#define SRGB_OUTPUT " +
         (srgbOutput ? "1" : "0") + "\n";
}

std::string LightingVariant::describe() const {
  return std::to_string(lightCount) + (lightCount == 1 ? " light, " : " lights, ") +
         (phongSpecular ? "Phong" : "Blinn") + " specular, terms " + std::to_string(termMask) +
         (srgbOutput ? ", sRGB output" : ", linear output");
}

LightingVariant lightingVariant(const LightingInputs& in) {
  LightingVariant v;
  v.lightCount = static_cast<int>(in.lights.size());
  v.phongSpecular = in.specularModel == SpecularModel::Phong;
  v.termMask = in.terms;
  v.srgbOutput = in.srgb;
  return v;
}

}  // namespace eggshade
