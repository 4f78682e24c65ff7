// The specular lobe at a probed point (docs/viewer.md, the Probe window): one light's
// specular factor against the direction of view turned in the plane of N and L, for both models
// at the material's shininess, the diffuse cosine for contrast, and what Gouraud sampled at the
// three corners of the triangle under the point. Plain numbers, for the Probe window's plots and
// `eggshade probe`'s "lobe" object (docs/command-line.md).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "core/egg.hpp"
#include "core/lighting.hpp"
#include "core/probe.hpp"

namespace eggshade {

// The lobe's angles: every kLobeStepDegrees from -90 to 90 degrees (the horizon on both sides).
inline constexpr int kLobeStepDegrees = 1;
inline constexpr int kLobeSamples = 180 / kLobeStepDegrees + 1;

// A corner of the triangle under the point, lit as the Gouraud program lit it.
struct LobeCorner {
  // Its view direction's angle from its own mirror direction, degrees, positive away from its
  // normal (farther from it than its R is).
  double fromMirror = 0;
  double phong = 0, blinn = 0;  // the specular factor there, per model
};

struct SpecularLobe {
  int light = 0;  // the light's index in the scene
  // L's angle from N, degrees: L lies at -incidence in the plot's angles, R at +incidence.
  double incidence = 0;
  // Directions in the plane of N and L above the surface, degrees from N, positive on the mirror
  // direction's side: the lobe is the factor for a view from each of them.
  std::vector<double> angles;
  std::vector<double> phong;    // max(R·V, 0)^shininess (0 where the light is behind the surface)
  std::vector<double> blinn;    // max(N·H, 0)^shininess
  std::vector<double> diffuse;  // max(N·D, 0): the diffuse cosine for a light in each direction
  double viewAngle = 0;         // the camera's direction, projected into the plane, degrees from N
  double phongAtView = 0, blinnAtView = 0;  // the factors for the camera's own direction
  std::vector<LobeCorner> corners;          // the three corners of the probed triangle
};

// The lobe of `inputs.lights[light]` at the probed point, with the normal the probe's shading
// used; `mesh` is the one the probe hit (its triangle's corners). Nothing when the light is at
// the point itself (no direction to it).
std::optional<SpecularLobe> specularLobe(const ProbeResult& probe, const EggMesh& mesh,
                                         const LightingInputs& inputs, std::size_t light);
// The light (an index into `probe.lighting.lights`, as into the inputs' lights) whose specular
// share at the point is the largest, the first of equals; nothing when no light is lit.
std::optional<std::size_t> brightestSpecularLight(const ProbeResult& probe);
// The lobe the probe shows by default: of the light brightest in specular at the point, on the
// mesh the probe hit (from `meshes`, the frame's), lit by the frame's `inputs`.
std::optional<SpecularLobe> probeLobe(const ProbeResult& probe, EggMeshCache& meshes,
                                      const LightingInputs& inputs);

}  // namespace eggshade
