// The slice's samples and the mesh edges a line crosses: the front-facing triangles projected
// into the view, the stretch of the line over each, and the nearest of them where they overlap.
#include "core/slice.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>

#include "core/probe.hpp"

namespace eggshade {

std::vector<SliceSample> sliceSamples(const SliceLine& line) {
  const glm::dvec2 d = line.to - line.from;
  const int steps = static_cast<int>(std::ceil(std::max(std::abs(d.x), std::abs(d.y)) - 1e-9));
  std::vector<SliceSample> samples;
  samples.reserve(static_cast<std::size_t>(std::max(steps, 0)) + 1);
  for (int k = 0; k <= std::max(steps, 0); ++k) {
    SliceSample s;
    s.t = steps > 0 ? double(k) / steps : 0.0;
    s.at = line.from + s.t * d;
    // (x, y) is the centre of pixel (x, y): the pixel a point lies in is the nearest centre's.
    s.pixel =
        glm::ivec2(static_cast<int>(std::floor(s.at.x + 0.5)), static_cast<int>(std::floor(s.at.y + 0.5)));
    samples.push_back(s);
  }
  return samples;
}

namespace {

bool inside(const Image& image, const glm::ivec2& p) {
  return p.x >= 0 && p.y >= 0 && p.x < image.width && p.y < image.height;
}

// Two places along the line closer than this (a share of its length) are one: the end of one
// triangle's stretch and the start of its neighbour's, computed from the shared edge by each
// triangle in its own order, differ in the last bits; one tolerance for cutting the line and for
// matching a stretch's ends, so that no sliver of "no egg" opens between neighbours.
constexpr double kSameT = 1e-9;

// A vertex of the mesh in the view: pixel coordinates (centres at integers), the clip w (the
// depth that perspective-correct interpolation divides by) and NDC z (for which is nearer).
struct Projected {
  glm::dvec2 at{0};
  double w = 0, z = 0;
  bool inFront = false;  // before the camera's near plane side: w > 0
};

Projected project(const ViewRegion& region, const glm::dvec3& position) {
  const glm::dvec4 clip = region.camera.projection * region.camera.view * glm::dvec4(position, 1.0);
  Projected p;
  p.w = clip.w;
  p.inFront = clip.w > 1e-12;
  if (!p.inFront) return p;
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  const PixelRect& v = region.viewport;
  p.at = {v.x + (ndc.x * 0.5 + 0.5) * v.width - 0.5, v.y + (0.5 - ndc.y * 0.5) * v.height - 0.5};
  p.z = ndc.z;
  return p;
}

double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// The stretch [enter, leave] of the line over one triangle, and the edges it enters and leaves
// through (0–2: from corner k to corner k + 1; −1: the line starts or ends inside it).
struct Stretch {
  double enter = 0, leave = 1;
  int enterEdge = -1, leaveEdge = -1;
  std::size_t triangle = 0;
};

std::optional<Stretch> stretchOver(const glm::dvec2 (&corner)[3], double orientation, const glm::dvec2& from,
                                   const glm::dvec2& direction) {
  Stretch s;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec2 edge = corner[(k + 1) % 3] - corner[k];
    // Inside is where cross(edge, p − corner) has the triangle's orientation's sign.
    const double start = orientation * cross2(edge, from - corner[k]);
    const double rate = orientation * cross2(edge, direction);
    if (std::abs(rate) < 1e-15) {
      if (start < 0) return std::nullopt;  // parallel and outside
      continue;
    }
    const double t = -start / rate;
    if (rate > 0 && t > s.enter) s.enter = t, s.enterEdge = k;
    if (rate < 0 && t < s.leave) s.leave = t, s.leaveEdge = k;
  }
  if (s.leave - s.enter <= kSameT) return std::nullopt;
  return s;
}

// The pixels a sample reads and their weights: the four centres around it (fewer where it lies
// on a centre's row or column; a weight of 0 is left out).
template <typename F>
void forReadPixels(const SliceSample& s, F&& read) {
  const glm::dvec2 base = glm::floor(s.at);
  const glm::dvec2 f = s.at - base;
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      const double w = (dx ? f.x : 1 - f.x) * (dy ? f.y : 1 - f.y);
      if (w > 1e-9) read(glm::ivec2(static_cast<int>(base.x) + dx, static_cast<int>(base.y) + dy), w);
    }
}

}  // namespace

