// Camera and light placement maths (docs/conventions.md): spherical positions, view and projection.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "core/scene.hpp"

namespace eggshade {

// d·(cos e·sin a, sin e, cos e·cos a) with a, e in degrees: azimuth 0, elevation 0 is on +z.
glm::dvec3 sphericalPosition(double azimuthDeg, double elevationDeg, double distance);

glm::dvec3 cameraPosition(const Camera& camera);
glm::dvec3 lightPosition(const Light& light);

// The matrices the renderer, the legacy oracle and the ray caster all use.
struct ViewProjection {
  glm::dmat4 view;        // world → eye
  glm::dmat4 projection;  // eye → clip
  glm::dvec3 eye;         // camera position in world space
};
ViewProjection viewProjection(const Camera& camera, int width, int height);

// The ray through the centre of pixel (x, y) counted from the top-left, in world space.
struct Ray {
  glm::dvec3 origin, direction;  // direction is unit length
};
Ray pixelRay(const ViewProjection& vp, int width, int height, double x, double y);

}  // namespace eggshade
