// Geometry tests: analytic normals against finite differences, poles, seam, closedness, winding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <random>
#include <tuple>
#include <vector>

#include "core/egg.hpp"

namespace eggshade {
namespace {

const int kSizes[] = {4, 6, 8, 16, 64, 256, 2048};

TEST(EggSurface, PositionsMatchTheReportShiftedDownByFive) {
  // The report: x = (−90u⁵+225u⁴−270u³+180u²−45u)·cos πv, y = 160u⁴−320u³+160u², z = … sin πv.
  for (double u : {0.0, 0.1, 0.3, 0.5, 0.77, 1.0})
    for (double v : {0.0, 0.25, 0.6, 1.0}) {
      const double r =
          -90 * std::pow(u, 5) + 225 * std::pow(u, 4) - 270 * std::pow(u, 3) + 180 * u * u - 45 * u;
      const double y = 160 * std::pow(u, 4) - 320 * std::pow(u, 3) + 160 * u * u;
      const glm::dvec3 p = eggPosition(u, v);
      EXPECT_NEAR(p.x, r * std::cos(M_PI * v), 1e-12);
      EXPECT_NEAR(p.y, y - 5.0, 1e-12);
      EXPECT_NEAR(p.z, r * std::sin(M_PI * v), 1e-12);
    }
}

TEST(EggSurface, NormalsAgreeWithCentralFiniteDifferences) {
  const double h = 1e-6;
  double worst = 0;
  for (int a = 1; a < 200; ++a)
    for (int b = 0; b <= 40; ++b) {
      const double u = a / 200.0, v = b / 40.0;
      if (std::abs(u - 0.5) < 1e-9) continue;  // the top pole: p_v vanishes, tested below
      const glm::dvec3 pu = (eggPosition(u + h, v) - eggPosition(u - h, v)) / (2 * h);
      const glm::dvec3 pv = (eggPosition(u, v + h) - eggPosition(u, v - h)) / (2 * h);
      glm::dvec3 numeric = glm::normalize(glm::cross(pu, pv));
      const glm::dvec3 analytic = eggNormal(u, v);
      if (glm::dot(numeric, analytic) < 0) numeric = -numeric;  // orientation is tested separately
      worst = std::max(worst, glm::length(numeric - analytic));
    }
  EXPECT_LT(worst, 1e-6);
}

TEST(EggSurface, NormalsFollowTheReportsCrossProductTurnedOutward) {
  for (int a = 1; a < 100; ++a)
    for (int b = 0; b <= 20; ++b) {
      const double u = a / 100.0, v = b / 20.0;
      if (a == 50) continue;
      const glm::dvec3 report = glm::normalize(eggReportCrossProduct(u, v));
      const double expectedSign = u < 0.5 ? 1.0 : -1.0;  // the report's N points inward for u > ½
      EXPECT_NEAR(glm::dot(report, eggNormal(u, v)), expectedSign, 1e-9) << "u=" << u << " v=" << v;
    }
}

TEST(EggSurface, NormalsAreUnitAndOutward) {
  for (int a = 0; a <= 400; ++a)
    for (int b = 0; b <= 40; ++b) {
      const double u = a / 400.0, v = b / 40.0;
      const glm::dvec3 n = eggNormal(u, v);
      EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
      // A surface of revolution about y: outward means pointing away from the axis point at the
      // same height (kept just inside the poles).
      const glm::dvec3 p = eggPosition(u, v);
      const glm::dvec3 inside(0.0, std::clamp(p.y, -4.9, 4.9), 0.0);
      if (glm::length(p - inside) > 1e-6) {
        EXPECT_GT(glm::dot(n, p - inside), 0.0) << "u=" << u << " v=" << v;
      }
    }
}

TEST(EggSurface, PoleNormalsAreExact) {
  for (double v : {0.0, 0.3, 1.0}) {
    EXPECT_EQ(eggNormal(0.0, v), glm::dvec3(0, -1, 0));
    EXPECT_EQ(eggNormal(1.0, v), glm::dvec3(0, -1, 0));
    const glm::dvec3 top = eggNormal(0.5, v);
    EXPECT_EQ(top.x, 0.0);
    EXPECT_EQ(top.y, 1.0);
    EXPECT_EQ(std::abs(top.z), 0.0);
  }
  // Near the poles the normal tends to the pole normal (no flip or wobble).
  EXPECT_LT(eggNormal(1e-6, 0.4).y, -0.999999);
  EXPECT_LT(eggNormal(1 - 1e-6, 0.4).y, -0.999999);
  EXPECT_GT(eggNormal(0.5 - 1e-6, 0.4).y, 0.999999);
}

TEST(EggSurface, SeamJoinsVOneToVZeroAtMirroredU) {
  for (double u : {0.05, 0.2, 0.4, 0.6, 0.9}) {
    EXPECT_LT(glm::length(eggPosition(u, 1.0) - eggPosition(1 - u, 0.0)), 1e-12);
    EXPECT_LT(glm::length(eggNormal(u, 1.0) - eggNormal(1 - u, 0.0)), 1e-12);
  }
}

// The analytic shading's (u, v) at a point (eggParameters) inverts eggPosition: at random (u, v),
// half of them within 1e-9 to 1e-2 of a pole or on the seam, the point's parameters give the
// same point and normal back.
TEST(EggSurface, ParametersOfAPointInvertThePositionEverywhere) {
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> unit(0, 1), exponent(-9, -2);
  double worstPosition = 0, worstNormal = 0;
  for (int k = 0; k < 10000; ++k) {
    double u = unit(rng), v = unit(rng);
    if (k % 2) {
      const double pole = 0.5 * static_cast<int>(unit(rng) * 3), offset = std::pow(10.0, exponent(rng));
      u = pole == 0 ? offset : pole == 1 ? 1 - offset : pole + (unit(rng) < 0.5 ? -offset : offset);
    }
    if (k % 7 == 0) v = k % 14 == 0 ? 0.0 : 1.0;
    const glm::dvec3 p = eggPosition(u, v);
    double uu = 0, vv = 0;
    eggParameters(p, uu, vv);
    ASSERT_TRUE(uu >= 0 && uu <= 1 && vv >= 0 && vv <= 1) << u << ", " << v;
    worstPosition = std::max(worstPosition, glm::length(eggPosition(uu, vv) - p));
    worstNormal = std::max(worstNormal, glm::length(eggNormalAt(p) - eggNormal(u, v)));
  }
  // The ray from the centre meets the surface at a good angle everywhere (measured 5.7e-14 and
  // 1.3e-14, the poles included).
  std::printf("largest position error %.2g, normal error %.2g\n", worstPosition, worstNormal);
  EXPECT_LT(worstPosition, 1e-12);
  EXPECT_LT(worstNormal, 1e-12);
}

TEST(EggSurface, TheNormalAtAPointIsExactAtThePolesAndContinuousAcrossTheSeam) {
  EXPECT_EQ(eggNormalAt({0, -5, 0}), glm::dvec3(0, -1, 0));
  EXPECT_EQ(eggNormalAt({-0.0, -5, 0}), glm::dvec3(0, -1, 0));
  EXPECT_EQ(eggNormalAt({0, 5, 0}), glm::dvec3(0, 1, 0));
  // The seam's plane z = 0: a point just either side of it has nearly the same normal, whichever
  // half and v its parameters have; inside the surface (a mesh triangle's points) too.
  for (double u : {0.05, 0.2, 0.45, 0.55, 0.8, 0.95})
    for (double scale : {1.0, 0.95}) {
      const glm::dvec3 p = eggPosition(u, 0.0) * scale;  // on the ray from the centre
      const glm::dvec3 above = eggNormalAt(p + glm::dvec3(0, 0, 1e-9)),
                       below = eggNormalAt(p - glm::dvec3(0, 0, 1e-9));
      EXPECT_LT(glm::length(above - below), 1e-8) << u;
      EXPECT_LT(glm::length(eggNormalAt(p) - eggNormal(u, 0.0)), 1e-12) << u;
    }
  // A point inside the surface gets the normal of the surface where the ray from the centre
  // through it comes out, near the poles too (where the surface point at its height would not do:
  // docs/conventions.md "The analytic normal").
  for (double u : {1e-6, 0.01, 0.3, 0.499, 0.7, 1 - 1e-4}) {
    const glm::dvec3 surface = eggPosition(u, 0.4);
    EXPECT_LT(glm::length(eggNormalAt(surface * 0.9) - eggNormal(u, 0.4)), 1e-12) << u;
  }
}

class EggMeshTest : public ::testing::TestWithParam<int> {};

TEST_P(EggMeshTest, CountsMatchTheFormula) {
  const int n = GetParam();
  const EggMesh mesh = buildEggMesh(n);
  EXPECT_EQ(mesh.vertices.size(), eggVertexCount(n));
  EXPECT_EQ(mesh.triangleCount(), eggTriangleCount(n));
  EXPECT_EQ(mesh.triangleCount(), static_cast<std::size_t>(2 * n * (n - 2)));
}

TEST_P(EggMeshTest, VerticesLieOnTheSurfaceWithTheirAnalyticNormals) {
  const int n = GetParam();
  const EggMesh mesh = buildEggMesh(n);
  const std::size_t stride = std::max<std::size_t>(1, mesh.vertices.size() / 5000);
  for (std::size_t k = 0; k < mesh.vertices.size(); k += stride) {
    const EggVertex& v = mesh.vertices[k];
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
    // Recover (u, v) from the position's height and angle, via the ring layout: index k ≥ 2.
    if (k < 2) continue;
    const std::size_t ring = (k - 2) / n, column = (k - 2) % n;
    const int i = static_cast<int>(ring) + 1 + (static_cast<int>(ring) + 1 >= n / 2 ? 1 : 0);
    const double u = double(i) / n, vv = double(column) / n;
    EXPECT_LT(glm::length(glm::dvec3(v.position) - eggPosition(u, vv)), 1e-5);
    EXPECT_LT(glm::length(glm::dvec3(v.normal) - eggNormal(u, vv)), 1e-6);
  }
  EXPECT_EQ(mesh.vertices[0].normal, glm::vec3(0, -1, 0));
  EXPECT_EQ(mesh.vertices[1].normal, glm::vec3(0, 1, 0));
}

// Merging coincident positions (an independent check of the index sharing), every undirected
// edge must be used by exactly two triangles, once in each direction (consistent winding), and
// no triangle may have zero area. Sorted vectors, not maps: N = 2048 has 25 million edges.
TEST_P(EggMeshTest, MeshIsClosedConsistentlyWoundAndHasNoDegenerateTriangles) {
  const int n = GetParam();
  const EggMesh mesh = buildEggMesh(n);
  // Coincident means the same float position: at N = 2048 neighbours near a pole are only
  // 3e-5 apart, so any rounding tolerance would merge vertices that are really distinct.
  std::vector<std::pair<std::tuple<float, float, float>, std::uint32_t>> keyed(mesh.vertices.size());
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
    const glm::vec3 p = mesh.vertices[k].position;
    keyed[k] = {{p.x + 0.0f, p.y + 0.0f, p.z + 0.0f}, static_cast<std::uint32_t>(k)};  // +0: −0 ≡ 0
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> canonical(mesh.vertices.size());
  std::size_t distinct = 0;
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    if (k > 0 && keyed[k].first != keyed[k - 1].first) ++distinct;
    canonical[keyed[k].second] = static_cast<std::uint32_t>(distinct);
  }
  ++distinct;
  EXPECT_EQ(distinct, mesh.vertices.size()) << "the mesh should already share coincident vertices";

