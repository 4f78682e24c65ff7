// The lighting probe: which surface point a pixel shows, and the equation there term by term —
// computed as the shaders compute it, from the mesh triangle under the pixel (not the analytic
// surface), so that in Phong mode it reproduces the rendered pixel.
#pragma once

#include <optional>

#include "core/egg.hpp"
#include "core/lighting.hpp"
#include "core/scene.hpp"

namespace eggshade {

struct ProbeResult {
  double u = 0, v = 0;             // the analytic parameters of the point (eggParameters)
  glm::dvec3 position{0};          // on the mesh triangle, world space
  glm::dvec3 normal{0};            // the normal the shading uses: interpolated and renormalised
                                   // (Phong, Gouraud) or the triangle's own (Flat)
  glm::dvec3 surfaceNormal{0};     // the analytic normal at (u, v)
  std::size_t triangle = 0;        // index of the triangle hit
  LightingBreakdown lighting;      // at position with normal, seen from the camera
  Colour total{0};                 // the selected terms, before clamping
  Colour shaded{0};                // what the shading mode writes (0–1): per-pixel total for
                                   // Phong and Flat, the interpolated clamped vertex colours for Gouraud
};

// The probe of pixel (x, y) from the top-left of a width×height image of `scene` drawn with
// `mesh` (which must be buildEggMesh(scene.subdivisions)). Empty when the pixel shows background.
std::optional<ProbeResult> probePixel(const Scene& scene, const EggMesh& mesh, int width, int height, int x,
                                      int y, int termMask = 7);

// The sum of the selected terms (1 ambient with emission and global ambient, 2 diffuse, 4 specular).
Colour selectedTerms(const LightingBreakdown& lighting, int termMask);

}  // namespace eggshade
