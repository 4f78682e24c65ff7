// What the viewer draws over the scene with Dear ImGui (window coordinates, behind the panel):
// each region's label, the view's note, the lesson's title, the hidden panel's hint, the wipe's
// divider, the difference view's legend and numbers, and an arrow at the edge of a region for
// each light whose marker lies outside it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/state/layout_log.hpp"
#include "app/state/slice_display.hpp"
#include "app/state/viewer_state.hpp"
#include "core/difference.hpp"
#include "core/frame_plan.hpp"
#include "core/light_markers.hpp"

namespace eggshade {

// `windowWidth/Height` in screen points; the plan's pixels are the framebuffer's. Returns the texts
// written on the canvas (app/state/canvas_words.hpp: the eggs' labels, the view's note, the lesson's
// title, the hidden panel's hint), for the layout log.
std::vector<CanvasText> drawSceneDecorations(const FramePlan& plan, const ViewerState& state,
                                             double windowWidth, double windowHeight, float uiScale,
                                             const std::optional<DifferenceStats>& difference);

// The height (screen points) of presentation mode's caption under the scene area, for a scene
// area `width` points wide: the loop keeps that band free of the egg; 0 when there is none (not
// presenting, or not in a lesson). Within a frame (it measures with the panel's font).
float stepCaptionHeight(const ViewerState& state, double width, float uiScale);

// The intensity slice's line (app/state/slice_display.hpp) over every egg, in the background
// draw list as the labels are: framebuffer pixels to window points at the two sizes' ratio.
void drawSliceLine(const SliceDisplay& slice, double windowWidth, double windowHeight, int framebufferWidth,
                   int framebufferHeight, float uiScale);

// The arrows at the views' edges for the lights whose markers do not show (pixels; `lit` indexes
// plan.lighting.lights). A wipe's two halves are one view.
struct LightArrow {
  std::size_t lit = 0;
  glm::dvec2 tip{0}, direction{0};
};
std::vector<LightArrow> lightArrows(const FramePlan& plan, double insetPixels);

}  // namespace eggshade
