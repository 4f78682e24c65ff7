// OBJ text written with std::to_chars-free snprintf: "%.9g" round-trips a float exactly.
#include "core/obj_export.hpp"

#include <cstdio>

namespace eggshade {

namespace {
// −0 (a sine at the seam, a pole's zero x) written as 0: x + 0.0f is +0 for both zeros.
float unsignedZero(float x) { return x + 0.0f; }
}  // namespace

std::string meshToObj(const EggMesh& mesh) {
  std::string out;
  out.reserve(mesh.vertices.size() * 80 + mesh.indices.size() * 12);
  char line[160];
  std::snprintf(line, sizeof line, "# eggshade egg, subdivisions %d: %zu vertices, %zu triangles\n",
                mesh.subdivisions, mesh.vertices.size(), mesh.triangleCount());
  out += line;
  for (const EggVertex& v : mesh.vertices) {
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", unsignedZero(v.position.x),
                  unsignedZero(v.position.y), unsignedZero(v.position.z));
    out += line;
  }
  for (const EggVertex& v : mesh.vertices) {
    std::snprintf(line, sizeof line, "vn %.9g %.9g %.9g\n", unsignedZero(v.normal.x),
                  unsignedZero(v.normal.y), unsignedZero(v.normal.z));
    out += line;
  }
  for (std::size_t k = 0; k < mesh.indices.size(); k += 3) {
    const unsigned a = mesh.indices[k] + 1, b = mesh.indices[k + 1] + 1, c = mesh.indices[k + 2] + 1;
    std::snprintf(line, sizeof line, "f %u//%u %u//%u %u//%u\n", a, a, b, b, c, c);
    out += line;
  }
  return out;
}

}  // namespace eggshade
