// Ray–triangle intersection (Möller–Trumbore) over the mesh, then barycentric interpolation of
// exactly the attributes the shaders interpolate.
#include "core/probe.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "core/camera.hpp"
#include "core/raycast.hpp"

namespace eggshade {
namespace {

struct TriangleHit {
  double t, b1, b2;  // distance and barycentric weights of the second and third vertex
};

std::optional<TriangleHit> intersect(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b,
                                     const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 p = glm::cross(ray.direction, e2);
  const double det = glm::dot(e1, p);
  if (det <= 1e-300) return std::nullopt;  // back-facing or parallel: culled like the renderer does
  const glm::dvec3 s = ray.origin - a;
  const double b1 = glm::dot(s, p) / det;
  if (b1 < 0 || b1 > 1) return std::nullopt;
  const glm::dvec3 q = glm::cross(s, e1);
  const double b2 = glm::dot(ray.direction, q) / det;
  if (b2 < 0 || b1 + b2 > 1) return std::nullopt;
  const double t = glm::dot(e2, q) / det;
  if (t <= 0) return std::nullopt;
  return TriangleHit{t, b1, b2};
}

}  // namespace

Colour gouraudVertexColour(const LightingInputs& inputs, const EggVertex& vertex, const glm::dvec3& eye) {
  const LightingBreakdown at =
      evaluateLighting(inputs, glm::dvec3(vertex.position), glm::normalize(glm::dvec3(vertex.normal)), eye);
  return glm::clamp(at.total, 0.0, 1.0);
}

std::optional<ProbeResult> probePixel(const FramePlan& plan, EggMeshCache& meshes, int x, int y) {
  const ViewRegion* region = plan.regionAt(x, y);
  if (!region || !region->shows(x, y)) return std::nullopt;
  const EggMesh& mesh = meshes.get(region->look.subdivisions);
  const Ray ray = regionRay(*region, x, y);
  std::optional<TriangleHit> best;
  std::size_t bestTriangle = 0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const glm::dvec3 a(mesh.vertices[mesh.indices[3 * t]].position),
        b(mesh.vertices[mesh.indices[3 * t + 1]].position),
        c(mesh.vertices[mesh.indices[3 * t + 2]].position);
    const auto hit = intersect(ray, a, b, c);
    if (hit && (!best || hit->t < best->t)) best = hit, bestTriangle = t;
  }
  if (!best) return std::nullopt;

  const EggVertex& va = mesh.vertices[mesh.indices[3 * bestTriangle]];
  const EggVertex& vb = mesh.vertices[mesh.indices[3 * bestTriangle + 1]];
  const EggVertex& vc = mesh.vertices[mesh.indices[3 * bestTriangle + 2]];
  const double w0 = 1 - best->b1 - best->b2, w1 = best->b1, w2 = best->b2;
  LightingInputs lighting = plan.lighting;
  lighting.specularModel = region->look.specular;  // a comparison side may have its own
  ProbeResult r;
  r.specular = region->look.specular;
  r.triangle = bestTriangle;
  r.subdivisions = region->look.subdivisions;
  r.eye = region->camera.eye;
  r.shading = region->look.shading;
  r.position = ray.origin + best->t * ray.direction;
  if (r.shading == Shading::Flat) {
    r.normal = glm::normalize(
        glm::cross(glm::dvec3(vb.position - va.position), glm::dvec3(vc.position - va.position)));
  } else if (r.shading == Shading::Analytic) {
    r.normal = eggNormalAt(r.position);  // as analytic.frag: from the point, not the vertices
  } else {
    r.normal =
        glm::normalize(w0 * glm::dvec3(va.normal) + w1 * glm::dvec3(vb.normal) + w2 * glm::dvec3(vc.normal));
  }
  eggParameters(r.position, r.u, r.v);
  r.surfaceNormal = eggNormal(r.u, r.v);
  r.lighting = evaluateLighting(lighting, r.position, r.normal, r.eye);
  if (r.shading == Shading::Gouraud) {
    // The Gouraud program lights each vertex, clamps, and the rasteriser interpolates.
    Colour shaded(0);
    const EggVertex* corners[3] = {&va, &vb, &vc};
    const double weights[3] = {w0, w1, w2};
    for (int k = 0; k < 3; ++k) shaded += weights[k] * gouraudVertexColour(lighting, *corners[k], r.eye);
    r.shaded = outputColour(lighting, shaded);
  } else {
    r.shaded = outputColour(lighting, r.lighting.total);
  }
  return r;
}

}  // namespace eggshade
