// The lighting equation (docs/conventions.md) in C++ (GLM): the reference the shaders are tested
// against. Its twin in GLSL is shaders/lighting.glsl; both read the same LightingInputs, and
// tests/gl/test_glsl_lighting.cpp keeps the two in step.
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "core/scene.hpp"
#include "core/terms.hpp"

namespace eggshade {

// A light the equation uses: one of the scene's enabled lights, with its world-space position.
struct LitLight {
  int sceneIndex = 0;      // position in Scene::lights, for labels
  glm::dvec3 position{0};  // world space (docs/conventions.md)
  Light light;             // colours and attenuation
  bool operator==(const LitLight&) const = default;
};

// Everything the equation reads, exactly as both twins read it: the C++ evaluateLighting below
// and lighting.glsl, whose uniforms and compile-time constants src/gl sets from this.
struct LightingInputs {
  std::vector<LitLight> lights;  // packed: the shaders' u_lights[0 … LIGHT_COUNT)
  Material material;
  Colour globalAmbient{0};
  SpecularModel specularModel = SpecularModel::Blinn;
  int terms = kAllTerms;  // TermBits: the parts of the equation in the result
  bool srgb = false;      // the output encoding (after clamping)
  bool operator==(const LightingInputs&) const = default;
};

// The scene's enabled lights packed first, in scene order; with `solo` naming a light, only that
// one (if it is enabled): the solo view draws a copy, the scene itself is not changed.
LightingInputs lightingInputs(const Scene& scene, int terms = kAllTerms, int solo = -1);

// One light's share at a surface point, already multiplied by its attenuation.
struct LightContribution {
  int index = 0;                 // the light's position in Scene::lights
  double distance = 0;           // surface point → light
  double attenuation = 0;        // 1 / (kc + kl·d + kq·d²), d at least kMinLightingDistance
  double nDotL = 0;              // unclamped N·L
  double specularBase = 0;       // N·H (blinn) or R·V (phong), clamped at 0
  glm::dvec3 toLight{0};         // L, unit (0 where the light is at the point)
  glm::dvec3 specularVector{0};  // H (blinn) or R (phong), unit (H is 0 where L = -V)
  Colour ambient{0}, diffuse{0}, specular{0};
};

struct LightingBreakdown {
  Colour emission{0};                     // material emission
  Colour globalAmbient{0};                // global ambient · material ambient
  std::vector<LightContribution> lights;  // one per LightingInputs::lights
  Colour total{0};                        // the sum of the selected terms, before clamping
};

// The specular factor of a light's contribution, before its colours and attenuation:
// specularBase^shininess (x^0 = 1 for every x, as GL defines it), and 0 where the light is behind
// the surface (N·L <= 0). The one definition evaluateLighting and the lobe (core/lobe) use.
double specularFactor(const LightContribution& contribution, double shininess);

// P: surface point, N: unit normal, eye: camera position, all in world space.
LightingBreakdown evaluateLighting(const LightingInputs& inputs, const glm::dvec3& P, const glm::dvec3& N,
                                   const glm::dvec3& eye);
// The colour written: clamped to [0,1], sRGB-encoded when the inputs ask for it.
Colour outputColour(const LightingInputs& inputs, const Colour& linearUnclamped);
// The sRGB transfer function of one channel in [0,1].
double srgbEncode(double linear);

}  // namespace eggshade
