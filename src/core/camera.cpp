// Spherical positions, look-at view and perspective projection in double precision.
#include "core/camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "core/egg.hpp"

namespace eggshade {

glm::dvec3 sphericalPosition(double azimuthDeg, double elevationDeg, double distance) {
  const double a = glm::radians(azimuthDeg), e = glm::radians(elevationDeg);
  return distance * glm::dvec3(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a));
}

glm::dvec3 cameraPosition(const Camera& c) { return sphericalPosition(c.azimuth, c.elevation, c.distance); }
glm::dvec3 lightPosition(const Light& l) { return sphericalPosition(l.azimuth, l.elevation, l.distance); }

ViewProjection viewProjection(const Camera& camera, int width, int height) {
  ViewProjection vp;
  vp.eye = cameraPosition(camera);
  vp.view = glm::lookAt(vp.eye, glm::dvec3(0), glm::dvec3(0, 1, 0));
  // A near plane close to the egg's bounding sphere keeps depth precision; far leaves room for the
  // light markers, which may lie farther out.
  const double nearPlane = std::max(0.05, 0.5 * (camera.distance - kEggBoundingRadius));
  const double farPlane = camera.distance + 500.0;
  vp.projection = glm::perspective(glm::radians(camera.fov), double(width) / height, nearPlane, farPlane);
  return vp;
}

Ray pixelRay(const ViewProjection& vp, int width, int height, double x, double y) {
  const glm::dmat4 inverse = glm::inverse(vp.projection * vp.view);
  const double ndcX = 2.0 * (x + 0.5) / width - 1.0;
  const double ndcY = 1.0 - 2.0 * (y + 0.5) / height;
  glm::dvec4 far = inverse * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
  const glm::dvec3 target = glm::dvec3(far) / far.w;
  return {vp.eye, glm::normalize(target - vp.eye)};
}

}  // namespace eggshade
