// The Slice window (docs/viewer.md, "Teaching tools"): the shaded values along the line for both sides
// and the reference, the mesh's edges marked where the line crosses them; and the line itself
// drawn over every egg, with a tick at each crossing.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/panel/viewer_panel.hpp"
#include "app/state/messages.hpp"

namespace eggshade {
namespace {

ImU32 colourOf(const Rgb8& c, int alpha = 255) { return IM_COL32(c[0], c[1], c[2], alpha); }

const char* lookName(const EggLook& look) {
  if (look.reference) return "Reference";
  return rowOf(kShadingNames, look.shading, &ShadingName::shading).name;
}

}  // namespace

void ViewerPanel::sliceWindow(ViewerState& state, const SliceDisplay& slice) {
  if (!state.view.slice) return;
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  const float width = 420 * uiScale_, height = 330 * uiScale_;
  ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + viewport->WorkSize.x - width - 8,
                                 viewport->WorkPos.y + viewport->WorkSize.y - height - 8),
                          ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_FirstUseEver);
  bool open = true;
  if (!ImGui::Begin(trId("Slice").c_str(), &open, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  if (!open) state.view.slice = false;
  int channel = static_cast<int>(state.view.sliceChannel);
  const char* channels[] = {tr("luminance"), tr("red"), tr("green"), tr("blue")};
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  if (ImGui::Combo(trId("channel").c_str(), &channel, channels, IM_ARRAYSIZE(channels)))
    state.view.sliceChannel = static_cast<SliceChannel>(channel);
  mark("slice.channel");
  ImGui::SameLine();
  ImGui::Checkbox(trId("slice tool").c_str(), &state.view.sliceTool);
  mark("slice.tool");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", tr("a drag on the egg draws the line (Shift+drag always does)"));
  if (state.sliceLine()) {
    ImGui::SameLine();
    if (ImGui::SmallButton(tr("clear##slice"))) state.clearSliceLine();
  }
  if (!slice.ready) {
    ImGui::TextDisabled("%s", tr("Shift+drag on the egg draws the line"));
    ImGui::End();
    return;
  }
  const IntensitySlice& s = slice.slice;
  const SliceChannel shown = state.view.sliceChannel;
  // The plot: the value against the position along the line, 0 to 255 bottom to top.
  const float plotWidth = std::max(80.0f, ImGui::GetContentRegionAvail().x);
  const float plotHeight =
      std::max(60.0f, std::min(plotWidth * 0.5f,
                               ImGui::GetContentRegionAvail().y - 6 * ImGui::GetTextLineHeightWithSpacing()));
  const ImVec2 corner = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(plotWidth, plotHeight));
  mark("slice.plot");
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(corner, ImVec2(corner.x + plotWidth, corner.y + plotHeight), IM_COL32(24, 24, 28, 255));
  const auto xOf = [&](double t) { return corner.x + float(t) * plotWidth; };
  const auto yOf = [&](double value) { return corner.y + plotHeight - float(value / 255.0) * plotHeight; };
  for (int step = 0; step <= 256; step += 64)  // as the command's plot (core/slice_plot.cpp)
    draw->AddLine(ImVec2(corner.x, yOf(std::min(step, 255))),
                  ImVec2(corner.x + plotWidth, yOf(std::min(step, 255))), IM_COL32(255, 255, 255, 40));
  for (const SliceCrossing& c : s.crossings)
    draw->AddLine(ImVec2(xOf(c.t), corner.y), ImVec2(xOf(c.t), corner.y + plotHeight),
                  c.silhouette ? IM_COL32(120, 120, 120, 90) : colourOf(kSliceEdgeColour, 170));
  const auto curve = [&](const SliceCurve& values, const Rgb8& colour, float thickness) {
    std::vector<ImVec2> run;
    const auto flush = [&] {
      if (run.size() > 1) draw->AddPolyline(run.data(), int(run.size()), colourOf(colour), 0, thickness);
      run.clear();
    };
    for (std::size_t k = 0; k < s.samples.size() && k < values.values.size(); ++k) {
      if (!values.onEgg[k]) {
        flush();
        continue;
      }
      run.push_back(ImVec2(xOf(s.samples[k].t), yOf(channelValueOfSteps(values.values[k], shown))));
    }
    flush();
  };
  curve(s.reference, kSliceReferenceColour, 2.5f * uiScale_);
  curve(s.right, kSliceRightColour, 1.5f * uiScale_);
  curve(s.left, kSliceLeftColour, 1.5f * uiScale_);
  for (const SliceCrossing& c : s.crossings)
    if (!c.silhouette)
      draw->AddCircleFilled(ImVec2(xOf(c.t), yOf(channelValue(c.colour, shown))), 2.5f * uiScale_,
                            colourOf(kSliceEdgeColour));
  if (hovered && s.samples.size() > 1) {
    // The values under the pointer.
    const double t = std::clamp((ImGui::GetIO().MousePos.x - corner.x) / plotWidth, 0.0f, 1.0f);
    const std::size_t k = static_cast<std::size_t>(std::lround(t * double(s.samples.size() - 1)));
    draw->AddLine(ImVec2(xOf(s.samples[k].t), corner.y), ImVec2(xOf(s.samples[k].t), corner.y + plotHeight),
                  IM_COL32(255, 255, 255, 120));
    // The framebuffer's pixel, as the probe counts them: the sample's in its view, moved by the view.
    const PixelRect& view = slice.view;
    ImGui::SetTooltip(
        tr("pixel (%d, %d): left %.1f, right %.1f, reference %.1f"), view.x + s.samples[k].pixel.x,
        view.y + s.samples[k].pixel.y, channelValueOfSteps(s.left.values[k], shown),
        channelValueOfSteps(s.right.values[k], shown), channelValueOfSteps(s.reference.values[k], shown));
  }
  const auto line = [](const Rgb8& colour, const char* format, auto... values) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(colourOf(colour)));
    ImGui::TextWrapped(format, values...);
    ImGui::PopStyleColor();
  };
  line(kSliceLeftColour, tr("left: %s, N = %d"), tr(lookName(s.left.look)), s.left.look.subdivisions);
  line(kSliceRightColour, tr("right: %s, N = %d"), tr(lookName(s.right.look)), s.right.look.subdivisions);
  line(kSliceReferenceColour, "%s", tr("reference: Phong, N = 1024"));
  int edges = 0;
  for (const SliceCrossing& c : s.crossings) edges += !c.silhouette;
  line(kSliceEdgeColour, tr("| %d edges of the mesh crossed; between two, Gouraud is a straight line"),
       edges);
  if (!slice.drawnLine) ImGui::TextDisabled("%s", tr("Shift+drag on the egg draws another line"));
  ImGui::End();
}

}  // namespace eggshade
