// The panel's Comparison section (layouts, the sides, the difference view's gain and numbers,
// error against N) and its Lessons section.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>

#include "app/controls.hpp"
#include "app/lessons.hpp"
#include "app/messages.hpp"
#include "app/panel_widgets.hpp"
#include "app/viewer_panel.hpp"

namespace eggshade {

using namespace panel;

namespace {

bool sideCombo(const char* label, SideShading& side) {
  bool changed = false;
  const char* preview = "";
  for (const SideShadingName& n : kSideShadingNames)
    if (n.side == side) preview = tr(n.label);
  if (ImGui::BeginCombo(trId(label).c_str(), preview)) {
    for (const SideShadingName& n : kSideShadingNames)
      if (ImGui::Selectable(tr(n.label), n.side == side)) {
        changed = n.side != side;
        side = n.side;
      }
    ImGui::EndCombo();
  }
  return changed;
}

// A layout's radio button: C and D show the controls table's keys (app/controls.hpp).
std::string layoutLabel(const LayoutName& n) {
  if (n.layout == Layout::Side) return withShortcut("side by side", Action::SideBySide);
  if (n.layout == Layout::Difference) return withShortcut("difference", Action::Difference);
  return tr(n.label);
}

// The two curves against N on a logarithmic axis, with a hover readout.
void errorPlot(const std::vector<ErrorCurve::Point>& points, float scale) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = std::max(120.0f, ImGui::GetContentRegionAvail().x), height = 130 * scale;
  ImGui::InvisibleButton("error plot", ImVec2(width, height));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float left = origin.x + 34 * scale, right = origin.x + width - 6 * scale;
  const float top = origin.y + 6 * scale, bottom = origin.y + height - 18 * scale;
  draw->AddRectFilled(ImVec2(left, top), ImVec2(right, bottom), IM_COL32(25, 25, 30, 255));
  double peak = 1;
  for (const auto& p : points) peak = std::max({peak, p.gouraud.mean, p.phong.mean});
  const double lo = std::log2(double(ErrorCurve::kSubdivisions[0]));
  const double hi = std::log2(double(ErrorCurve::kSubdivisions[std::size(ErrorCurve::kSubdivisions) - 1]));
  auto x = [&](int n) { return float(left + (right - left) * (std::log2(double(n)) - lo) / (hi - lo)); };
  auto y = [&](double v) { return float(bottom - (bottom - top) * v / peak); };
  for (int n : {4, 16, 64, 256}) {
    char text[8];
    std::snprintf(text, sizeof text, "%d", n);
    draw->AddLine(ImVec2(x(n), top), ImVec2(x(n), bottom), IM_COL32(60, 60, 70, 255));
    draw->AddText(ImVec2(x(n) - ImGui::CalcTextSize(text).x / 2, bottom + 2 * scale),
                  IM_COL32(180, 180, 180, 255), text);
  }
  char axis[16];
  std::snprintf(axis, sizeof axis, "%.0f", peak);
  draw->AddText(ImVec2(origin.x, top), IM_COL32(180, 180, 180, 255), axis);
  draw->AddText(ImVec2(origin.x, bottom - ImGui::GetFontSize()), IM_COL32(180, 180, 180, 255), "0");
  const ImU32 gouraudColour = IM_COL32(255, 160, 60, 255), phongColour = IM_COL32(90, 200, 255, 255);
  for (std::size_t k = 1; k < points.size(); ++k) {
    draw->AddLine(ImVec2(x(points[k - 1].subdivisions), y(points[k - 1].gouraud.mean)),
                  ImVec2(x(points[k].subdivisions), y(points[k].gouraud.mean)), gouraudColour, 2 * scale);
    draw->AddLine(ImVec2(x(points[k - 1].subdivisions), y(points[k - 1].phong.mean)),
                  ImVec2(x(points[k].subdivisions), y(points[k].phong.mean)), phongColour, 2 * scale);
  }
  for (const auto& p : points) {
    draw->AddCircleFilled(ImVec2(x(p.subdivisions), y(p.gouraud.mean)), 2.5f * scale, gouraudColour);
    draw->AddCircleFilled(ImVec2(x(p.subdivisions), y(p.phong.mean)), 2.5f * scale, phongColour);
  }
  draw->AddText(ImVec2(right - 120 * scale, top + 2 * scale), gouraudColour, tr("Gouraud"));
  draw->AddText(ImVec2(right - 60 * scale, top + 2 * scale), phongColour, tr("Phong"));
  if (ImGui::IsItemHovered() && !points.empty()) {
    const float mx = ImGui::GetIO().MousePos.x;
    const auto nearest = std::min_element(points.begin(), points.end(), [&](const auto& a, const auto& b) {
      return std::abs(x(a.subdivisions) - mx) < std::abs(x(b.subdivisions) - mx);
    });
    const auto line = [](const char* name, const DifferenceStats& d) {
      char text[160];
      std::snprintf(text, sizeof text, tr("%s: mean %.2f, max %s, %.1f %% over 16"), name, d.mean,
                    trCount(d.max, "%d step", "%d steps").c_str(), 100 * d.shareOver16);
      return std::string(text);
    };
    ImGui::SetTooltip("N = %d\n%s\n%s", nearest->subdivisions, line(tr("Gouraud"), nearest->gouraud).c_str(),
                      line(tr("Phong"), nearest->phong).c_str());
  }
}

}  // namespace

