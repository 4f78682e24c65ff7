// The lighting equation of CONTRACT 4 in C++ (GLM): the reference the shaders are tested against.
// Its twin in GLSL is shaders/lighting.glsl; tests/test_glsl_lighting.cpp keeps the two in step.
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "core/scene.hpp"

namespace eggshade {

// One light's share at a surface point, already multiplied by its attenuation.
struct LightContribution {
  int index = 0;                 // position in Scene::lights
  double distance = 0;           // surface point → light
  double attenuation = 0;        // 1 / (kc + kl·d + kq·d²)
  double nDotL = 0;              // unclamped N·L
  double specularBase = 0;       // N·H (blinn) or R·V (phong), clamped at 0
  glm::dvec3 toLight{0};         // L, unit
  glm::dvec3 specularVector{0};  // H (blinn) or R (phong), unit
  Colour ambient{0}, diffuse{0}, specular{0};
};

struct LightingBreakdown {
  Colour emission{0};                     // material emission
  Colour globalAmbient{0};                // scene ambient · material ambient
  std::vector<LightContribution> lights;  // enabled lights only
  Colour total{0};                        // the sum, before clamping
};

// P: surface point, N: unit normal, eye: camera position, all in world space.
LightingBreakdown evaluateLighting(const Scene& scene, const glm::dvec3& P, const glm::dvec3& N,
                                   const glm::dvec3& eye);
// The colour written (clamped to [0,1], sRGB-encoded when the scene asks for it).
Colour outputColour(const Scene& scene, const Colour& linearUnclamped);
// The sRGB transfer function of one channel in [0,1].
double srgbEncode(double linear);

}  // namespace eggshade
