// The report's parametric egg: analytic surface, analytic outward normals, and the indexed mesh.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace eggshade {

// Limits of the `subdivisions` parameter (CONTRACT 3): even so that u = 1/2, the top pole, is a
// grid row.
inline constexpr int kMinSubdivisions = 4;
inline constexpr int kMaxSubdivisions = 2048;
bool isValidSubdivisions(long long n);

// The report's surface shifted down by 5 so that the egg is centred on the origin (CONTRACT 4).
glm::dvec3 eggPosition(double u, double v);
// The report's cross product p_u × p_v, not normalised (points inward for u > 1/2, zero at the
// poles). Kept for tests that check eggNormal against the report's own formula.
glm::dvec3 eggReportCrossProduct(double u, double v);
// The unit outward normal. Exact (0,-1,0) at u = 0 and 1 and (0,1,0) at u = 1/2.
glm::dvec3 eggNormal(double u, double v);

struct EggVertex {
  glm::vec3 position;
  glm::vec3 normal;
};
static_assert(sizeof(EggVertex) == 6 * sizeof(float), "tightly packed for the vertex buffer");

struct EggMesh {
  int subdivisions = 0;
  std::vector<EggVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
  std::size_t triangleCount() const { return indices.size() / 3; }
};

// Vertex count and triangle count of the mesh for subdivisions n (see buildEggMesh).
std::size_t eggVertexCount(int n);
std::size_t eggTriangleCount(int n);

// Builds the closed mesh: one vertex per pole, the seam v = 1 sharing the vertices of v = 0 at
// mirrored u, fans around the poles. Requires isValidSubdivisions(n).
EggMesh buildEggMesh(int n);
// Same, reusing the storage of `mesh` (no allocation when the size does not grow).
void buildEggMesh(int n, EggMesh& mesh);

}  // namespace eggshade