void ViewerPanel::comparisonSection(ViewerState& state, const PanelStats& stats) {
  if (!ImGui::CollapsingHeader(trId("Comparison").c_str(),
                               state.comparing() ? ImGuiTreeNodeFlags_DefaultOpen : 0))
    return;
  ViewOptions& v = state.view;
  int layout = static_cast<int>(v.layout);
  for (const LayoutName& n : kLayoutNames) {
    // Two a row where they fit (a large UI scale in a narrow panel: one a row).
    if (n.layout == Layout::Side || n.layout == Layout::Difference)
      sameLineIfFits(ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
                     ImGui::CalcTextSize(layoutLabel(n).c_str()).x);
    ImGui::RadioButton(layoutLabel(n).c_str(), &layout, int(n.layout));
    mark(std::string("layout.") + n.label);
  }
  v.layout = static_cast<Layout>(layout);
  help(
      "Two eggs with the same camera and lights (C), one egg split by a divider you can drag "
      "(wipe), or |left - right| per pixel as a heat map (D). Reference: Phong on a mesh of "
      "N = 1024, fine enough to be the ground truth: with it on one side the difference is the "
      "other side's error.");
  ImGui::BeginDisabled(!state.comparing());
  sideCombo("left", v.left);
  sideCombo("right", v.right);
  ImGui::EndDisabled();
  if (v.layout == Layout::Wipe) {
    // The percentage beside the slider, not on it: the handle would cover it.
    float split = static_cast<float>(v.split * 100);
    char percent[16];
    std::snprintf(percent, sizeof percent, "%.0f %%", split);
    const float spacing = ImGui::GetStyle().ItemInnerSpacing.x;
    const float box = ImGui::CalcTextSize("100 %").x;
    ImGui::SetNextItemWidth(std::max(1.0f, ImGui::CalcItemWidth() - box - spacing));
    if (ImGui::SliderFloat("##divider", &split, float(controls::kSplitMin * 100),
                           float(controls::kSplitMax * 100), "",
                           ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_NoInput))
      v.split = split / 100.0;
    mark("divider");
    ImGui::SameLine(0, spacing);
    ImGui::TextUnformatted(percent);
    ImGui::SameLine(0, spacing);
    ImGui::TextUnformatted(tr("divider"));
  }
  if (v.layout == Layout::Difference) {
    // The gains as a list (a slider's handle would cover its own "x4"); --diff-gain may have set
    // one between the powers of two, shown as it is.
    char preview[16];  // "x" and any int
    std::snprintf(preview, sizeof preview, "x%d", v.diffGain);
    if (ImGui::BeginCombo(trId("gain").c_str(), preview)) {
      for (int gain = kMinDiffGain; gain <= kMaxDiffGain; gain *= 2) {
        char text[16];
        std::snprintf(text, sizeof text, "x%d", gain);
        if (ImGui::Selectable(text, gain == v.diffGain)) v.diffGain = gain;
      }
      ImGui::EndCombo();
    }
    mark("gain");
    if (stats.difference) {
      const DifferenceStats& d = *stats.difference;
      ImGui::TextWrapped(tr("mean %.2f, max %s (8-bit)"), d.mean,
                         trCount(d.max, "%d step", "%d steps").c_str());
      ImGui::TextWrapped(tr("over 4: %.1f %%, over 16: %.1f %% of %zu egg pixels"), 100 * d.shareOver4,
                         100 * d.shareOver16, d.eggPixels);
    }
  }
  errorCurveSection(state);
}

