// The specular lobe at a probed point: the factors of lighting.cpp's own equation for view
// directions turned about the plane of N and L, and at the corners Gouraud lit.
#include "core/lobe.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace eggshade {
namespace {

constexpr double kDegrees = 180 / std::numbers::pi;

// The inputs of one light, lit with `model`: the equation's factors for that light alone.
LightingInputs oneLight(const LightingInputs& inputs, std::size_t light, SpecularModel model) {
  LightingInputs one = inputs;
  one.lights = {inputs.lights[light]};
  one.specularModel = model;
  return one;
}

// The specular factor of the one light of `inputs` at P with normal N, seen from `eye`.
double factorAt(const LightingInputs& inputs, const glm::dvec3& P, const glm::dvec3& N,
                const glm::dvec3& eye) {
  const LightingBreakdown b = evaluateLighting(inputs, P, N, eye);
  return specularFactor(b.lights.front(), inputs.material.shininess);
}

// A unit vector perpendicular to `n`.
glm::dvec3 anyPerpendicular(const glm::dvec3& n) {
  const glm::dvec3 axis = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(n, axis));
}

}  // namespace

std::optional<SpecularLobe> specularLobe(const ProbeResult& probe, const EggMesh& mesh,
                                         const LightingInputs& inputs, std::size_t light) {
  const glm::dvec3 P = probe.position, N = glm::normalize(probe.normal);
  const glm::dvec3 toLight = inputs.lights[light].position - P;
  if (glm::length(toLight) == 0) return std::nullopt;
  const glm::dvec3 L = glm::normalize(toLight), V = glm::normalize(probe.eye - P);
  const glm::dvec3 R = glm::reflect(-L, N);
  // The plane of N and L (of N and V when L is along N, any plane through N when both are).
  glm::dvec3 across = glm::cross(N, L);
  if (glm::length(across) < 1e-9) across = glm::cross(N, V);
  const glm::dvec3 planeNormal = glm::length(across) < 1e-9 ? anyPerpendicular(N) : glm::normalize(across);
  // In the plane, perpendicular to N, on the mirror direction's side: a positive angle turns N
  // towards R (at normal incidence either way is the same).
  glm::dvec3 towardsR = glm::cross(planeNormal, N);
  if (glm::dot(towardsR, R) < 0) towardsR = -towardsR;
  const auto turned = [&](const glm::dvec3& from, const glm::dvec3& side, double degrees) {
    const double a = degrees / kDegrees;
    return from * std::cos(a) + side * std::sin(a);
  };
  const LightingInputs phong = oneLight(inputs, light, SpecularModel::Phong);
  const LightingInputs blinn = oneLight(inputs, light, SpecularModel::Blinn);

  SpecularLobe lobe;
  lobe.light = inputs.lights[light].sceneIndex;
  lobe.incidence = std::acos(std::clamp(glm::dot(N, L), -1.0, 1.0)) * kDegrees;
  for (int k = 0; k < kLobeSamples; ++k) {
    const double angle = -90.0 + k * kLobeStepDegrees;
    const glm::dvec3 direction = turned(N, towardsR, angle);
    const glm::dvec3 eye = P + direction;  // the equation reads the direction only
    lobe.angles.push_back(angle);
    lobe.phong.push_back(factorAt(phong, P, N, eye));
    lobe.blinn.push_back(factorAt(blinn, P, N, eye));
    lobe.diffuse.push_back(std::max(glm::dot(N, direction), 0.0));
  }
  const glm::dvec3 inPlane = V - planeNormal * glm::dot(V, planeNormal);
  lobe.viewAngle = std::atan2(glm::dot(inPlane, towardsR), glm::dot(inPlane, N)) * kDegrees;
  lobe.phongAtView = factorAt(phong, P, N, probe.eye);
  lobe.blinnAtView = factorAt(blinn, P, N, probe.eye);
  // The corners as the Gouraud program lights them: each its own position, normal and R.
  for (int k = 0; k < 3; ++k) {
    const EggVertex& corner = mesh.vertices[mesh.indices[3 * probe.triangle + k]];
    const glm::dvec3 Pk(corner.position), Nk = glm::normalize(glm::dvec3(corner.normal));
    const glm::dvec3 Lk = glm::normalize(inputs.lights[light].position - Pk);
    const glm::dvec3 Rk = glm::reflect(-Lk, Nk), Vk = glm::normalize(probe.eye - Pk);
    const double apart = std::acos(std::clamp(glm::dot(Rk, Vk), -1.0, 1.0)) * kDegrees;
    LobeCorner c;
    c.fromMirror = glm::dot(Vk, Nk) < glm::dot(Rk, Nk) ? apart : -apart;  // away from Nk: positive
    c.phong = factorAt(phong, Pk, Nk, probe.eye);
    c.blinn = factorAt(blinn, Pk, Nk, probe.eye);
    lobe.corners.push_back(c);
  }
  return lobe;
}

std::optional<SpecularLobe> probeLobe(const ProbeResult& probe, EggMeshCache& meshes,
                                      const LightingInputs& inputs) {
  const std::optional<std::size_t> light = brightestSpecularLight(probe);
  if (!light) return std::nullopt;
  return specularLobe(probe, meshes.get(probe.subdivisions), inputs, *light);
}

std::optional<std::size_t> brightestSpecularLight(const ProbeResult& probe) {
  std::optional<std::size_t> best;
  double largest = 0;
  for (std::size_t k = 0; k < probe.lighting.lights.size(); ++k) {
    const Colour& s = probe.lighting.lights[k].specular;
    const double share = s.x + s.y + s.z;
    if (!best || share > largest) best = k, largest = share;
  }
  return best;
}

}  // namespace eggshade
