// The egg is a surface of revolution about y: a point is inside when its distance from the axis
// is below the profile radius at its height. March the ray, then bisect the crossing.
#include "core/raycast.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/egg.hpp"

namespace eggshade {
namespace {

// Distance from the axis minus the profile radius at the point's height (negative inside).
double insideMeasure(const glm::dvec3& p) {
  const double h = p.y + kEggCentreShift;
  if (h < 0.0 || h > kEggHeight) return 1.0;
  return std::hypot(p.x, p.z) - eggRingRadius(p.y);
}

}  // namespace

std::optional<SurfaceHit> intersectEgg(const Ray& ray) {
  // Clip the ray to the egg's bounding sphere.
  const double kBound = kEggBoundingRadius;
  const double b = glm::dot(ray.origin, ray.direction);
  const double c = glm::dot(ray.origin, ray.origin) - kBound * kBound;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double tEnter = std::max(0.0, -b - std::sqrt(disc)), tExit = -b + std::sqrt(disc);
  if (tExit <= 0) return std::nullopt;
  const double step = 1e-3;
  double previous = tEnter;
  for (double t = tEnter; t <= tExit + step; t += step) {
    if (insideMeasure(ray.origin + t * ray.direction) <= 0) {
      double lo = previous, hi = t;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (insideMeasure(ray.origin + mid * ray.direction) <= 0 ? hi : lo) = mid;
      }
      SurfaceHit hit;
      hit.t = hi;
      eggParameters(ray.origin + hi * ray.direction, hit.u, hit.v);
      hit.position = eggPosition(hit.u, hit.v);
      hit.normal = eggNormal(hit.u, hit.v);
      return hit;
    }
    previous = t;
  }
  return std::nullopt;
}

}  // namespace eggshade