  std::vector<std::uint64_t> directed;
  directed.reserve(mesh.indices.size());
  auto edge = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; };
  std::size_t degenerate = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const std::uint32_t a = canonical[mesh.indices[t]], b = canonical[mesh.indices[t + 1]],
                        c = canonical[mesh.indices[t + 2]];
    const glm::dvec3 pa(mesh.vertices[mesh.indices[t]].position),
        pb(mesh.vertices[mesh.indices[t + 1]].position), pc(mesh.vertices[mesh.indices[t + 2]].position);
    if (a == b || b == c || a == c || glm::length(glm::cross(pb - pa, pc - pa)) <= 0.0) ++degenerate;
    directed.insert(directed.end(), {edge(a, b), edge(b, c), edge(c, a)});
  }
  EXPECT_EQ(degenerate, 0u);
  std::sort(directed.begin(), directed.end());
  const std::size_t repeated =
      directed.size() -
      static_cast<std::size_t>(std::unique(directed.begin(), directed.end()) - directed.begin());
  EXPECT_EQ(repeated, 0u) << "a directed edge used twice: inconsistent winding or a non-manifold edge";
  std::size_t unmatched = 0;
  for (std::uint64_t e : directed)
    unmatched += !std::binary_search(directed.begin(), directed.end(), (e << 32) | (e >> 32));
  EXPECT_EQ(unmatched, 0u) << "edges without an oppositely wound twin: the mesh has a hole";
  // Euler characteristic of a sphere: V − E + F = 2.
  const long long V = static_cast<long long>(distinct), F = static_cast<long long>(mesh.triangleCount());
  const long long E = static_cast<long long>(directed.size()) / 2;
  EXPECT_EQ(V - E + F, 2);
}