std::vector<glm::dvec3> sampleImage(const Image& image, const std::vector<SliceSample>& samples) {
  std::vector<glm::dvec3> values;
  values.reserve(samples.size());
  for (const SliceSample& s : samples) {
    glm::dvec3 sum(0), weights(0);
    forReadPixels(s, [&](const glm::ivec2& p, double w) {
      if (inside(image, p)) {
        const std::uint8_t* px = image.pixel(p.x, p.y);
        sum += w * glm::dvec3(px[0], px[1], px[2]);
      }
      weights += w;
    });
    values.push_back(sum / weights);
  }
  return values;
}

std::vector<bool> sampleCoverage(const Image& coverage, const std::vector<SliceSample>& samples) {
  std::vector<bool> covered;
  covered.reserve(samples.size());
  for (const SliceSample& s : samples) {
    bool all = true;
    forReadPixels(s, [&](const glm::ivec2& p, double) {
      all = all && inside(coverage, p) && coverage.pixel(p.x, p.y)[0] == 255;
    });
    covered.push_back(all);
  }
  return covered;
}

std::vector<SliceCrossing> sliceCrossings(const ViewRegion& region, const EggMesh& mesh,
                                          const LightingInputs& lighting, const SliceLine& line) {
  std::vector<Projected> projected;
  projected.reserve(mesh.vertices.size());
  for (const EggVertex& v : mesh.vertices) projected.push_back(project(region, glm::dvec3(v.position)));
  const glm::dvec2 direction = line.to - line.from;
  if (glm::length(direction) < 1e-12) return {};

  // The stretches of the line over the front-facing triangles (culled as the renderer culls:
  // counter-clockwise in NDC, so clockwise in pixels, whose y points down).
  std::vector<Stretch> stretches;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Projected* c[3] = {&projected[mesh.indices[3 * t]], &projected[mesh.indices[3 * t + 1]],
                             &projected[mesh.indices[3 * t + 2]]};
    if (!c[0]->inFront || !c[1]->inFront || !c[2]->inFront) continue;
    const glm::dvec2 corner[3] = {c[0]->at, c[1]->at, c[2]->at};
    const double area = cross2(corner[1] - corner[0], corner[2] - corner[0]);
    if (area >= 0) continue;  // back-facing or degenerate in the view
    if (auto s = stretchOver(corner, -1.0, line.from, direction)) {
      s->triangle = t;
      stretches.push_back(*s);
    }
  }
  // Depth of a triangle at the line's point t: NDC z is affine in the view's pixels.
  auto depthAt = [&](std::size_t t, double along) {
    const Projected* c[3] = {&projected[mesh.indices[3 * t]], &projected[mesh.indices[3 * t + 1]],
                             &projected[mesh.indices[3 * t + 2]]};
    const glm::dvec2 p = line.from + along * direction;
    const double area = cross2(c[1]->at - c[0]->at, c[2]->at - c[0]->at);
    const double w1 = cross2(p - c[0]->at, c[2]->at - c[0]->at) / area;
    const double w2 = cross2(c[1]->at - c[0]->at, p - c[0]->at) / area;
    return (1 - w1 - w2) * c[0]->z + w1 * c[1]->z + w2 * c[2]->z;
  };

  // Split the line at every stretch's ends; over each piece the nearest stretch covering it
  // shows. Runs of pieces showing one triangle are that triangle's visible stretch.
  std::vector<double> cuts{0.0, 1.0};
  for (const Stretch& s : stretches) cuts.push_back(s.enter), cuts.push_back(s.leave);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end(), [](double a, double b) { return b - a < kSameT; }),
             cuts.end());
  struct Run {
    double from, to;
    const Stretch* stretch;  // nullptr: no egg
  };
  std::vector<Run> runs;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double middle = 0.5 * (cuts[k] + cuts[k + 1]);
    const Stretch* shown = nullptr;
    double nearest = std::numeric_limits<double>::infinity();
    for (const Stretch& s : stretches)
      if (s.enter <= middle && middle <= s.leave) {
        const double z = depthAt(s.triangle, middle);
        if (z < nearest) nearest = z, shown = &s;
      }
    if (!runs.empty() && runs.back().stretch == shown)
      runs.back().to = cuts[k + 1];
    else
      runs.push_back({cuts[k], cuts[k + 1], shown});
  }

  // Lit as the Gouraud program lights a vertex: the clamped total, interpolated, then output.
  auto litVertex = [&](std::uint32_t index) {
    return gouraudVertexColour(lighting, mesh.vertices[index], region.camera.eye);
  };
  std::vector<SliceCrossing> crossings;
  auto cross = [&](const Stretch& s, int edge, double t, bool silhouette) {
    if (edge < 0) return;  // the line's own end, inside the triangle: no edge there
    SliceCrossing c;
    c.t = t;
    c.at = line.from + t * direction;
    c.silhouette = silhouette;
    c.vertices = {mesh.indices[3 * s.triangle + edge], mesh.indices[3 * s.triangle + (edge + 1) % 3]};
    const Projected& a = projected[c.vertices[0]];
    const Projected& b = projected[c.vertices[1]];
    const glm::dvec2 ab = b.at - a.at;
    const double onScreen = std::clamp(glm::dot(c.at - a.at, ab) / glm::dot(ab, ab), 0.0, 1.0);
    // Perspective-correct: what is affine in the view's pixels is attribute / w and 1 / w.
    c.along = (onScreen / b.w) / ((1 - onScreen) / a.w + onScreen / b.w);
    const Colour ca = litVertex(c.vertices[0]), cb = litVertex(c.vertices[1]);
    c.vertexColours = {outputColour(lighting, ca), outputColour(lighting, cb)};
    c.colour = outputColour(lighting, (1 - c.along) * ca + c.along * cb);
    crossings.push_back(c);
  };
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& run = runs[k];
    if (!run.stretch) continue;
    const Run* before = k > 0 ? &runs[k - 1] : nullptr;
    const Run* after = k + 1 < runs.size() ? &runs[k + 1] : nullptr;
    // The run's start: the edge it entered through, where that is where it starts showing (not
    // where a nearer triangle stopped hiding it, which is that triangle's edge, counted there).
    const bool enteredHere = std::abs(run.stretch->enter - run.from) < kSameT;
    if (!before || !before->stretch) {
      if (enteredHere) cross(*run.stretch, run.stretch->enterEdge, run.from, true);
    } else if (enteredHere && std::abs(before->stretch->leave - run.from) >= kSameT) {
      cross(*run.stretch, run.stretch->enterEdge, run.from, false);  // it comes out in front
    }
    const bool leftHere = std::abs(run.stretch->leave - run.to) < kSameT;
    if (leftHere) cross(*run.stretch, run.stretch->leaveEdge, run.to, !after || !after->stretch);
  }
  return crossings;
}

