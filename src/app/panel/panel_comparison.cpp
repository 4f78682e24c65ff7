// The panel's Comparison section (layouts, the sides, the difference view's gain and numbers,
// error against N) and its Lessons section.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>

#include "app/panel/panel_widgets.hpp"
#include "app/panel/viewer_panel.hpp"
#include "app/state/controls.hpp"
#include "app/state/lessons.hpp"
#include "app/state/messages.hpp"
#include "core/name_table.hpp"

namespace eggshade {

using namespace panel;

namespace {

// A comparison side: its shading, and below it its specular model (the scene's, or its own: lesson
// 6 compares Blinn's highlight with Phong's on two Phong-shaded eggs).
void sideCombo(const char* label, ComparisonSide& side) {
  const char* preview = "";
  for (const SideShadingName& n : kSideShadingNames)
    if (n.side == side.shading) preview = tr(n.label);
  if (ImGui::BeginCombo(trId(label).c_str(), preview)) {
    for (const SideShadingName& n : kSideShadingNames)
      if (ImGui::Selectable(tr(n.label), n.side == side.shading)) side.shading = n.side;
    ImGui::EndCombo();
  }
  const std::string specularLabel = std::string(label) + " specular";
  if (ImGui::BeginCombo(trId(specularLabel.c_str()).c_str(),
                        side.specular
                            ? tr(rowOf(kSpecularModelNames, *side.specular, &SpecularModelName::model).label)
                            : tr("the scene's"))) {
    if (ImGui::Selectable(tr("the scene's"), !side.specular)) side.specular.reset();
    for (const SpecularModelName& m : kSpecularModelNames)
      if (ImGui::Selectable(tr(m.label), side.specular == m.model)) side.specular = m.model;
    ImGui::EndCombo();
  }
}

// A layout's radio button: C and D show the controls table's keys (app/state/controls.hpp).
std::string layoutLabel(const LayoutName& n) {
  if (n.layout == Layout::Side) return withShortcut("side by side", Action::SideBySide);
  if (n.layout == Layout::Difference) return withShortcut("difference", Action::Difference);
  return tr(n.label);
}

// A curve of the plot: a shading's error against N, in its colour, named in the legend.
struct ErrorCurveLine {
  const char* name;
  ImU32 colour;
  DifferenceStats ErrorCurvePoint::*stats;
};
constexpr ErrorCurveLine kErrorCurveLines[] = {
    {"Gouraud", IM_COL32(255, 160, 60, 255), &ErrorCurvePoint::gouraud},
    {"Phong", IM_COL32(90, 200, 255, 255), &ErrorCurvePoint::phong},
    {"Analytic", IM_COL32(130, 230, 110, 255), &ErrorCurvePoint::analytic},
};

// The three curves against N on a logarithmic axis, with labelled axes in their units, the
// scene's own N marked, and a hover readout.
void errorPlot(const std::vector<ErrorCurvePoint>& points, float scale, int currentSubdivisions) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float font = ImGui::GetFontSize();
  const float width = std::max(120.0f, ImGui::GetContentRegionAvail().x), height = 150 * scale + 2 * font;
  ImGui::InvisibleButton("error plot", ImVec2(width, height));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImU32 axisColour = IM_COL32(180, 180, 180, 255);
  const float left = origin.x + 34 * scale, right = origin.x + width - 6 * scale;
  const float top = origin.y + font + 6 * scale, bottom = origin.y + height - 2 * font - 6 * scale;
  // The y axis's name and unit above the plot (nothing of it sits on the curves).
  draw->AddText(ImVec2(origin.x, origin.y), axisColour, tr("mean error (8-bit steps)"));
  draw->AddRectFilled(ImVec2(left, top), ImVec2(right, bottom), IM_COL32(25, 25, 30, 255));
  double peak = 1;
  for (const auto& p : points)
    for (const ErrorCurveLine& line : kErrorCurveLines) peak = std::max(peak, (p.*line.stats).mean);
  const int first = kErrorCurveFirst, last = kErrorCurveLast;
  const double lo = std::log2(double(first)), hi = std::log2(double(last));
  auto x = [&](double n) { return float(left + (right - left) * (std::log2(n) - lo) / (hi - lo)); };
  auto y = [&](double v) { return float(bottom - (bottom - top) * v / peak); };
  for (int n : {4, 16, 64, 256}) {
    char text[8];
    std::snprintf(text, sizeof text, "%d", n);
    draw->AddLine(ImVec2(x(n), top), ImVec2(x(n), bottom), IM_COL32(60, 60, 70, 255));
    // Each number under its line, kept inside the plot's width (the last one is not cut).
    const float w = ImGui::CalcTextSize(text).x;
    draw->AddText(ImVec2(std::clamp(x(n) - w / 2, origin.x, right - w), bottom + 2 * scale), axisColour,
                  text);
  }
  const char* xName = tr("subdivisions N (log scale)");
  draw->AddText(ImVec2((left + right - ImGui::CalcTextSize(xName).x) / 2, bottom + 2 * scale + font),
                axisColour, xName);
  char axis[16];
  std::snprintf(axis, sizeof axis, "%.0f", peak);
  draw->AddText(ImVec2(origin.x, top), axisColour, axis);
  draw->AddText(ImVec2(origin.x, bottom - font), axisColour, "0");
  // The scene's own N, where it lies on the axis.
  const double current = std::clamp(double(currentSubdivisions), double(first), double(last));
  draw->AddLine(ImVec2(x(current), top), ImVec2(x(current), bottom), IM_COL32(240, 240, 240, 200),
                1.5f * scale);
  char now[24];
  std::snprintf(now, sizeof now, "N = %d", currentSubdivisions);
  const float nowWidth = ImGui::CalcTextSize(now).x;
  draw->AddText(ImVec2(std::clamp(x(current) + 3 * scale, left, right - nowWidth), bottom - font - 2 * scale),
                IM_COL32(240, 240, 240, 255), now);
  const auto at = [&](const ErrorCurvePoint& p, const ErrorCurveLine& line) {
    return ImVec2(x(p.subdivisions), y((p.*line.stats).mean));
  };
  for (const ErrorCurveLine& line : kErrorCurveLines) {
    for (std::size_t k = 1; k < points.size(); ++k)
      draw->AddLine(at(points[k - 1], line), at(points[k], line), line.colour, 2 * scale);
    for (const auto& p : points) draw->AddCircleFilled(at(p, line), 2.5f * scale, line.colour);
  }
  // The legend in the plot's top right corner, the last curve's name rightmost.
  const float gap = 8 * scale;
  float legend = right;
  for (auto line = std::rbegin(kErrorCurveLines); line != std::rend(kErrorCurveLines); ++line) {
    const char* name = tr(line->name);
    legend -= ImGui::CalcTextSize(name).x + gap;
    draw->AddText(ImVec2(legend, top + 2 * scale), line->colour, name);
  }
  if (ImGui::IsItemHovered() && !points.empty()) {
    const float mx = ImGui::GetIO().MousePos.x;
    const auto nearest = std::min_element(points.begin(), points.end(), [&](const auto& a, const auto& b) {
      return std::abs(x(a.subdivisions) - mx) < std::abs(x(b.subdivisions) - mx);
    });
    std::string readout = "N = " + std::to_string(nearest->subdivisions);
    for (const ErrorCurveLine& line : kErrorCurveLines) {
      const DifferenceStats& d = (*nearest).*line.stats;
      char text[160];
      std::snprintf(text, sizeof text, tr("%s: mean %.2f, max %s, %.1f %% over 16"), tr(line.name), d.mean,
                    trCount(d.max, "%d step", "%d steps").c_str(), 100 * d.shareOver16);
      readout += std::string("\n") + text;
    }
    ImGui::SetTooltip("%s", readout.c_str());
  }
}

}  // namespace