// The wireframe's lines: each edge of the triangles exactly once (no edge missing, none twice),
// V + F − 2 of them.
TEST_P(EggMeshTest, EdgeIndicesListEachTriangleEdgeOnce) {
  const int n = GetParam();
  const EggMesh mesh = buildEggMesh(n);
  const std::vector<std::uint32_t> edges = eggEdgeIndices(mesh);
  ASSERT_EQ(edges.size() % 2, 0u);
  auto undirected = [](std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
  };
  std::vector<std::uint64_t> listed, fromTriangles;
  for (std::size_t k = 0; k < edges.size(); k += 2) listed.push_back(undirected(edges[k], edges[k + 1]));
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k)
      fromTriangles.push_back(undirected(mesh.indices[t + k], mesh.indices[t + (k + 1) % 3]));
  std::sort(listed.begin(), listed.end());
  std::sort(fromTriangles.begin(), fromTriangles.end());
  fromTriangles.erase(std::unique(fromTriangles.begin(), fromTriangles.end()), fromTriangles.end());
  EXPECT_EQ(std::adjacent_find(listed.begin(), listed.end()), listed.end()) << "an edge listed twice";
  EXPECT_EQ(listed, fromTriangles);
  EXPECT_EQ(listed.size(), mesh.vertices.size() + mesh.triangleCount() - 2);
}

