// Which line, which looks: the state's line or the default one, the frame's two sides (one egg:
// beside the other of Gouraud and Phong) and the reference.
#include "app/loop/slice_tracker.hpp"

#include <algorithm>

namespace eggshade {

SliceTracker::Inputs SliceTracker::inputsOf(const ViewerState& state, const FramePlan& plan,
                                            const ProbeDisplay& probe, int shaderGeneration) {
  return {plan, state.sliceLine(), probe.active && probe.visible, probe.x, probe.y, shaderGeneration};
}

bool SliceTracker::stale(const ViewerState& state, const FramePlan& plan, const ProbeDisplay& probe,
                         int shaderGeneration) const {
  return state.view.slice && (!computed_ || !(*computed_ == inputsOf(state, plan, probe, shaderGeneration)));
}

bool SliceTracker::update(const ViewerState& state, const FramePlan& plan, EggMeshCache& meshes,
                          Renderer& renderer, int samples, const ProbeDisplay& probe, int shaderGeneration) {
  if (!state.view.slice || plan.regions.empty()) {
    computed_.reset();
    kept_.reset();
    display_.ready = false;
    return false;
  }
  const Inputs inputs = inputsOf(state, plan, probe, shaderGeneration);
  if (computed_ && *computed_ == inputs) return false;
  const auto now = std::chrono::steady_clock::now();
  if (display_.ready && now - last_ < kInterval) return false;
  computed_ = inputs;  // what this update answers, a slice or none: the loop does not ask again
  last_ = now;

  std::size_t index = sliceRegion(plan, state.sliceLine());
  // The default line: the row through the probed pixel, in its egg's view; else through the
  // reference's brightest pixel, in the first egg's.
  if (!state.sliceLine() && inputs.probeVisible)
    if (const ViewRegion* r = plan.regionAt(probe.x, probe.y))
      index = static_cast<std::size_t>(r - plan.regions.data());
  const ViewRegion& region = plan.regions[index];
  if (region.viewport.width <= 0 || region.viewport.height <= 0) {
    display_.ready = false;
    return false;
  }
  // One egg: its look beside the other of Gouraud and Phong (Gouraud beside anything else).
  EggLook left = region.look, right = region.look;
  if (region.look.shading == Shading::Gouraud)
    right.shading = Shading::Phong;
  else
    left.shading = Shading::Gouraud;
  const SliceLooks looks = sliceLooks(plan, index, left, right);
  if (!kept_ || !(kept_->plan == plan) || kept_->region != index ||
      kept_->shaderGeneration != shaderGeneration || !(kept_->images.looks == looks)) {
    kept_.reset();  // its memory goes before the new images' is asked for
    kept_ = KeptImages{plan, index, shaderGeneration,
                       drawSliceImages(renderer, meshes, plan, region, looks, samples)};
  }
  SliceLine line;
  if (const auto& anchor = state.sliceLine())
    line = lineInViewport(*anchor, region.viewport);
  else if (inputs.probeVisible)
    line = horizontalSlice(region.viewport.width, probe.y - region.viewport.y);
  else
    line = defaultSliceLine(kept_->images);
  display_.slice = sliceOf(kept_->images, plan, region, meshes, line);
  display_.view = region.viewport;
  display_.viewports.clear();
  // Every egg's view the line shows on, once each (a wipe's two parts share one).
  for (const ViewRegion& r : plan.regions)
    if (std::find(display_.viewports.begin(), display_.viewports.end(), r.viewport) ==
        display_.viewports.end())
      display_.viewports.push_back(r.viewport);
  display_.drawnLine = state.sliceLine().has_value();
  display_.ready = true;
  ++display_.generation;
  return true;
}

}  // namespace eggshade
