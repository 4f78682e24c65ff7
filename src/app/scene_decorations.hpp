// What the viewer draws over the scene with Dear ImGui (window coordinates, behind the panel):
// each region's label, the wipe's divider, the difference view's legend and numbers, and an
// arrow at the edge of a region for each light whose marker lies outside it.
#pragma once

#include <optional>

#include "app/viewer_state.hpp"
#include "core/difference.hpp"
#include "core/frame_plan.hpp"

namespace eggshade {

// `windowWidth/Height` in screen points; the plan's pixels are the framebuffer's.
void drawSceneDecorations(const FramePlan& plan, const ViewerState& state, double windowWidth,
                          double windowHeight, float uiScale,
                          const std::optional<DifferenceStats>& difference);

// The name a region is labelled with: "Gouraud", "Reference (Phong, N = 1024)", "Gouraud − Phong".
std::string regionLabel(const ViewRegion& region);

}  // namespace eggshade