TEST_P(EggMeshTest, TrianglesAreCounterClockwiseSeenFromOutside) {
  const int n = GetParam();
  const EggMesh mesh = buildEggMesh(n);
  std::size_t inward = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const EggVertex &a = mesh.vertices[mesh.indices[t]], &b = mesh.vertices[mesh.indices[t + 1]],
                    &c = mesh.vertices[mesh.indices[t + 2]];
    const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
    if (glm::dot(face, a.normal + b.normal + c.normal) <= 0) ++inward;
  }
  EXPECT_EQ(inward, 0u);
}

INSTANTIATE_TEST_SUITE_P(Sizes, EggMeshTest, ::testing::ValuesIn(kSizes));

TEST(EggMesh, SubdivisionLimits) {
  EXPECT_TRUE(isValidSubdivisions(4));
  EXPECT_TRUE(isValidSubdivisions(2048));
  EXPECT_FALSE(isValidSubdivisions(2));
  EXPECT_FALSE(isValidSubdivisions(7));
  EXPECT_FALSE(isValidSubdivisions(2050));
}

TEST(EggMesh, RebuildingInPlaceGivesTheSameMesh) {
  EggMesh mesh = buildEggMesh(64);
  buildEggMesh(16, mesh);
  const EggMesh fresh = buildEggMesh(16);
  ASSERT_EQ(mesh.vertices.size(), fresh.vertices.size());
  EXPECT_EQ(mesh.indices, fresh.indices);
  for (std::size_t k = 0; k < fresh.vertices.size(); ++k)
    EXPECT_EQ(mesh.vertices[k].position, fresh.vertices[k].position);
}

}  // namespace
}  // namespace eggshade
