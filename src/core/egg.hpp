// The report's parametric egg: analytic surface, analytic outward normals, and the indexed mesh.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <list>
#include <vector>

namespace eggshade {

// The egg's size (docs/conventions.md): the report's y spans 0 to 10; the surface is moved down
// by half of that so that it is centred on the origin, and a sphere of this radius about the
// origin holds all of it (the poles are 5 away, the widest ring about 3.5).
inline constexpr double kEggHeight = 10.0;
inline constexpr double kEggCentreShift = kEggHeight / 2;
inline constexpr double kEggBoundingRadius = 5.5;

// Limits of the `subdivisions` parameter (docs/scene-files.md): even so that u = 1/2, the top
// pole, is a grid row.
inline constexpr int kMinSubdivisions = 4;
inline constexpr int kMaxSubdivisions = 2048;
bool isValidSubdivisions(long long n);

// The report's surface shifted down by kEggCentreShift so that the egg is centred on the origin.
glm::dvec3 eggPosition(double u, double v);
// The report's cross product p_u × p_v, not normalised (points inward for u > 1/2, zero at the
// poles). Kept for tests that check eggNormal against the report's own formula.
glm::dvec3 eggReportCrossProduct(double u, double v);
// The unit outward normal. Exact (0,-1,0) at u = 0 and 1 and (0,1,0) at u = 1/2.
glm::dvec3 eggNormal(double u, double v);

// The (u, v) of the surface point on the ray from the egg's centre (the origin) through `point`:
// for a point on the surface its own parameters, the inverse of eggPosition on both halves and
// across the seam (u < 1/2 lies at z <= 0, u > 1/2 at z >= 0). A point of a mesh triangle (inside
// the surface) gets the surface's point beside it; on the axis, a pole with v = 0. u is found by
// halving [0, 1/2] to double's precision (docs/conventions.md "The analytic normal").
void eggParameters(const glm::dvec3& point, double& u, double& v);
// How often shaders/egg.glsl halves it (EGG_BISECTIONS): to float's precision, u within 3e-8.
inline constexpr int kEggCentralBisections = 24;
// eggNormal at eggParameters(point): the `analytic` shading's normal at a point of the mesh
// (docs/conventions.md "The analytic normal"). Its GLSL twin is shaders/egg.glsl's eggNormalAt.
glm::dvec3 eggNormalAt(const glm::dvec3& point);
// The distance from the axis of the surface's ring at height y (0 beyond the poles' heights).
double eggRingRadius(double y);

// Points of the analytic egg on a (grid+1)×grid lattice of (u, v): for the egg's extent seen from
// a light or a camera (nearest and farthest points, its outline on screen) to a fraction of a unit.
std::vector<glm::dvec3> eggSurfaceSamples(int grid);

// A capsule about the egg's axis (y): the points within `radius` of the segment from
// (0, -halfLength, 0) to (0, halfLength, 0). The egg is 10 tall and ~7 wide, so the capsule's
// outline on screen is much tighter than the bounding sphere's.
struct EggCapsule {
  double halfLength = 0, radius = 0;
};
// The capsule that holds the egg grown by `margin` (the normals' lines, say), and so every mesh
// of it (the egg is convex: its triangles lie inside its surface).
EggCapsule eggBoundingCapsule(double margin);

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

// Each edge of the mesh's triangles once, as pairs of vertex indices (for GL_LINES: the
// wireframe, which WebGL 2 cannot draw with polygon modes). V + F − 2 edges: the mesh is closed.
std::vector<std::uint32_t> eggEdgeIndices(const EggMesh& mesh);

// Builds the closed mesh: one vertex per pole, the seam v = 1 sharing the vertices of v = 0 at
// mirrored u, fans around the poles. Requires isValidSubdivisions(n).
EggMesh buildEggMesh(int n);
// Same, reusing the storage of `mesh` (no allocation when the size does not grow).
void buildEggMesh(int n, EggMesh& mesh);

// The one owner of the CPU meshes of a session: the renderer (which mirrors a mesh on the GPU),
// the probe and the overlays are all given the mesh from here, so they cannot disagree about
// it. Keeps the few meshes asked for last; a mesh that falls out gives its storage to the next.
class EggMeshCache {
 public:
  // The mesh of `subdivisions` (isValidSubdivisions), built when not kept. The reference stays
  // valid until kKept other subdivisions have been asked for.
  const EggMesh& get(int subdivisions);
  static constexpr std::size_t kKept = 3;  // a frame's mesh, a reference mesh, and the last one

 private:
  std::list<EggMesh> meshes_;  // most recently asked for first; a list, so moves keep references
};

}  // namespace eggshade
