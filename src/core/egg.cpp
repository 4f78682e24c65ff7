// The report's egg: polynomials in u evaluated once per row, cos/sin of πv once per column.
#include "core/egg.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <iterator>
#include <system_error>
#include <thread>
#include <vector>

namespace eggshade {
namespace {

constexpr double kPi = glm::pi<double>();

// r(u) = −90u⁵+225u⁴−270u³+180u²−45u: the signed radius (x = r cos πv, z = r sin πv).
double radius(double u) { return (((-90.0 * u + 225.0) * u - 270.0) * u + 180.0) * u * u - 45.0 * u; }
double radiusDerivative(double u) { return (((-450.0 * u + 900.0) * u - 810.0) * u + 360.0) * u - 45.0; }
// y(u) = 160u⁴−320u³+160u²
double height(double u) { return ((160.0 * u - 320.0) * u + 160.0) * u * u; }
double heightDerivative(double u) { return ((640.0 * u - 960.0) * u + 320.0) * u; }

// Everything about one row of constant u that the vertices of that row need.
struct RowTerms {
  double r, y, drdu, dydu;
};
RowTerms rowTerms(double u) { return {radius(u), height(u), radiusDerivative(u), heightDerivative(u)}; }

// The report's cross product is p_u × p_v = π·r(u)·(y'·cos πv, −r', y'·sin πv). The scalar π·r(u)
// is negative for u < 1/2 (where the report's normal points outward) and positive for u > 1/2
// (where it points inward), so dividing it out leaves (−y' cos πv, r', −y' sin πv), the outward
// direction on both halves — and one that stays well defined at the poles, where r = 0 and the
// report's product vanishes: there y' = 0 and the normal is (0, sign r', 0), exactly ±y.
glm::dvec3 outwardDirection(const RowTerms& row, double cosv, double sinv) {
  return {-row.dydu * cosv, row.drdu, -row.dydu * sinv};
}

}  // namespace

bool isValidSubdivisions(long long n) { return n >= kMinSubdivisions && n <= kMaxSubdivisions && n % 2 == 0; }

glm::dvec3 eggPosition(double u, double v) {
  const double r = radius(u);
  return {r * std::cos(kPi * v), height(u) - kEggCentreShift, r * std::sin(kPi * v)};
}

glm::dvec3 eggReportCrossProduct(double u, double v) {
  const double c = std::cos(kPi * v), s = std::sin(kPi * v);
  const double r = radius(u), dr = radiusDerivative(u), dy = heightDerivative(u);
  const glm::dvec3 pu{dr * c, dy, dr * s};
  const glm::dvec3 pv{-kPi * r * s, 0.0, kPi * r * c};
  // The report's determinants, term by term.
  return {pu.y * pv.z - pu.z * pv.y, pu.z * pv.x - pu.x * pv.z, pu.x * pv.y - pu.y * pv.x};
}

glm::dvec3 eggNormal(double u, double v) {
  return glm::normalize(outwardDirection(rowTerms(u), std::cos(kPi * v), std::sin(kPi * v)));
}

namespace {

// The u ∈ [0, 1/2] of the ring at height y (clamped to the egg's, −shift to shift). y + shift =
// 160·q² with q = u(1−u) ∈ [0, 1/4], and u is the root in [0, 1/2] of u² − u + q = 0:
// u = (1 − √(1 − 4q))/2, written as 2q/(1 + √d) with d = 1 − 4q = (shift − y)/(2·shift)/(1 + 4q)
// (as 16q² = (y + shift)/(2·shift)), so that neither pole loses digits to a difference of
// near-equal numbers. For the inside tests of the ray cast (eggRingRadius); the analytic
// normal's point is found along the ray from the centre instead (centralU).
double lowerU(double y) {
  y = std::clamp(y, -kEggCentreShift, kEggCentreShift);
  const double q = std::sqrt((y + kEggCentreShift) / 160.0);
  const double d = (kEggCentreShift - y) / (2 * kEggCentreShift) / (1.0 + 4.0 * q);
  return 2.0 * q / (1.0 + std::sqrt(d));
}

// The u ∈ [0, 1/2] of the meridian's point (|r(u)|, y(u) − shift) on the ray from the egg's
// centre through (ring, y), a point `ring` from the axis: the cross product of the two directions
// goes from −5·ring at u = 0 to +5·ring at u = 1/2 and changes sign once (the egg is convex about
// its centre), so halving [0, 1/2] finds it. shaders/egg.glsl halves kEggCentralBisections times,
// float's precision; here the halving goes on to double's, where the middle is an end.
double centralU(double ring, double y) {
  double lo = 0, hi = 0.5;
  for (double mid = 0.25; mid > lo && mid < hi; mid = 0.5 * (lo + hi)) {
    const double cross = (height(mid) - kEggCentreShift) * ring + radius(mid) * y;  // −|r| = r here
    (cross < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double eggRingRadius(double y) { return std::abs(radius(lowerU(y))); }

void eggParameters(const glm::dvec3& point, double& u, double& v) {
  // On the axis (a pole: any v is the same point, with the normal ±y), v = 0, as egg.glsl says,
  // whose atan(0, 0) is undefined (and atan2 of −0 would be π here).
  if (point.x == 0 && point.z == 0) {
    u = point.y > 0 ? 0.5 : 1.0, v = 0;
    return;
  }
  const double lower = centralU(std::hypot(point.x, point.z), point.y);
  // x = r cos πv, z = r sin πv with v ∈ [0, 1): r > 0 (u > 1/2) covers z >= 0, r < 0 covers z <= 0.
  if (point.z > 0 || (point.z == 0 && point.x > 0)) {
    u = 1.0 - lower;
    v = std::atan2(point.z, point.x) / kPi;
  } else {
    u = lower;
    v = std::atan2(-point.z, -point.x) / kPi;
  }
  v = std::clamp(v, 0.0, 1.0);
}

glm::dvec3 eggNormalAt(const glm::dvec3& point) {
  double u = 0, v = 0;
  eggParameters(point, u, v);
  return eggNormal(u, v);
}

std::vector<glm::dvec3> eggSurfaceSamples(int grid) {
  std::vector<glm::dvec3> points;
  points.reserve(static_cast<std::size_t>(grid + 1) * grid);
  for (int i = 0; i <= grid; ++i)
    for (int j = 0; j < grid; ++j) points.push_back(eggPosition(double(i) / grid, double(j) / grid));
  return points;
}

EggCapsule eggBoundingCapsule(double margin) {
  // From the surface's widest ring and its samples: a point at ring radius ρ and height y lies in
  // the capsule when ρ <= r and |y| - h <= sqrt(r² - ρ²). The samples are 1/256 of the
  // parameters apart: the surface between them bulges by far less than the 0.01 added. Fitted
  // once (the viewer asks every frame).
  static const EggCapsule fitted = [] {
    const std::vector<glm::dvec3> samples = eggSurfaceSamples(256);
    double widest = 0;
    for (const glm::dvec3& p : samples) widest = std::max(widest, std::hypot(p.x, p.z));
    EggCapsule c;
    c.radius = widest + 0.01;
    for (const glm::dvec3& p : samples) {
      const double ring = std::hypot(p.x, p.z);
      c.halfLength = std::max(c.halfLength, std::abs(p.y) - std::sqrt(c.radius * c.radius - ring * ring));
    }
    c.halfLength += 0.01;
    return c;
  }();
  return {fitted.halfLength, fitted.radius + margin};
}

std::size_t eggVertexCount(int n) { return 2 + static_cast<std::size_t>(n - 2) * n; }
std::size_t eggTriangleCount(int n) { return 2 * static_cast<std::size_t>(n) * (n - 2); }

EggMesh buildEggMesh(int n) {
  EggMesh mesh;
  buildEggMesh(n, mesh);
  return mesh;
}

namespace {

// Runs rows(first, last) over the rows 0…n−1 in parallel slices when the mesh is large enough
// for threads to pay: the generation is bound by its memory writes, and one core leaves
// bandwidth unused (bench/results has the measurements). Below that size a thread costs more
// than the rows.
template <class Rows>
void forRowSlices(int n, Rows rows) {
  const int count = n;  // rows 0…n−1
  constexpr int kParallelFrom = 512;
  const int threads =
      n < kParallelFrom ? 1 : static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
  if (threads == 1) return rows(0, count);
  std::vector<std::thread> workers;
  int t = 1;
  try {
    for (; t < threads; ++t) workers.emplace_back(rows, count * t / threads, count * (t + 1) / threads);
  } catch (const std::system_error&) {
    // No thread to be had (a process limit): this one does the slices that have none.
    rows(count * t / threads, count);
  }
  rows(0, count / threads);
  for (std::thread& worker : workers) worker.join();
}

}  // namespace

void buildEggMesh(int n, EggMesh& mesh) {
  assert(isValidSubdivisions(n));
  const int half = n / 2;
  mesh.subdivisions = n;
  mesh.vertices.resize(eggVertexCount(n));

  // Vertex layout: 0 = bottom pole (u = 0 and u = 1), 1 = top pole (u = 1/2), then each ring
  // row i ∉ {0, n/2, n} as n vertices for j = 0…n−1. Column j = n is the seam: p(u, 1) equals
  // p(1 − u, 0), so it reuses the vertex of row n − i, column 0.
  constexpr std::uint32_t kBottom = 0, kTop = 1;
  auto ringBase = [&](int i) -> std::uint32_t {
    const int ring = i < half ? i - 1 : i - 2;  // rows 1…half−1, then half+1…n−1
    return 2 + static_cast<std::uint32_t>(ring) * n;
  };

  const float bottomY = static_cast<float>(-kEggCentreShift);
  mesh.vertices[kBottom] = {{0.0f, bottomY, 0.0f}, {0.0f, -1.0f, 0.0f}};
  mesh.vertices[kTop] = {{0.0f, static_cast<float>(height(0.5) - kEggCentreShift), 0.0f}, {0.0f, 1.0f, 0.0f}};

  std::vector<double> cosv(n), sinv(n);
  for (int j = 0; j < n; ++j) {
    const double v = static_cast<double>(j) / n;
    cosv[j] = std::cos(kPi * v);
    sinv[j] = std::sin(kPi * v);
  }
  auto ringRows = [&](int first, int last) {
    for (int i = std::max(first, 1); i < last; ++i) {
      if (i == half) continue;
      const RowTerms row = rowTerms(static_cast<double>(i) / n);
      EggVertex* out = &mesh.vertices[ringBase(i)];
      const float y = static_cast<float>(row.y - kEggCentreShift);
      // |outwardDirection|² = y'²(cos² + sin²) + r'² = y'² + r'² whatever v is, so the row is
      // normalised with one square root instead of one per vertex (the hot loop at large N).
      const double inverseLength = 1.0 / std::sqrt(row.dydu * row.dydu + row.drdu * row.drdu);
      const double radial = -row.dydu * inverseLength;
      const float normalY = static_cast<float>(row.drdu * inverseLength);
      for (int j = 0; j < n; ++j) {
        out[j].position = {static_cast<float>(row.r * cosv[j]), y, static_cast<float>(row.r * sinv[j])};
        out[j].normal = {static_cast<float>(radial * cosv[j]), normalY, static_cast<float>(radial * sinv[j])};
      }
    }
  };
  forRowSlices(n, ringRows);

  // Two triangles per cell (a, b, c, d) = (i, j), (i+1, j), (i+1, j+1), (i, j+1). For u < 1/2,
  // p_u × p_v points outward, so (a, b, c) is counter-clockwise seen from outside; for u > 1/2 the
  // order flips. Cells touching a pole row lose the triangle whose two corners are that pole.
  // Written through a pointer with each row's indices as first + step·j (step 0 on a pole row)
  // rather than index(i, j) per corner: the index array is half of the mesh's bytes.
  struct RowIndices {
    std::uint32_t first, step, seam;  // index(i, j) = first + step·j for j < n; seam for j = n
  };
  auto rowIndices = [&](int i) -> RowIndices {
    if (i == 0 || i == n || i == half) {
      const std::uint32_t pole = i == half ? kTop : kBottom;
      return {pole, 0, pole};
    }
    return {ringBase(i), 1, ringBase(n - i)};
  };
  auto firstRowIsPole = [&](int i) { return i == 0 || i == half; };
  auto secondRowIsPole = [&](int i) { return i + 1 == half || i + 1 == n; };
  // Where row i's triangles start: each row has n cells of two triangles, one on a pole row.
  auto rowStart = [&](int i) -> std::size_t {
    const std::size_t poleRowsBefore = (i > 0) + (i > half - 1) + (i > half) + (i > n - 1);
    return 3 * static_cast<std::size_t>(n) * (2 * static_cast<std::size_t>(i) - poleRowsBefore);
  };
  mesh.indices.resize(3 * eggTriangleCount(n));
  auto indexRows = [&](int first, int last) {
    std::uint32_t* out = mesh.indices.data() + rowStart(first);
    auto triangle = [&out](std::uint32_t p, std::uint32_t q, std::uint32_t r) {
      out[0] = p, out[1] = q, out[2] = r;
      out += 3;
    };
    for (int i = first; i < last; ++i) {
      const bool lowerHalf = i < half;
      const bool skipFirst = secondRowIsPole(i), skipSecond = firstRowIsPole(i);
      const RowIndices lo = rowIndices(i), hi = rowIndices(i + 1);
      for (int j = 0; j < n; ++j) {
        const bool seam = j + 1 == n;
        const std::uint32_t column = static_cast<std::uint32_t>(j);
        const std::uint32_t a = lo.first + lo.step * column, b = hi.first + hi.step * column;
        const std::uint32_t c = seam ? hi.seam : b + hi.step, d = seam ? lo.seam : a + lo.step;
        if (lowerHalf) {
          if (!skipFirst) triangle(a, b, c);
          if (!skipSecond) triangle(a, c, d);
        } else {
          if (!skipFirst) triangle(a, c, b);
          if (!skipSecond) triangle(a, d, c);
        }
      }
    }
    assert(out == mesh.indices.data() + rowStart(last));
  };
  assert(rowStart(n) == mesh.indices.size());
  forRowSlices(n, indexRows);
}

std::vector<std::uint32_t> eggEdgeIndices(const EggMesh& mesh) {
  // The mesh is closed and consistently wound: every edge is in two triangles, once as a → b and
  // once as b → a. Keeping the direction with a < b lists each edge exactly once, without a set.
  std::vector<std::uint32_t> edges;
  edges.reserve(mesh.indices.size());  // 3F/2 edges of two indices
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = mesh.indices[t + k], b = mesh.indices[t + (k + 1) % 3];
      if (a < b) edges.insert(edges.end(), {a, b});
    }
  return edges;
}

const EggMesh& EggMeshCache::get(int subdivisions) {
  for (auto it = meshes_.begin(); it != meshes_.end(); ++it)
    if (it->subdivisions == subdivisions) {
      meshes_.splice(meshes_.begin(), meshes_, it);
      return meshes_.front();
    }
  if (meshes_.size() >= kKept)
    meshes_.splice(meshes_.begin(), meshes_, std::prev(meshes_.end()));  // its storage is reused
  else
    meshes_.emplace_front();
  buildEggMesh(subdivisions, meshes_.front());
  return meshes_.front();
}

}  // namespace eggshade