void ViewerPanel::errorCurveSection(ViewerState& state) {
  ImGui::Separator();
  if (ImGui::Button(errorCurve_.running() ? tr("measuring error against N...") : tr("error against N")))
    if (!errorCurve_.running()) errorCurve_.start(state.scene, state.view.terms, state.view.solo);
  help(
      "For this scene: the mean difference of Gouraud and of Phong from the reference (Phong at "
      "N = 1024), in 8-bit steps, for N = 4 to 256. Phong converges much faster. Measured in the "
      "background, one image between frames.");
  if (errorCurve_.running()) ImGui::ProgressBar(float(errorCurve_.progress()), ImVec2(-1, 0));
  if (errorCurve_.points().empty()) return;
  if (!errorCurve_.measured(state.scene, state.view.terms, state.view.solo))
    ImGui::TextColored(kNoticeColour, "%s", tr("measured for the scene as it was: press the button again"));
  errorPlot(errorCurve_.points(), uiScale_);
}

void ViewerPanel::lessonsSection(ViewerState& state) {
  const Language language = state.view.language;
  if (!ImGui::CollapsingHeader(trId("Lessons").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
  languageCombo(state.view.language);
  const int active = state.lesson();
  if (active < 0) {
    ImGui::TextWrapped(
        "%s", tr("Six short lessons, each setting up the egg and the view for one idea of the lab."));
    for (int k = 0; k < lessonCount(); ++k) {
      ImGui::PushID(k);
      char text[128];
      std::snprintf(text, sizeof text, "%d. %s", k + 1, lesson(k).title.in(language));
      if (ImGui::Selectable(text)) state.startLesson(k);
      mark("lesson." + std::to_string(k + 1));
      ImGui::PopID();
    }
    return;
  }
  const Lesson& l = lesson(active);
  char heading[128];
  std::snprintf(heading, sizeof heading, tr("Lesson %d of %d"), active + 1, lessonCount());
  ImGui::TextDisabled("%s", heading);
  ImGui::PushStyleColor(ImGuiCol_Text, kOkColour);
  ImGui::TextWrapped("%s", l.title.in(language));
  ImGui::PopStyleColor();
  ImGui::TextWrapped("%s", l.body.in(language));
  if (l.exampleScene) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped(tr("Starts from the example scene %s (Scene, Examples)."), l.exampleScene);
    ImGui::PopStyleColor();
  }
  ImGui::PushStyleColor(ImGuiCol_Text, kNoticeColour);
  ImGui::TextWrapped("%s %s", tr("Try:"), l.tryThis.in(language));
  ImGui::PopStyleColor();
  ImGui::BeginDisabled(active == 0);
  if (ImGui::Button(tr("previous"))) state.startLesson(active - 1);
  ImGui::EndDisabled();
  sameLineIfFits(buttonWidth(tr("next")));
  ImGui::BeginDisabled(active + 1 >= lessonCount());
  if (ImGui::Button(tr("next"))) state.startLesson(active + 1);
  ImGui::EndDisabled();
  if (ImGui::Button(tr("leave the lesson (the scene before it comes back)"))) state.leaveLesson();
}

}  // namespace eggshade