void ViewerPanel::comparisonSection(ViewerState& state, const PanelStats& stats) {
  ViewOptions& v = state.view;
  int layout = static_cast<int>(v.comparison.layout);
  for (const LayoutName& n : kLayoutNames) {
    // Two a row where they fit (a large UI scale in a narrow panel: one a row).
    if (n.layout == Layout::Side || n.layout == Layout::Difference)
      sameLineIfFits(ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
                     ImGui::CalcTextSize(layoutLabel(n).c_str()).x);
    ImGui::RadioButton(layoutLabel(n).c_str(), &layout, int(n.layout));
    mark(std::string("layout.") + n.label);
  }
  v.comparison.layout = static_cast<Layout>(layout);
  helpText(formatted(
      tr("Two eggs with the same camera and lights (%s), one egg split by a divider you can drag "
         "(wipe), or |left - right| per pixel as a heat map (%s). Reference: Phong on a mesh of "
         "N = %d, fine enough to be the ground truth: with it on one side the difference is the "
         "other side's error."),
      keysOf(Action::SideBySide).c_str(), keysOf(Action::Difference).c_str(), kReferenceSubdivisions));
  ImGui::BeginDisabled(!state.comparing());
  sideCombo("left", v.comparison.left);
  sideCombo("right", v.comparison.right);
  ImGui::EndDisabled();
  if (v.comparison.layout == Layout::Wipe) {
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
  if (v.comparison.layout == Layout::Difference) {
    // The gains as a list (a slider's handle would cover its own "x4"); --diff-gain may have set
    // one between the powers of two, shown as it is.
    char preview[16];  // "x" and any int
    std::snprintf(preview, sizeof preview, "x%d", v.comparison.diffGain);
    if (ImGui::BeginCombo(trId("gain").c_str(), preview)) {
      for (int gain = kMinDiffGain; gain <= kMaxDiffGain; gain *= 2) {
        char text[16];
        std::snprintf(text, sizeof text, "x%d", gain);
        if (ImGui::Selectable(text, gain == v.comparison.diffGain)) v.comparison.diffGain = gain;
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
    if (!errorCurve_.running()) {
      errorCurve_.start(state.scene, state.view.comparison.terms, state.view.solo);
      scrollToErrorPlot_ = true;  // what the button starts is shown, not left below the fold
    }
  mark("error.button");  // the window tests' layout log: error.button, error.progress, error.plot
  helpText(formatted(tr("For this scene: the mean difference of Gouraud, of Phong and of Analytic from the "
                        "reference (Phong at N = %d), in 8-bit steps, for N = %d to %d. Phong converges much "
                        "faster; what is left of Analytic's error is the flat facets'. Measured in the "
                        "background, one image between frames."),
                     kReferenceSubdivisions, kErrorCurveFirst, kErrorCurveLast));
  if (errorCurve_.running()) {
    ImGui::ProgressBar(float(errorCurve_.progress()), ImVec2(-1, 0));
    mark("error.progress");
  }
  if (!errorCurve_.points().empty()) {
    if (!errorCurve_.measured(state.scene, state.view.comparison.terms, state.view.solo))
      ImGui::TextColored(kNoticeColour, "%s", tr("measured for the scene as it was: press the button again"));
    errorPlot(errorCurve_.points(), uiScale_, state.scene.subdivisions);
    mark("error.plot");
  }
  // The panel scrolls so that the progress, then the finished plot, show whole at its bottom.
  if (scrollToErrorPlot_) {
    ImGui::SetScrollHereY(1.0f);
    scrollToErrorPlot_ = errorCurve_.running();
  }
}

void ViewerPanel::lessonsSection(ViewerState& state) {
  const Language language = state.view.language;
  markNext("language", ImGui::CalcItemWidth());
  languageCombo(state.view.language);
  const int active = state.lesson();
  if (active < 0) {
    ImGui::TextWrapped(
        "%s",
        trCount(lessonCount(), "%d short lesson, setting up the egg and the view for one idea of the lab.",
                "%d short lessons, each setting up the egg and the view for one idea of the lab.")
            .c_str());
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
  // The step PgDn and PgUp go through (presentation mode's caption: docs/viewer.md).
  const std::vector<LessonStep>& steps = lessonSteps(active);
  const LessonStep& step = steps[static_cast<std::size_t>(state.step())];
  char stepLine[128];
  std::snprintf(stepLine, sizeof stepLine, tr("Step %d of %d (%s, %s):"), state.step() + 1,
                static_cast<int>(steps.size()), keyText(controlOf(Action::PreviousStep).keys[0]).c_str(),
                keyText(controlOf(Action::NextStep).keys[0]).c_str());
  ImGui::TextDisabled("%s", stepLine);
  ImGui::TextWrapped("%s: %s", step.title.in(language), step.text.in(language));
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
