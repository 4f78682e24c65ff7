// Projecting the egg into each region, and the layout as JSON.
#include "app/state/layout_log.hpp"

#include <algorithm>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include "core/egg.hpp"
#include "core/json_text.hpp"

namespace eggshade {
namespace {

nlohmann::ordered_json toJson(const ScreenRect& r) { return {r.x, r.y, r.width, r.height}; }

}  // namespace

ScreenLayout screenLayout(const FramePlan& plan, double windowWidth, double windowHeight) {
  static const std::vector<glm::dvec3> samples = eggSurfaceSamples(64);
  ScreenLayout layout;
  layout.windowWidth = windowWidth;
  layout.windowHeight = windowHeight;
  layout.framebufferWidth = plan.width;
  layout.framebufferHeight = plan.height;
  const double sx = windowWidth / plan.width, sy = windowHeight / plan.height;  // pixels → points
  for (const ViewRegion& region : plan.regions) {
    ScreenLayout::Region out;
    const PixelRect& s = region.scissor;
    out.rect = {s.x * sx, s.y * sy, s.width * sx, s.height * sy};
    out.shading = region.look.shading;
    out.reference = region.look.reference;
    out.difference = region.difference;
    const glm::dmat4 toClip = region.camera.projection * region.camera.view;
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const glm::dvec3& p : samples) {
      const glm::dvec4 clip = toClip * glm::dvec4(p, 1.0);
      if (clip.w <= 0) continue;
      const double px = region.viewport.x + (clip.x / clip.w * 0.5 + 0.5) * region.viewport.width;
      const double py = region.viewport.y + (0.5 - clip.y / clip.w * 0.5) * region.viewport.height;
      x0 = std::min(x0, px), y0 = std::min(y0, py), x1 = std::max(x1, px), y1 = std::max(y1, py);
    }
    // Only the part inside both the region's own pixels and its viewport shows.
    const PixelRect& v = region.viewport;
    x0 = std::max({x0, double(s.x), double(v.x)}), y0 = std::max({y0, double(s.y), double(v.y)});
    x1 = std::min({x1, double(s.x + s.width), double(v.x + v.width)});
    y1 = std::min({y1, double(s.y + s.height), double(v.y + v.height)});
    if (x1 > x0 && y1 > y0) out.egg = ScreenRect{x0 * sx, y0 * sy, (x1 - x0) * sx, (y1 - y0) * sy};
    layout.regions.push_back(out);
  }
  return layout;
}

std::string layoutJson(const ScreenLayout& layout) {
  nlohmann::ordered_json out;
  out["window"] = {layout.windowWidth, layout.windowHeight};
  out["framebuffer"] = {layout.framebufferWidth, layout.framebufferHeight};
  out["panel"] = layout.panel ? toJson(*layout.panel) : nlohmann::ordered_json();
  out["probe_window"] = layout.probeWindow ? toJson(*layout.probeWindow) : nlohmann::ordered_json();
  nlohmann::ordered_json regions = nlohmann::ordered_json::array();
  for (const ScreenLayout::Region& r : layout.regions) {
    nlohmann::ordered_json region;
    region["rect"] = toJson(r.rect);
    region["shading"] = r.reference ? "reference" : toString(r.shading);
    region["difference"] = r.difference;
    region["egg"] = r.egg ? toJson(*r.egg) : nlohmann::ordered_json();
    regions.push_back(region);
  }
  out["regions"] = regions;
  out["scene_area"] = layout.sceneArea ? toJson(*layout.sceneArea) : nlohmann::ordered_json();
  if (layout.difference) {
    const DifferenceStats& d = *layout.difference;
    out["difference"] = {{"egg_pixels", d.eggPixels},
                         {"mean", d.mean},
                         {"max", d.max},
                         {"share_over_4", d.shareOver4},
                         {"share_over_16", d.shareOver16}};
  } else {
    out["difference"] = nullptr;
  }
  out["dialog"] = layout.dialog ? toJson(*layout.dialog) : nlohmann::ordered_json();
  nlohmann::ordered_json widgets = nlohmann::ordered_json::object();
  for (const auto& [name, rect] : layout.widgets) widgets[name] = toJson(rect);
  out["widgets"] = widgets;
  out["toasts"] = layout.toasts;
  nlohmann::ordered_json texts = nlohmann::ordered_json::array();
  for (const CanvasText& t : layout.canvasTexts)
    texts.push_back({{"text", t.text}, {"rect", toJson(t.rect)}});
  out["canvas_texts"] = texts;
  nlohmann::ordered_json overflow = nlohmann::ordered_json::object();
  for (const auto& [window, points] : layout.overflow) overflow[window] = points;
  out["overflow"] = overflow;
  out["untranslated"] = layout.untranslated;
  out["ui_scale"] = layout.uiScale;
  nlohmann::ordered_json markers = nlohmann::ordered_json::array(), arrows = nlohmann::ordered_json::array(),
                         lights = nlohmann::ordered_json::array();
  for (const ScreenLayout::Marker& m : layout.markers)
    markers.push_back({{"light", m.light}, {"x", m.x}, {"y", m.y}});
  for (const ScreenLayout::Arrow& a : layout.arrows)
    arrows.push_back({{"light", a.light}, {"x", a.x}, {"y", a.y}, {"dx", a.dx}, {"dy", a.dy}});
  for (const Light& l : layout.lights)
    lights.push_back({{"azimuth", l.azimuth}, {"elevation", l.elevation}, {"distance", l.distance}});
  out["markers"] = markers;
  out["arrows"] = arrows;
  out["lights"] = lights;
  out["camera"] = {{"azimuth", layout.camera.azimuth},
                   {"elevation", layout.camera.elevation},
                   {"distance", layout.camera.distance},
                   {"fov", layout.camera.fov}};
  out["scene_quality"] = {{"full", layout.sceneFull}, {"scale", layout.sceneScale}};
  return jsonText(out);
}

}  // namespace eggshade
