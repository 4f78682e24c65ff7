// The Probe window's plots of the specular lobe at the probed point (core/lobe): a polar plot of
// both models' factor against the view's direction in the plane of N and L, the camera's
// direction and its values marked, the corners Gouraud lit; and the diffuse cosine beside it.
// Above them, the chooser of the light they are drawn for.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "app/panel/panel_widgets.hpp"
#include "app/panel/viewer_panel.hpp"
#include "app/state/messages.hpp"

namespace eggshade {

using namespace panel;

namespace {

constexpr double kRadians = std::numbers::pi / 180;
const ImU32 kPhongColour = IM_COL32(255, 160, 60, 255);
const ImU32 kBlinnColour = IM_COL32(90, 200, 255, 255);
const ImU32 kDiffuseColour = IM_COL32(200, 200, 200, 255);
const ImU32 kViewColour = IM_COL32(90, 255, 90, 255);
const ImU32 kAxisColour = IM_COL32(255, 255, 255, 110);
const ImU32 kCornerColour = IM_COL32(255, 80, 255, 255);

// A point of a polar plot whose origin is `o` and whose up is N: `degrees` from N (positive on
// the mirror direction's side, as the lobe's angles are), `radius` in pixels.
ImVec2 polar(const ImVec2& o, double degrees, double radius) {
  const double a = degrees * kRadians;
  return ImVec2(o.x + float(radius * std::sin(a)), o.y - float(radius * std::cos(a)));
}

// The lobe's curve of `values`, one per lobe angle.
void curve(ImDrawList* draw, const ImVec2& o, const SpecularLobe& lobe, const std::vector<double>& values,
           float radius, ImU32 colour, float thickness) {
  std::vector<ImVec2> points;
  points.push_back(o);
  for (std::size_t k = 0; k < lobe.angles.size(); ++k)
    points.push_back(polar(o, lobe.angles[k], radius * values[k]));
  points.push_back(o);
  draw->AddPolyline(points.data(), int(points.size()), colour, 0, thickness);
}

// A radio button's width, for sameLineIfFits.
float radioWidth(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
         ImGui::CalcTextSize(label, nullptr, true).x;
}

}  // namespace

// Which light the lobe is of: "auto" (the selected light when it lights the point, else the
// brightest highlight; the light it took in brackets) or one of the lights the point has, by
// number as the Lights section names them. Marked for the window tests' layout log:
// probe.lobe.auto, probe.lobe.light.K.
void ViewerPanel::lobeLightChooser(ViewerState& state, const ProbeDisplay& probe) {
  int& chosen = state.view.lobeLight;
  ImGui::TextUnformatted(tr("of light:"));
  std::string label = tr("auto");
  if (chosen < 0) label += " (" + std::to_string(probe.lobe->light + 1) + ")";
  label += "###lobe.auto";  // one id whatever the brackets say
  sameLineIfFits(radioWidth(label.c_str()));
  if (ImGui::RadioButton(label.c_str(), chosen < 0)) chosen = -1;
  mark("probe.lobe.auto");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", tr("the selected light when it lights the point, else the brightest highlight"));
  bool present = false;
  for (const LightContribution& c : probe.result.lighting.lights) {
    label = std::to_string(c.index + 1) + "##lobe";
    sameLineIfFits(radioWidth(label.c_str()));
    if (ImGui::RadioButton(label.c_str(), chosen == c.index)) chosen = c.index;
    mark("probe.lobe.light." + std::to_string(c.index + 1));
    present = present || chosen == c.index;
  }
  // A chosen light that is off (or left out by solo) stays chosen, and is plotted again when it
  // comes back; meanwhile the plot is auto's, and says so.
  if (chosen >= 0 && !present)
    ImGui::TextColored(kNoticeColour, tr("light %d is off: the lobe shown is auto's"), chosen + 1);
  else if (probe.lobe->incidence >= 90)
    ImGui::TextColored(kNoticeColour, tr("light %d is behind the surface here: no lobe"),
                       probe.lobe->light + 1);
}

void ViewerPanel::lobePlots(ViewerState& state, const ProbeDisplay& probe) {
  const SpecularLobe& lobe = *probe.lobe;
  const SpecularModel model = probe.specular;
  ImGui::Separator();
  ImGui::TextWrapped("%s", tr("specular lobe in the plane of N and L"));
  lobeLightChooser(state, probe);
  const float width = ImGui::GetContentRegionAvail().x;
  const float side = std::max(60.0f, std::min(width * 0.62f, 240 * uiScale_));
  const float radius = side * 0.46f;
  const ImVec2 corner = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(width, side * 0.6f));
  mark("probe.lobe");  // where the plots are, for the window tests' layout log
  ImDrawList* draw = ImGui::GetWindowDrawList();
  // The specular plot: N up, the surface along its bottom edge, L to the left and R to the right.
  const ImVec2 o(corner.x + side / 2, corner.y + side * 0.56f);
  draw->AddLine(ImVec2(corner.x, o.y), ImVec2(corner.x + side, o.y), kAxisColour);
  draw->AddLine(o, polar(o, 0, radius), kAxisColour, 1.5f);
  draw->AddLine(o, polar(o, -lobe.incidence, radius), IM_COL32(255, 255, 120, 200), 1.5f);
  draw->AddLine(o, polar(o, lobe.incidence, radius), IM_COL32(255, 120, 255, 160));
  curve(draw, o, lobe, lobe.phong, radius, kPhongColour, model == SpecularModel::Phong ? 2.5f : 1.2f);
  curve(draw, o, lobe, lobe.blinn, radius, kBlinnColour, model == SpecularModel::Blinn ? 2.5f : 1.2f);
  // The camera's direction and its value on each curve.
  const double view = lobe.viewAngle;
  draw->AddLine(o, polar(o, view, radius * 1.05), kViewColour, 1.5f);
  draw->AddCircleFilled(polar(o, view, radius * lobe.phongAtView), 3.5f * uiScale_, kPhongColour);
  draw->AddCircleFilled(polar(o, view, radius * lobe.blinnAtView), 3.5f * uiScale_, kBlinnColour);
  // What Gouraud sampled: each corner's factor at its view's angle from its own mirror direction.
  for (const LobeCorner& c : lobe.corners) {
    const double value = model == SpecularModel::Blinn ? c.blinn : c.phong;
    draw->AddCircle(polar(o, lobe.incidence + c.fromMirror, radius * value), 4.0f * uiScale_, kCornerColour,
                    0, 2);
  }
  // The diffuse cosine lobe beside it, smaller, about N.
  const float small = radius * 0.45f;
  const ImVec2 d(corner.x + side + (width - side) / 2, o.y);
  if (width - side > 2 * small) {
    std::vector<ImVec2> points;
    for (double a = -90; a <= 90; a += 3) points.push_back(polar(d, a, small * std::cos(a * kRadians)));
    draw->AddPolyline(points.data(), int(points.size()), kDiffuseColour, 0, 1.5f);
    draw->AddLine(d, polar(d, -lobe.incidence, small * 1.1), IM_COL32(255, 255, 120, 200), 1.5f);
    draw->AddLine(ImVec2(d.x - small, d.y), ImVec2(d.x + small, d.y), kAxisColour);
  }
  // Wrapped, each line its colour: at a large UI scale the window is narrower than the words.
  const auto line = [](ImU32 colour, const char* format, auto... values) {
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    ImGui::TextWrapped(format, values...);
    ImGui::PopStyleColor();
  };
  line(kPhongColour, "%s %.3f", "Phong R.V", lobe.phongAtView);  // formulas, in every language
  line(kBlinnColour, "%s %.3f", "Blinn N.H", lobe.blinnAtView);
  line(kViewColour, tr("V %+.1f deg from the mirror direction"), lobe.viewAngle - lobe.incidence);
  line(kCornerColour, "%s", tr("o: the triangle's corners, as Gouraud lit them"));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s",
                      tr("Gouraud interpolates what its corners got: a highlight between them is lost"));
}

}  // namespace eggshade
