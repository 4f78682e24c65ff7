// The compile-time constants of shaders/lighting.glsl: which program variant a frame needs.
#pragma once

#include <string>
#include <tuple>

#include "core/lighting.hpp"

namespace eggshade {

// Everything lighting.glsl decides at compile time rather than per vertex or fragment. Programs
// are built per variant (and kept: switching back costs nothing); the light data, the material's
// colours and shininess, the camera stay uniforms, so dragging a slider never recompiles.
struct LightingVariant {
  int lightCount = 0;          // LightingInputs::lights.size(): 0 to kMaxLights
  bool phongSpecular = false;  // false: Blinn (N·H); true: Phong (R·V)
  int termMask = kAllTerms;    // TermBits
  bool srgbOutput = false;

  // "#define MAX_LIGHTS 8\n#define MIN_LIGHTING_DISTANCE 0.001\n#define EGG_CENTRE_SHIFT 5.0\n
  // #define LIGHT_COUNT 2\n..." for the lines after #version.
  std::string defines() const;
  // "2 lights, Blinn, terms 7, linear output": which combination, for labels and error messages.
  std::string describe() const;
  friend bool operator<(const LightingVariant& a, const LightingVariant& b) {
    return std::tie(a.lightCount, a.phongSpecular, a.termMask, a.srgbOutput) <
           std::tie(b.lightCount, b.phongSpecular, b.termMask, b.srgbOutput);
  }
  friend bool operator==(const LightingVariant& a, const LightingVariant& b) { return !(a < b) && !(b < a); }
};

// The variant that evaluates `inputs`.
LightingVariant lightingVariant(const LightingInputs& inputs);

}  // namespace eggshade
