// Which line, which looks: the state's line or the default one, the frame's two sides (or its
// one look beside Phong) and the reference.
#include "app/loop/slice_tracker.hpp"

#include "gl/offscreen_target.hpp"
#include "gl/slice_drawing.hpp"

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
    display_.ready = false;
    return false;
  }
  const Inputs inputs = inputsOf(state, plan, probe, shaderGeneration);
  if (computed_ && *computed_ == inputs) return false;
  const auto now = std::chrono::steady_clock::now();
  if (state.dragging() && display_.ready && now - last_ < kDragInterval) return false;

  std::size_t index = sliceRegion(plan, state.sliceLine());
  // The default line: the row through the probed pixel, in its egg's view; else through the
  // reference's brightest pixel, in the first egg's.
  if (!state.sliceLine() && inputs.probeVisible)
    if (const ViewRegion* r = plan.regionAt(probe.x, probe.y))
      index = static_cast<std::size_t>(r - plan.regions.data());
  const ViewRegion& region = plan.regions[index];
  if (region.viewport.width <= 0 || region.viewport.height <= 0) return false;
  // A comparison's two sides; a single view's look beside the other shading of Gouraud and Phong.
  SliceLooks looks;
  if (plan.regions.size() == 2) {
    looks.left = plan.regions[0].look, looks.right = plan.regions[1].look;
  } else if (region.difference) {
    looks.left = region.look, looks.right = region.compared;
  } else {
    looks.left = looks.right = region.look;
    (region.look.shading == Shading::Gouraud ? looks.right : looks.left).shading =
        region.look.shading == Shading::Gouraud ? Shading::Phong : Shading::Gouraud;
  }
  looks.reference = {Shading::Phong, kReferenceSubdivisions, true, region.look.specular};
  SliceLine line;
  if (const auto& anchor = state.sliceLine()) {
    line = lineInViewport(*anchor, region.viewport);
  } else if (inputs.probeVisible) {
    line = horizontalSlice(region.viewport.width, probe.y - region.viewport.y);
  } else {
    OffscreenTarget target(region.viewport.width, region.viewport.height, samples);
    renderer.draw(regionAlone(plan, region, looks.reference), meshes, target.target());
    line = horizontalSlice(region.viewport.width, brightestRow(target.read()));
  }
  display_.slice = drawSlice(renderer, meshes, plan, region, looks, line, samples);
  display_.region = index;
  display_.viewports.clear();
  for (const ViewRegion& r : plan.regions) display_.viewports.push_back(r.viewport);
  display_.drawnLine = state.sliceLine().has_value();
  display_.ready = true;
  ++display_.generation;
  computed_ = inputs;
  last_ = now;
  return true;
}

}  // namespace eggshade
