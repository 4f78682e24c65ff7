// OpenGL 2.1 fixed-function lighting with a local viewer, term by term.
#include "core/lighting.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/camera.hpp"

namespace eggshade {
namespace {

// v / |v|, or 0 for a zero vector: a light exactly at the surface point (L), an eye there (V), or
// a light exactly opposite the eye (L + V) has no direction, and normalize() would give NaN.
// The GLSL twin does the same (shaders/lighting.glsl).
glm::dvec3 directionOf(const glm::dvec3& v) {
  const double length = glm::length(v);
  return length > 0 ? v / length : glm::dvec3(0);
}

}  // namespace

LightingInputs lightingInputs(const Scene& scene, int terms, int solo) {
  LightingInputs in;
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    const bool drawn = light.enabled && (solo < 0 || solo >= static_cast<int>(scene.lights.size()) ||
                                         static_cast<int>(i) == solo);
    if (drawn) in.lights.push_back({static_cast<int>(i), lightPosition(light), light});
  }
  assert(in.lights.size() <= static_cast<std::size_t>(kMaxLights));
  in.material = scene.material;
  in.globalAmbient = scene.globalAmbient;
  in.specularModel = scene.specularModel;
  in.terms = terms;
  in.srgb = scene.srgb;
  return in;
}

double specularFactor(const LightContribution& c, double shininess) {
  if (c.nDotL <= 0) return 0;
  // GL defines x^0 = 1 even for x = 0 (GLSL's pow leaves it undefined, so the shader special-cases it).
  return shininess == 0 ? 1.0 : std::pow(c.specularBase, shininess);
}

LightingBreakdown evaluateLighting(const LightingInputs& in, const glm::dvec3& P, const glm::dvec3& N,
                                   const glm::dvec3& eye) {
  const Material& m = in.material;
  LightingBreakdown out;
  out.emission = m.emission;
  out.globalAmbient = in.globalAmbient * m.ambient;
  Colour ambient = out.emission + out.globalAmbient, diffuse(0), specular(0);
  const glm::dvec3 V = directionOf(eye - P);
  for (const LitLight& lit : in.lights) {
    const Light& light = lit.light;
    LightContribution c;
    c.index = lit.sceneIndex;
    const glm::dvec3 toLight = lit.position - P;
    c.distance = glm::length(toLight);
    c.attenuation = light.attenuation.factor(c.distance);  // d at least kMinLightingDistance
    c.toLight = directionOf(toLight);
    c.nDotL = glm::dot(N, c.toLight);
    if (in.specularModel == SpecularModel::Blinn) {
      c.specularVector = directionOf(c.toLight + V);
      c.specularBase = std::max(glm::dot(N, c.specularVector), 0.0);
    } else {
      c.specularVector = glm::reflect(-c.toLight, N);
      c.specularBase = std::max(glm::dot(c.specularVector, V), 0.0);
    }
    // Grouped as the shaders do: the light's terms (shaders/equation.glsl), then its attenuation.
    c.ambient = c.attenuation * (light.ambient * m.ambient);
    c.diffuse = c.attenuation * (std::max(c.nDotL, 0.0) * light.diffuse * m.diffuse);
    c.specular = c.attenuation * (specularFactor(c, m.shininess) * light.specular * m.specular);
    ambient += c.ambient;
    diffuse += c.diffuse;
    specular += c.specular;
    out.lights.push_back(c);
  }
  if (in.terms & kAmbientTerm) out.total += ambient;
  if (in.terms & kDiffuseTerm) out.total += diffuse;
  if (in.terms & kSpecularTerm) out.total += specular;
  return out;
}

double srgbEncode(double x) { return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055; }

Colour outputColour(const LightingInputs& in, const Colour& linear) {
  Colour c = glm::clamp(linear, 0.0, 1.0);
  if (in.srgb)
    for (int k = 0; k < 3; ++k) c[k] = srgbEncode(c[k]);
  return c;
}

}  // namespace eggshade
