// The lighting probe: which surface point a pixel of a frame shows, and the equation there term
// by term — computed as the shaders compute it, from the mesh triangle under the pixel (not the
// analytic surface), so that in Phong mode it reproduces the rendered pixel.
#pragma once

#include <optional>

#include "core/egg.hpp"
#include "core/frame_plan.hpp"
#include "core/lighting.hpp"

namespace eggshade {

struct ProbeResult {
  double u = 0, v = 0;               // the analytic parameters of the point (eggParameters)
  glm::dvec3 position{0};            // on the mesh triangle, world space
  glm::dvec3 normal{0};              // the normal the shading uses: interpolated and renormalised
                                     // (Phong, Gouraud), the triangle's own (Flat) or the
                                     // surface's at the point (Analytic: eggNormalAt)
  glm::dvec3 surfaceNormal{0};       // the analytic normal at (u, v)
  glm::dvec3 eye{0};                 // the camera of the pixel's region
  Shading shading = Shading::Phong;  // of the pixel's region
  SpecularModel specular = SpecularModel::Blinn;  // the region's (a comparison side's own or the scene's)
  std::size_t triangle = 0;                       // index of the triangle hit
  int subdivisions = 0;                           // of the mesh it is a triangle of
  LightingBreakdown lighting;  // at position with normal, seen from the camera; its total is
                               // the selected terms before clamping
  Colour shaded{0};            // what the shading mode writes (0–1): per-pixel total for
                               // Phong and Flat, the interpolated clamped vertex colours for Gouraud
};

// What the Gouraud program computes at `vertex` seen from `eye`: the equation lit there with its
// normal, clamped to [0, 1] (the rasteriser interpolates this; the output transfer comes after).
// The probe's Gouraud colour and the slice's crossings are made of it.
Colour gouraudVertexColour(const LightingInputs& inputs, const EggVertex& vertex, const glm::dvec3& eye);

// The probe of pixel (x, y) from the top-left of the frame `plan` describes, with the mesh of
// the look of the region there (from `meshes`, the meshes the frame was drawn with). Empty when
// the pixel shows background. A difference region is explained with its left look.
std::optional<ProbeResult> probePixel(const FramePlan& plan, EggMeshCache& meshes, int x, int y);

}  // namespace eggshade
