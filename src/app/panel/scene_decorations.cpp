// Labels, divider, legend and off-screen light arrows, on ImGui's background draw list.
#include "app/panel/scene_decorations.hpp"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <glm/common.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "app/state/canvas_words.hpp"
#include "app/state/messages.hpp"

namespace eggshade {
namespace {

constexpr float kArrowPoints = 7;  // an arrow's size at UI scale 1

ImU32 lightColour(const Light& light) {
  glm::dvec3 c = glm::clamp(light.diffuse, 0.0, 1.0);
  if (std::max({c.x, c.y, c.z}) < 0.05) c = glm::dvec3(0.5);
  return IM_COL32(int(c.x * 255), int(c.y * 255), int(c.z * 255), 255);
}

// A label in a dark box, so that it reads over any egg.
void label(ImDrawList* draw, ImVec2 at, const char* text, float pad) {
  const ImVec2 size = ImGui::CalcTextSize(text);
  draw->AddRectFilled(ImVec2(at.x - pad, at.y - pad / 2),
                      ImVec2(at.x + size.x + pad, at.y + size.y + pad / 2), IM_COL32(0, 0, 0, 150), pad);
  draw->AddText(at, IM_COL32(240, 240, 240, 255), text);
}

// A label in `size`-pixel type, wrapped at `wrap` points: presentation mode's caption. Returns
// its box as the layout log has the canvas's texts.
ScreenRect largeLabel(ImDrawList* draw, ImVec2 at, const std::string& text, float pad, float size,
                      float wrap) {
  ImFont* font = ImGui::GetFont();
  const ImVec2 extent = font->CalcTextSizeA(size, FLT_MAX, wrap, text.c_str());
  draw->AddRectFilled(ImVec2(at.x - pad, at.y - pad / 2),
                      ImVec2(at.x + extent.x + pad, at.y + extent.y + pad / 2), IM_COL32(0, 0, 0, 170), pad);
  draw->AddText(font, size, at, IM_COL32(250, 250, 250, 255), text.c_str(), nullptr, wrap);
  return {at.x - pad, at.y - pad / 2, extent.x + 2 * pad, extent.y + pad};
}

// Presentation mode's caption's title and line, their type sizes and their wrapped extents.
struct StepCaption {
  std::string title, text;
  float titleSize = 0, textSize = 0, wrap = 0;
  ImVec2 titleExtent, textExtent;
};
StepCaption stepCaptionFor(const ViewerState& state, float width, float pad) {
  const LessonStep& step = lessonSteps(state.lesson())[static_cast<std::size_t>(state.step())];
  const Language language = currentLanguage();
  StepCaption c{step.title.in(language),
                step.text.in(language),
                ImGui::GetFontSize() * 1.6f,
                ImGui::GetFontSize() * 1.15f,
                std::max(100.0f, width - 8 * pad),
                {},
                {}};
  ImFont* font = ImGui::GetFont();
  c.titleExtent = font->CalcTextSizeA(c.titleSize, FLT_MAX, c.wrap, c.title.c_str());
  c.textExtent = font->CalcTextSizeA(c.textSize, FLT_MAX, c.wrap, c.text.c_str());
  return c;
}

// The caption (docs/viewer.md "Presentation mode"): the lesson step's title in large type and
// its line of text, in the middle of `left`..`right`, ending at `bottom`.
void stepCaption(ImDrawList* draw, const ViewerState& state, float left, float right, float bottom, float pad,
                 std::vector<CanvasText>& shown) {
  const StepCaption c = stepCaptionFor(state, right - left, pad);
  const float middle = (left + right) / 2;
  const float textTop = bottom - c.textExtent.y - pad, titleTop = textTop - c.titleExtent.y - 2 * pad;
  shown.push_back({c.title, largeLabel(draw, ImVec2(middle - c.titleExtent.x / 2, titleTop), c.title, pad,
                                       c.titleSize, c.wrap)});
  shown.push_back({c.text, largeLabel(draw, ImVec2(middle - c.textExtent.x / 2, textTop), c.text, pad,
                                      c.textSize, c.wrap)});
}

}  // namespace

float stepCaptionHeight(const ViewerState& state, double width, float uiScale) {
  if (!state.presenting() || state.step() < 0) return 0;
  const float pad = 6 * uiScale;
  const StepCaption c = stepCaptionFor(state, float(width), pad);
  return c.titleExtent.y + c.textExtent.y + 5 * pad;
}

namespace {

// An arrow's triangle at `tip` pointing along `d`, in the light's colour.
void drawArrow(ImDrawList* draw, ImVec2 tip, ImVec2 d, ImU32 colour, float size) {
  const ImVec2 n{-d.y, d.x};
  // A long, narrow head reads as pointing, whichever way it points.
  const ImVec2 back(tip.x - d.x * size * 2.4f, tip.y - d.y * size * 2.4f);
  const ImVec2 a(back.x + n.x * size * 0.85f, back.y + n.y * size * 0.85f);
  const ImVec2 b(back.x - n.x * size * 0.85f, back.y - n.y * size * 0.85f);
  draw->AddTriangleFilled(tip, a, b, colour);
  draw->AddTriangle(tip, a, b, IM_COL32(255, 255, 255, 200), 1.0f);
}

// The heat map's colour scale with its steps, and the numbers.
void legend(ImDrawList* draw, const ViewRegion& region, double sx, double sy, float scale,
            const std::optional<DifferenceStats>& stats) {
  const PixelRect& v = region.viewport;
  const float barWidth = 14 * scale, barHeight = float(std::min(v.height * sy * 0.5, 260.0 * scale));
  const float x = float((v.x + v.width) * sx) - barWidth - 70 * scale,
              y = float((v.y + v.height) * sy) - barHeight - 90 * scale;
  constexpr int kBands = 64;
  for (int k = 0; k < kBands; ++k) {
    const int h = 255 * (kBands - 1 - k) / (kBands - 1);
    const auto c = heatColour(h);
    const float y0 = y + barHeight * k / kBands, y1 = y + barHeight * (k + 1) / kBands;
    draw->AddRectFilled(ImVec2(x, y0), ImVec2(x + barWidth, y1), IM_COL32(c[0], c[1], c[2], 255));
  }
  draw->AddRect(ImVec2(x, y), ImVec2(x + barWidth, y + barHeight), IM_COL32(200, 200, 200, 255));
  // Ticks in 8-bit steps of |left − right|: the top of the bar is 255 / gain steps.
  const double top = 255.0 / region.gain;
  for (int k = 0; k <= 4; ++k) {
    const double steps = top * k / 4;
    const float ty = y + barHeight * float(1 - k / 4.0);
    char text[32];
    std::snprintf(text, sizeof text, k == 4 ? ">= %.0f" : "%.0f", steps);
    draw->AddLine(ImVec2(x + barWidth, ty), ImVec2(x + barWidth + 4 * scale, ty),
                  IM_COL32(220, 220, 220, 255));
    draw->AddText(ImVec2(x + barWidth + 6 * scale, ty - ImGui::GetFontSize() / 2),
                  IM_COL32(230, 230, 230, 255), text);
  }
  // The heading and the numbers end at the region's right edge, measured in the panel's font
  // (its width depends on the font and the UI scale): they stay beside the egg, not over it.
  const float right = float((v.x + v.width) * sx) - 8 * scale;
  char heading[64];
  std::snprintf(heading, sizeof heading, tr("|left - right|\nsteps, gain x%d"), region.gain);
  const ImVec2 headingSize = ImGui::CalcTextSize(heading);
  label(draw, ImVec2(right - headingSize.x, y - headingSize.y - 12 * scale), heading, 4 * scale);
  if (!stats) return;
  char lines[240];
  std::snprintf(lines, sizeof lines,
                tr("mean %.2f  max %s\nover 4: %.1f %%  over 16: %.1f %%\nof %zu egg pixels"), stats->mean,
                trCount(stats->max, "%d step", "%d steps").c_str(), 100 * stats->shareOver4,
                100 * stats->shareOver16, stats->eggPixels);
  label(draw, ImVec2(right - ImGui::CalcTextSize(lines).x, y + barHeight + 12 * scale), lines, 4 * scale);
}

}  // namespace

std::vector<LightArrow> lightArrows(const FramePlan& plan, double insetPixels) {
  std::vector<LightArrow> arrows;
  for (const ViewRegion& region : plan.regions) {
    if (region.viewport.empty() || region.scissor.empty() || region.difference) continue;
    // Regions through one viewport (a wipe's halves) are one view: a marker in either half shows,
    // and the arrows are drawn once, at the view's edge.
    const auto first = std::find_if(plan.regions.begin(), plan.regions.end(),
                                    [&](const ViewRegion& r) { return r.viewport == region.viewport; });
    if (&*first != &region) continue;
    PixelRect shown;
    for (const ViewRegion& r : plan.regions)
      if (r.viewport == region.viewport) shown = unite(shown, intersect(r.viewport, r.scissor));
    for (std::size_t k = 0; k < plan.lighting.lights.size(); ++k)
      if (const auto a =
              edgeArrow(region.camera, region.viewport, shown, plan.lighting.lights[k].position, insetPixels))
        arrows.push_back({k, a->tip, a->direction});
  }
  return arrows;
}

std::vector<CanvasText> drawSceneDecorations(const FramePlan& plan, const ViewerState& state,
                                             double windowWidth, double windowHeight, float uiScale,
                                             const std::optional<DifferenceStats>& difference) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const double sx = windowWidth / plan.width, sy = windowHeight / plan.height;  // pixels → points
  const float pad = 6 * uiScale, line = ImGui::GetFontSize() + 3 * pad;
  std::vector<CanvasText> shown;
  const auto put = [&](ImVec2 at, const std::string& text) {
    label(draw, at, text.c_str(), pad);
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    shown.push_back({text, {at.x - pad, at.y - pad / 2, size.x + 2 * pad, size.y + pad}});
  };
  // The scene area in points: what the regions' viewports cover together.
  double areaLeft = windowWidth, areaTop = windowHeight, areaRight = 0, areaBottom = 0;
  for (const ViewRegion& r : plan.regions) {
    areaLeft = std::min(areaLeft, r.viewport.x * sx), areaTop = std::min(areaTop, r.viewport.y * sy);
    areaRight = std::max(areaRight, (r.viewport.x + r.viewport.width) * sx);
    areaBottom = std::max(areaBottom, (r.viewport.y + r.viewport.height) * sy);
  }
  const float middle = float(areaLeft + areaRight) / 2;
  // The top line: with the panel hidden, how to bring it back (at the left); in a lesson, its
  // title (in the middle, or under the hint when they would meet), which stays while the
  // panel's text is scrolled away or hidden.
  float labelsTop = float(areaTop) + 2 * pad;
  float hintRight = -1e9f;
  if (state.panelMode() == ViewerState::PanelMode::Hidden) {
    const std::string hint = hiddenPanelHint();
    put(ImVec2(2 * pad, 2 * pad), hint);
    hintRight = 3 * pad + ImGui::CalcTextSize(hint.c_str()).x;
  }
  if (state.lesson() >= 0) {
    const std::string caption = lessonCaption(state.lesson());
    float x = middle - ImGui::CalcTextSize(caption.c_str()).x / 2, y = labelsTop;
    if (x < hintRight + 2 * pad) x = std::max(float(areaLeft) + 2 * pad, hintRight + 2 * pad);
    if (x + ImGui::CalcTextSize(caption.c_str()).x > float(areaRight)) x = 2 * pad, y += line;
    put(ImVec2(x, y), caption);
    labelsTop = y + line;
  } else if (hintRight > middle - 40 * uiScale) {
    labelsTop += line;  // a narrow window: the eggs' labels under the hint
  }
  const bool withSpecular = specularModelsDiffer(plan);
  if (state.view.lightMarkers)
    for (const LightArrow& arrow : lightArrows(plan, kArrowPoints * 1.5 * uiScale / sx)) {
      const LitLight& lit = plan.lighting.lights[arrow.lit];
      drawArrow(draw, ImVec2(float(arrow.tip.x * sx), float(arrow.tip.y * sy)),
                ImVec2(float(arrow.direction.x), float(arrow.direction.y)), lightColour(lit.light),
                kArrowPoints * uiScale);
    }
  for (const ViewRegion& region : plan.regions) {
    if (region.viewport.empty() || region.scissor.empty()) continue;
    // Every egg says what it shows, the single one too (docs/viewer.md).
    const std::string text = regionLabel(region, withSpecular);
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    const double left = std::max(region.viewport.x, region.scissor.x);
    const double right =
        std::min(region.viewport.x + region.viewport.width, region.scissor.x + region.scissor.width);
    const float x = plan.layout == Layout::Wipe
                        ? (&region == &plan.regions.front() ? float(right * sx) - size.x - 3 * pad
                                                            : float(left * sx) + 3 * pad)
                        : float((left + right) / 2 * sx) - size.x / 2;
    // The lower of two stacked eggs has its label at its own top.
    const float y =
        region.viewport.y * sy > areaTop + 1 ? float(region.viewport.y * sy) + 2 * pad : labelsTop;
    put(ImVec2(x, y), text);
    if (region.difference) legend(draw, region, sx, sy, uiScale, difference);
  }
  // What the view leaves out (T, solo, V): under the eggs, in the middle.
  const std::string note = viewNote(state.view);
  if (!note.empty())
    put(ImVec2(middle - ImGui::CalcTextSize(note.c_str()).x / 2, float(areaBottom) - line), note);
  // Under the scene area, in the band the loop keeps for it (stepCaptionHeight).
  if (state.presenting() && state.step() >= 0)
    stepCaption(draw, state, float(areaLeft), float(areaRight), float(windowHeight) - pad, pad, shown);
  if (plan.layout == Layout::Wipe) {
    const float x = static_cast<float>(state.dividerX());
    draw->AddLine(ImVec2(x, 0), ImVec2(x, float(windowHeight)), IM_COL32(230, 230, 230, 200), 2.0f * uiScale);
  }
  return shown;
}

