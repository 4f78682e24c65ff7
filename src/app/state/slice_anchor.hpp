// The intensity slice's line as the viewer keeps it (docs/viewer.md, "Teaching tools"): in shares of
// the viewport of the egg it was drawn on, so that it stays on the same part of the egg when the
// window is resized, and shows on both eggs side by side.
#pragma once

#include <cstddef>
#include <glm/vec2.hpp>
#include <optional>

#include "core/frame_plan.hpp"
#include "core/slice.hpp"

namespace eggshade {

struct SliceAnchor {
  glm::dvec2 from{0}, to{0};  // 0–1 of the viewport's width and height, from its top-left
  std::size_t region = 0;     // the region it was drawn in
  bool operator==(const SliceAnchor&) const = default;
};

// Where framebuffer pixel (x, y) lies in the egg's viewport under it, in its shares: nothing
// outside every region's egg. `region` is set to the region's index.
std::optional<glm::dvec2> viewportShare(const FramePlan& plan, int x, int y, std::size_t& region);
// The line in the viewport's pixels (from its top-left, centres at integers), its ends rounded
// to pixel centres (a sample per column or row).
SliceLine lineInViewport(const SliceAnchor& anchor, const PixelRect& viewport);
// The region of `plan` the slice is shown in: the anchor's if the plan has it, else the first.
std::size_t sliceRegion(const FramePlan& plan, const std::optional<SliceAnchor>& anchor);

}  // namespace eggshade
