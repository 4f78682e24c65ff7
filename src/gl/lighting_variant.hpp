// The compile-time constants of shaders/lighting.glsl: which program variant a scene needs.
#pragma once

#include <string>
#include <tuple>

#include "core/scene.hpp"

namespace eggshade {

// Everything lighting.glsl decides at compile time rather than per vertex or fragment. Programs
// are built per variant (and kept: switching back costs nothing); the light data, the material's
// colours and shininess, the camera stay uniforms, so dragging a slider never recompiles.
struct LightingVariant {
  int lightCount = 0;          // enabled lights, packed first: 0-8
  bool phongSpecular = false;  // false: Blinn (N·H); true: Phong (R·V)
  int termMask = 7;            // TermMask bits: 1 ambient, 2 diffuse, 4 specular
  bool srgbOutput = false;

  // "#define LIGHT_COUNT 2\n..." for the lines after #version.
  std::string defines() const;
  // "2 lights, Blinn, terms 7, linear output": which combination, for labels and error messages.
  std::string describe() const;
  friend bool operator<(const LightingVariant& a, const LightingVariant& b) {
    return std::tie(a.lightCount, a.phongSpecular, a.termMask, a.srgbOutput) <
           std::tie(b.lightCount, b.phongSpecular, b.termMask, b.srgbOutput);
  }
  friend bool operator==(const LightingVariant& a, const LightingVariant& b) { return !(a < b) && !(b < a); }
};

// The variant that draws `scene` with `termMask`.
LightingVariant lightingVariant(const Scene& scene, int termMask);

}  // namespace eggshade
