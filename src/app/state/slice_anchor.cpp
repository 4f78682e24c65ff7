// Framebuffer pixels to a viewport's shares and back.
#include "app/state/slice_anchor.hpp"

#include <algorithm>
#include <cmath>

namespace eggshade {

std::optional<glm::dvec2> viewportShare(const FramePlan& plan, int x, int y, std::size_t& region) {
  const ViewRegion* r = plan.regionAt(x, y);
  if (!r || !r->shows(x, y) || r->viewport.width <= 0 || r->viewport.height <= 0) return std::nullopt;
  region = static_cast<std::size_t>(r - plan.regions.data());
  return glm::dvec2((x - r->viewport.x + 0.5) / r->viewport.width,
                    (y - r->viewport.y + 0.5) / r->viewport.height);
}

SliceLine lineInViewport(const SliceAnchor& anchor, const PixelRect& viewport) {
  const auto pixel = [&](const glm::dvec2& share) {
    const double x =
        std::clamp(std::floor(share.x * viewport.width), 0.0, std::max(viewport.width - 1.0, 0.0));
    const double y =
        std::clamp(std::floor(share.y * viewport.height), 0.0, std::max(viewport.height - 1.0, 0.0));
    return glm::dvec2(x, y);
  };
  return {pixel(anchor.from), pixel(anchor.to)};
}

std::size_t sliceRegion(const FramePlan& plan, const std::optional<SliceAnchor>& anchor) {
  return anchor && anchor->region < plan.regions.size() ? anchor->region : 0;
}

}  // namespace eggshade
