// Regions, cameras and lighting inputs of a frame.
#include "core/frame_plan.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace eggshade {

bool ViewRegion::operator==(const ViewRegion& o) const {
  return scissor == o.scissor && viewport == o.viewport && camera.view == o.camera.view &&
         camera.projection == o.camera.projection && camera.eye == o.camera.eye && shading == o.shading &&
         surface == o.surface;
}

bool FramePlan::operator==(const FramePlan& o) const {
  return width == o.width && height == o.height && subdivisions == o.subdivisions &&
         background == o.background && lighting == o.lighting && regions == o.regions;
}

const ViewRegion* FramePlan::regionAt(int x, int y) const {
  for (const ViewRegion& region : regions)
    if (region.scissor.contains(x, y)) return &region;
  return nullptr;
}

int wipeColumn(double split, int width) {
  if (width < 2) return width;
  return std::clamp(static_cast<int>(std::lround(split * width)), 1, width - 1);
}

FramePlan planFrame(const Scene& scene, const FrameOptions& options, int width, int height) {
  assert(width > 0 && height > 0);
  FramePlan plan;
  plan.width = width;
  plan.height = height;
  plan.subdivisions = scene.subdivisions;
  plan.background = scene.background;
  plan.lighting = lightingInputs(scene, options.terms, options.solo);
  ViewRegion whole;
  whole.scissor = whole.viewport = {0, 0, width, height};
  whole.camera = viewProjection(scene.camera, width, height);
  whole.shading = scene.shading;
  whole.surface = options.surface;
  if (!options.wipe) {
    plan.regions.push_back(whole);
    return plan;
  }
  const int split = wipeColumn(options.wipeSplit, width);
  ViewRegion left = whole, right = whole;
  left.scissor = {0, 0, split, height};
  left.shading = options.left;
  right.scissor = {split, 0, width - split, height};
  right.shading = options.right;
  plan.regions = {left, right};
  return plan;
}

Ray regionRay(const ViewRegion& region, int x, int y) {
  const PixelRect& v = region.viewport;
  return pixelRay(region.camera, v.width, v.height, x - v.x, y - v.y);
}

}  // namespace eggshade
