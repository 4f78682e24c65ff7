// Regions, cameras and lighting inputs of a frame, for each layout.
#include "core/frame_plan.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include "core/egg.hpp"
#include "core/name_table.hpp"

namespace eggshade {

const char* toString(Layout l) { return rowOf(kLayoutNames, l, &LayoutName::layout).key; }
const char* toString(SideShading s) { return rowOf(kSideShadingNames, s, &SideShadingName::side).key; }
const char* displayName(SideShading s) { return rowOf(kSideShadingNames, s, &SideShadingName::side).name; }

bool parseLayout(const std::string& key, Layout& out) {
  const LayoutName* row = rowWithKey(kLayoutNames, key);
  return row && (out = row->layout, true);
}
bool parseSideShading(const std::string& key, SideShading& out) {
  const SideShadingName* row = rowWithKey(kSideShadingNames, key);
  return row && (out = row->side, true);
}

SideShading sideOf(Shading s) {
  for (const SideShadingName& row : kSideShadingNames)
    if (row.shading == s && row.side != SideShading::Reference && row.side != SideShading::Custom)
      return row.side;
  return SideShading::Phong;  // unreachable: every shading is a side
}

std::string toString(const ComparisonSide& side) {
  return std::string(toString(side.shading)) +
         (side.specular ? std::string("/") + toString(*side.specular) : "");
}

bool parseComparisonSide(const std::string& key, ComparisonSide& out) {
  const std::size_t slash = key.find('/');
  ComparisonSide side;
  if (!parseSideShading(key.substr(0, slash), side.shading)) return false;
  if (slash != std::string::npos && !parseSpecularModel(key.substr(slash + 1), side.specular.emplace()))
    return false;
  out = side;
  return true;
}

std::vector<std::string> comparisonSideKeys() {
  std::vector<std::string> keys;
  for (const SideShadingName& shading : kSideShadingNames) {
    keys.push_back(shading.key);
    for (const SpecularModelName& model : kSpecularModelNames)
      keys.push_back(std::string(shading.key) + "/" + model.key);
  }
  return keys;
}

EggLook lookOf(const ComparisonSide& side, const Scene& scene) {
  const bool reference = side.shading == SideShading::Reference;
  return {rowOf(kSideShadingNames, side.shading, &SideShadingName::side).shading,
          reference ? kReferenceSubdivisions : scene.subdivisions, reference,
          side.specular.value_or(scene.specularModel),
          side.shading == SideShading::Custom && !scene.equation.empty()};
}

const ViewRegion* FramePlan::regionAt(int x, int y) const {
  for (const ViewRegion& region : regions)
    if (region.scissor.contains(x, y)) return &region;
  return nullptr;
}

namespace {

// How wide the egg is in a viewport `height` pixels tall, seen by `camera`: the outline of a
// sphere a little wider than the egg's widest ring (radius about 3.4), centred where the egg is.
double eggWidthPixels(const Camera& camera, int height) {
  constexpr double kRadius = 3.6;
  const double d = std::max(camera.distance, kRadius * 1.01);
  const double halfWidthTangent = kRadius / std::sqrt(d * d - kRadius * kRadius);
  return height * halfWidthTangent / std::tan(glm::radians(camera.fov) / 2);
}

}  // namespace

bool sideBySideFits(const Camera& camera, const PixelRect& area) {
  return eggWidthPixels(camera, area.height) <= 0.95 * (area.width / 2);
}

bool stackedFits(const Camera& camera, const PixelRect& area) {
  return eggWidthPixels(camera, area.height / 2) <= 0.95 * area.width;
}

int wipeColumn(double split, const PixelRect& area) {
  if (area.width < 2) return area.x + area.width;
  return area.x + std::clamp(static_cast<int>(std::lround(split * area.width)), 1, area.width - 1);
}

FramePlan planFrame(const Scene& scene, const FrameOptions& options, int width, int height) {
  assert(width > 0 && height > 0);
  FramePlan plan;
  plan.width = width;
  plan.height = height;
  plan.subdivisions = scene.subdivisions;
  plan.background = scene.background;
  const ComparisonOptions& comparison = options.comparison;
  plan.lighting = lightingInputs(scene, comparison.terms, options.solo);
  plan.layout = comparison.layout;
  const PixelRect whole{0, 0, width, height};
  const PixelRect area = options.sceneArea.empty() ? whole : options.sceneArea;
  // A region framing the egg in `viewport`, owning `scissor`.
  auto region = [&](const PixelRect& scissor, const PixelRect& viewport, const EggLook& look) {
    ViewRegion r;
    r.scissor = scissor;
    r.viewport = viewport;
    r.camera = viewProjection(scene.camera, viewport.width, viewport.height);
    r.look = look;
    r.surface = options.surface;
    return r;
  };
  const EggLook left = lookOf(comparison.left, scene), right = lookOf(comparison.right, scene);
  switch (comparison.layout) {
    case Layout::Single:
      // The scene's own equation draws the single view in every shading (docs/equation.md).
      plan.regions.push_back(
          region(whole, area,
                 {scene.shading, scene.subdivisions, false, scene.specularModel, !scene.equation.empty()}));
      break;
    case Layout::Side: {
      // Two whole eggs, one in each half of the scene area, each framed in its half. The halves
      // are side by side, unless the egg would not fit across half the width and does fit across
      // the whole of a half height: then one above the other (a tall, narrow area). The first
      // region also owns what lies left of (or above) the area, the second what lies beyond.
      if (sideBySideFits(scene.camera, area) || !stackedFits(scene.camera, area)) {
        const int half = area.width / 2, middle = area.x + half;
        plan.regions.push_back(region({0, 0, middle, height}, {area.x, area.y, half, area.height}, left));
        plan.regions.push_back(region({middle, 0, width - middle, height},
                                      {middle, area.y, area.width - half, area.height}, right));
      } else {
        const int half = area.height / 2, middle = area.y + half;
        plan.regions.push_back(region({0, 0, width, middle}, {area.x, area.y, area.width, half}, left));
        plan.regions.push_back(region({0, middle, width, height - middle},
                                      {area.x, middle, area.width, area.height - half}, right));
      }
      break;
    }
    case Layout::Wipe: {
      // One camera over the scene area; the divider splits it.
      const int column = wipeColumn(options.wipeSplit, area);
      plan.regions.push_back(region({0, 0, column, height}, area, left));
      plan.regions.push_back(region({column, 0, width - column, height}, area, right));
      break;
    }
    case Layout::Difference: {
      ViewRegion r = region(whole, area, left);
      r.difference = true;
      r.compared = right;
      r.gain = std::clamp(comparison.diffGain, kMinDiffGain, kMaxDiffGain);
      plan.regions.push_back(r);
      break;
    }
  }
  bool ownEquation = false;
  for (ViewRegion& r : plan.regions) {
    if (options.equationSuspended) r.look.ownEquation = r.compared.ownEquation = false;
    ownEquation = ownEquation || r.look.ownEquation || (r.difference && r.compared.ownEquation);
  }
  if (ownEquation) plan.equation = scene.equation;
  return plan;
}

PixelRect eggBox(const ViewRegion& region, double margin) {
  const EggCapsule c = eggBoundingCapsule(margin);
  return unite(sphereBox(region, glm::dvec3(0, -c.halfLength, 0), c.radius),
               sphereBox(region, glm::dvec3(0, c.halfLength, 0), c.radius));
}

PixelRect sphereBox(const ViewRegion& region, const glm::dvec3& centre, double radius) {
  // In view space the eye is at the origin looking down -z, and a perspective projection's x and
  // y on screen depend on x / -z and y / -z only: the sphere's outline reaches furthest where a
  // plane through the eye touches it, at the angles θ ± α (θ: the centre's, sin α = r / distance)
  // in the planes of x and z, and of y and z. A sphere reaching behind the eye may cover
  // anything the region shows.
  const PixelRect& v = region.viewport;
  const glm::dvec3 c = glm::dvec3(region.camera.view * glm::dvec4(centre, 1.0));
  const glm::dmat4& p = region.camera.projection;
  bool behind = -c.z - radius <= 1e-9;
  double bounds[2][2] = {{0, 0}, {0, 0}};  // per axis: the least and greatest a / -z
  for (int axis = 0; axis < 2 && !behind; ++axis) {
    const double a = c[axis], depth = -c.z, distance = std::sqrt(a * a + depth * depth);
    constexpr double kHalfPi = glm::half_pi<double>();
    const double theta = std::atan2(a, depth), alpha = std::asin(std::min(1.0, radius / distance));
    if (theta + alpha >= kHalfPi - 1e-9 || theta - alpha <= -kHalfPi + 1e-9) behind = true;
    bounds[axis][0] = std::tan(theta - alpha), bounds[axis][1] = std::tan(theta + alpha);
  }
  // What the region shows: its viewport within its scissor.
  const PixelRect shown = intersect(v, region.scissor);
  if (behind) return shown;
  // NDC x = P[0][0] x / -z - P[2][0] (glm is column-major), y alike; y down on screen.
  const double nx0 = p[0][0] * bounds[0][0] - p[2][0], nx1 = p[0][0] * bounds[0][1] - p[2][0];
  const double ny0 = p[1][1] * bounds[1][0] - p[2][1], ny1 = p[1][1] * bounds[1][1] - p[2][1];
  const double x0 = v.x + (std::min(nx0, nx1) * 0.5 + 0.5) * v.width;
  const double x1 = v.x + (std::max(nx0, nx1) * 0.5 + 0.5) * v.width;
  const double y0 = v.y + (0.5 - std::max(ny0, ny1) * 0.5) * v.height;
  const double y1 = v.y + (0.5 - std::min(ny0, ny1) * 0.5) * v.height;
  // A pixel's worth of margin on each side for antialiasing and rounding.
  const int bx0 = static_cast<int>(std::floor(x0)) - 2, by0 = static_cast<int>(std::floor(y0)) - 2;
  const int bx1 = static_cast<int>(std::ceil(x1)) + 2, by1 = static_cast<int>(std::ceil(y1)) + 2;
  return intersect(shown, PixelRect{bx0, by0, bx1 - bx0, by1 - by0});
}

Ray regionRay(const ViewRegion& region, int x, int y) {
  const PixelRect& v = region.viewport;
  return pixelRay(region.camera, v.width, v.height, x - v.x, y - v.y);
}

}  // namespace eggshade