FramePlan regionAlone(const FramePlan& plan, const ViewRegion& region, const EggLook& look,
                      SurfaceView surface) {
  FramePlan alone;
  alone.width = region.viewport.width;
  alone.height = region.viewport.height;
  alone.subdivisions = plan.subdivisions;
  // A coverage image is white on black: its background is black whatever the scene's is.
  alone.background = surface == SurfaceView::Coverage ? Colour(0) : plan.background;
  alone.lighting = plan.lighting;
  alone.layout = Layout::Single;
  ViewRegion r = region;
  r.scissor = r.viewport = PixelRect{0, 0, alone.width, alone.height};
  r.look = look;
  r.surface = surface;
  r.difference = false;
  alone.regions.push_back(r);
  return alone;
}

SliceLine horizontalSlice(int width, int y) {
  return {glm::dvec2(0, y), glm::dvec2(std::max(width - 1, 0), y)};
}

double luminance(const glm::dvec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

int brightestRow(const Image& image, const Image& coverage) {
  double best = -1;
  int first = -1, last = -1;
  for (int y = 0; y < image.height && y < coverage.height; ++y)
    for (int x = 0; x < image.width && x < coverage.width; ++x) {
      if (coverage.pixel(x, y)[0] != 255) continue;
      const std::uint8_t* p = image.pixel(x, y);
      const double l = luminance(glm::dvec3(p[0], p[1], p[2]));
      if (l > best)
        best = l, first = last = y;
      else if (l == best)
        last = y;
    }
  return first < 0 ? image.height / 2 : (first + last) / 2;
}

}  // namespace eggshade
