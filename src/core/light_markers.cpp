// Light markers on screen: their spots, picking, their world size and the edge arrows.
#include "core/light_markers.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec4.hpp>

#include "core/raycast.hpp"

namespace eggshade {
namespace {

glm::dvec4 toClip(const ViewProjection& camera, const glm::dvec3& position) {
  return camera.projection * camera.view * glm::dvec4(position, 1.0);
}

// The pixel a clip-space point in front of the eye projects to.
glm::dvec2 toPixel(const glm::dvec4& clip, const PixelRect& viewport) {
  return {viewport.x + (clip.x / clip.w * 0.5 + 0.5) * viewport.width,
          viewport.y + (0.5 - clip.y / clip.w * 0.5) * viewport.height};
}

bool inside(const PixelRect& r, const glm::dvec2& p) {
  return p.x >= r.x && p.x < r.x + r.width && p.y >= r.y && p.y < r.y + r.height;
}

// Whether the egg lies between the eye and `position`.
bool behindEgg(const ViewProjection& camera, const glm::dvec3& position) {
  const glm::dvec3 toLight = position - camera.eye;
  const double distance = glm::length(toLight);
  if (distance < 1e-9) return false;
  const auto hit = intersectEgg(Ray{camera.eye, toLight / distance});
  return hit && hit->t < distance;
}

}  // namespace

double markerWorldRadius(const ViewRegion& region, const glm::dvec3& centre, double pixels) {
  // A length r at eye depth w covers r · P[1][1] / w of NDC's height 2, i.e. of viewport.height / 2
  // pixels per unit.
  const double w = toClip(region.camera, centre).w;
  if (w <= 1e-9 || region.viewport.height <= 0) return 0;
  return pixels * 2 * w / (region.camera.projection[1][1] * region.viewport.height);
}

std::vector<MarkerSpot> markerSpots(const FramePlan& plan) {
  std::vector<MarkerSpot> spots;
  for (std::size_t k = 0; k < plan.regions.size(); ++k) {
    const ViewRegion& region = plan.regions[k];
    if (region.difference) continue;
    const PixelRect shown = intersect(region.viewport, region.scissor);
    for (const LitLight& lit : plan.lighting.lights) {
      const glm::dvec4 clip = toClip(region.camera, lit.position);
      if (clip.w <= 1e-9) continue;
      const glm::dvec2 centre = toPixel(clip, region.viewport);
      if (!inside(shown, centre) || behindEgg(region.camera, lit.position)) continue;
      spots.push_back({lit.sceneIndex, k, centre});
    }
  }
  return spots;
}

int markerAt(const FramePlan& plan, double x, double y, double grabPixels) {
  int best = -1;
  double bestDistance = grabPixels;
  for (const MarkerSpot& spot : markerSpots(plan)) {
    // Only the region under the pointer: a wipe's half shows its own markers.
    const ViewRegion* region = plan.regionAt(int(std::floor(x)), int(std::floor(y)));
    if (region != &plan.regions[spot.region]) continue;
    const double d = std::hypot(spot.centre.x - x, spot.centre.y - y);
    if (d <= bestDistance) best = spot.light, bestDistance = d;
  }
  return best;
}

glm::dvec2 lightAnglesUnder(const ViewRegion& region, double x, double y, const glm::dvec3& light) {
  const double distance = glm::length(light);
  const PixelRect& v = region.viewport;
  const Ray ray = pixelRay(region.camera, v.width, v.height, x - v.x - 0.5, y - v.y - 0.5);
  // |o + t·d| = r with |d| = 1: t² + 2(o·d)t + |o|² − r² = 0; the closest approach is at t = −o·d.
  const double b = glm::dot(ray.origin, ray.direction);
  const double c = glm::dot(ray.origin, ray.origin) - distance * distance;
  const double discriminant = b * b - c;
  glm::dvec3 p;
  if (discriminant >= 0) {
    const double root = std::sqrt(discriminant);
    // The light's side: nearer to the eye than the sphere's centre along the ray, or farther.
    const bool nearSide = glm::dot(light - ray.origin, ray.direction) <= -b;
    p = ray.origin + (nearSide ? -b - root : -b + root) * ray.direction;
  } else {
    p = ray.origin - b * ray.direction;  // nearest to the centre, outside the sphere
    p *= distance / std::max(glm::length(p), 1e-12);
  }
  const double elevation = glm::degrees(std::asin(std::clamp(p.y / distance, -1.0, 1.0)));
  return {glm::degrees(std::atan2(p.x, p.z)), elevation};
}

std::optional<EdgeArrow> edgeArrow(const ViewProjection& camera, const PixelRect& viewport,
                                   const PixelRect& visible, const glm::dvec3& position, double inset) {
  if (visible.empty()) return std::nullopt;
  const glm::dvec4 clip = toClip(camera, position);
  const glm::dvec2 centre(visible.x + visible.width / 2.0, visible.y + visible.height / 2.0);
  glm::dvec2 d;
  if (clip.w > 1e-9) {
    const glm::dvec2 at = toPixel(clip, viewport);
    if (inside(visible, at)) return std::nullopt;  // its marker shows
    d = at - centre;
  } else {
    // Behind the eye, x / w and y / w point the opposite way of the light; clip x and y
    // themselves (eye-space x and y, scaled) point its way. In pixels, y goes down.
    d = glm::dvec2(clip.x * viewport.width, -clip.y * viewport.height);
  }
  const double length = std::hypot(d.x, d.y);
  if (length < 1e-9) {
    if (clip.w > 1e-9) return std::nullopt;
    d = glm::dvec2(0, 1);  // straight behind the eye: any way is as good; down, towards the floor
  } else {
    d /= length;
  }
  // Where the ray from the centre leaves the visible rectangle, `inset` inside it.
  const double right = visible.x + visible.width, bottom = visible.y + visible.height;
  const double tx = d.x > 0   ? (right - inset - centre.x) / d.x
                    : d.x < 0 ? (visible.x + inset - centre.x) / d.x
                              : 1e300;
  const double ty = d.y > 0   ? (bottom - inset - centre.y) / d.y
                    : d.y < 0 ? (visible.y + inset - centre.y) / d.y
                              : 1e300;
  const double t = std::max(0.0, std::min(tx, ty));
  return EdgeArrow{centre + t * d, d};
}

}  // namespace eggshade