// The intensity slice's line over every egg, a tick where it crosses an edge of the mesh.
void drawSliceLine(const SliceDisplay& slice, double windowWidth, double windowHeight, int framebufferWidth,
                   int framebufferHeight, float uiScale) {
  if (!slice.ready) return;
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const glm::dvec2 d = slice.slice.line.to - slice.slice.line.from;
  const double length = std::max(std::hypot(d.x, d.y), 1e-9);
  const glm::dvec2 across(-d.y / length, d.x / length);
  const float tick = 4 * uiScale;
  const double sx = windowWidth / framebufferWidth, sy = windowHeight / framebufferHeight;  // pixels → points
  const auto toWindow = [&](const PixelRect& v, const glm::dvec2& at) {
    return ImVec2(float((v.x + at.x + 0.5) * sx), float((v.y + at.y + 0.5) * sy));
  };
  for (const PixelRect& viewport : slice.viewports) {
    const ImVec2 a = toWindow(viewport, slice.slice.line.from), b = toWindow(viewport, slice.slice.line.to);
    draw->AddLine(a, b, IM_COL32(0, 0, 0, 160), 4.5f * uiScale);
    draw->AddLine(a, b, IM_COL32(255, 255, 90, 255), 2.0f * uiScale);
    for (const SliceCrossing& c : slice.slice.crossings) {
      const ImVec2 p = toWindow(viewport, c.at);
      draw->AddLine(ImVec2(p.x - float(across.x) * tick, p.y - float(across.y) * tick),
                    ImVec2(p.x + float(across.x) * tick, p.y + float(across.y) * tick),
                    IM_COL32(255, 255, 90, 230), 1.5f);
    }
  }
}

}  // namespace eggshade
