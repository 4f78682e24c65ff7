// Ray casting against the analytic egg surface (not the mesh): the exact point under a pixel.
#pragma once

#include <glm/vec3.hpp>
#include <optional>

#include "core/camera.hpp"

namespace eggshade {

struct SurfaceHit {
  double u = 0, v = 0;     // parameters, u ∈ [0,1], v ∈ [0,1]
  glm::dvec3 position{0};  // world space, eggPosition(u, v)
  glm::dvec3 normal{0};    // eggNormal(u, v)
  double t = 0;            // distance along the ray
};

// The first intersection of the ray with the egg, to about 1e-9 in t.
std::optional<SurfaceHit> intersectEgg(const Ray& ray);

}  // namespace eggshade
