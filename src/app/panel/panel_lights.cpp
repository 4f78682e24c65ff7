// The panel's Lights section: each light's colours, position and attenuation, with the
// attenuation curve against distance.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <glm/geometric.hpp>
#include <vector>

#include "app/panel/panel_widgets.hpp"
#include "app/panel/viewer_panel.hpp"
#include "app/state/file_actions.hpp"
#include "app/state/light_rigs.hpp"
#include "app/state/messages.hpp"
#include "app/state/typed_values.hpp"
#include "core/camera.hpp"
#include "core/egg.hpp"

namespace eggshade {
namespace {

using namespace panel;

// Enough of the egg for its nearest and farthest points from a light, made once.
const std::vector<glm::dvec3>& eggSamples() {
  static const std::vector<glm::dvec3> points = eggSurfaceSamples(48);
  return points;
}

// The attenuation curve 1/(kc + kl·d + kq·d²) of a light against distance, with vertical marks at
// the egg's nearest (green) and farthest (orange) points from it.
void attenuationPlot(const Light& light) {
  const glm::dvec3 at = lightPosition(light);
  double nearest = 1e300, farthest = 0;
  for (const glm::dvec3& p : eggSamples()) {
    const double d = glm::length(p - at);
    nearest = std::min(nearest, d);
    farthest = std::max(farthest, d);
  }
  constexpr int kSamples = 96;
  const double range = std::max(1.0, 1.25 * farthest);
  float values[kSamples];
  float top = 0;
  for (int k = 0; k < kSamples; ++k) {
    values[k] = static_cast<float>(light.attenuation.factor(range * k / (kSamples - 1)));
    top = std::max(top, values[k]);
  }
  // The title above the plot, not over it: the curve starts at its top left.
  ImGui::TextDisabled(tr("attenuation factor (0 to %.2f) against distance"), top);
  ImGui::PlotLines("##attenuation", values, kSamples, 0, nullptr, 0.0f, top * 1.05f,
                   ImVec2(0, ImGui::GetFontSize() * 4.5f));
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  const ImVec2 pad = ImGui::GetStyle().FramePadding;
  const auto xOf = [&](double d) { return float(lo.x + pad.x + (hi.x - lo.x - 2 * pad.x) * d / range); };
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddLine(ImVec2(xOf(nearest), lo.y + pad.y), ImVec2(xOf(nearest), hi.y - pad.y),
                IM_COL32(90, 230, 90, 255), 2);
  draw->AddLine(ImVec2(xOf(farthest), lo.y + pad.y), ImVec2(xOf(farthest), hi.y - pad.y),
                IM_COL32(255, 160, 50, 255), 2);
  // The light's own distance from the egg's centre: the value the sliders set, marked.
  const double centre = std::min(light.distance, range);
  draw->AddLine(ImVec2(xOf(centre), lo.y + pad.y), ImVec2(xOf(centre), hi.y - pad.y),
                IM_COL32(240, 240, 240, 200), 1);
  // The distance axis under the plot, in scene units, its ends inside the frame.
  char end[32];
  std::snprintf(end, sizeof end, "d = %.1f", range);
  const ImU32 axisColour = ImGui::GetColorU32(ImGuiCol_TextDisabled);
  draw->AddText(ImVec2(lo.x, hi.y + 1), axisColour, "0");
  draw->AddText(ImVec2(hi.x - ImGui::CalcTextSize(end).x, hi.y + 1), axisColour, end);
  const char* unit = tr("distance (scene units)");
  draw->AddText(ImVec2((lo.x + hi.x - ImGui::CalcTextSize(unit).x) / 2, hi.y + 1), axisColour, unit);
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", tr("1 / (constant + linear d + quadratic d^2) against the distance d.\n"
                               "Green: the egg's nearest point from this light; orange: its farthest; white: "
                               "the egg's centre."));
  ImGui::Dummy(ImVec2(0, ImGui::GetFontSize()));  // the axis's line
  ImGui::TextWrapped(tr("egg near %.2f: %.3f, far %.2f: %.3f"), nearest, light.attenuation.factor(nearest),
                     farthest, light.attenuation.factor(farthest));
}

const char* lightColourName(const Light& l) {
  const Colour& d = l.diffuse;
  if (d.x > 0.5 && d.y < 0.3 && d.z < 0.3) return "red";
  if (d.z > 0.5 && d.x < 0.3 && d.y < 0.3) return "blue";
  if (d.y > 0.5 && d.x < 0.3 && d.z < 0.3) return "green";
  if (d.x > 0.5 && d.y > 0.5 && d.z > 0.5) return "white";
  return "mixed";
}

}  // namespace

void ViewerPanel::lightsSection(ViewerState& state) {
  Scene& s = state.scene;
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped(
      "%s",
      formatted(tr("%s select a light, %s solo it; right drag moves it, Ctrl+scroll changes its distance"),
                keysOf(Action::SelectLight).c_str(), keysOf(Action::SoloLight).c_str())
          .c_str());
  ImGui::PopStyleColor();
  if (state.view.solo >= 0) {
    ImGui::PushStyleColor(ImGuiCol_Text, kNoticeColour);
    ImGui::TextWrapped(tr("solo: light %d only, the others drawn off"), state.view.solo + 1);
    ImGui::PopStyleColor();
    if (ImGui::SmallButton(tr("all lights"))) state.toggleSolo(state.view.solo);
  }
  int remove = -1;
  for (int i = 0; i < static_cast<int>(s.lights.size()); ++i) {
    const Light& l = s.lights[static_cast<std::size_t>(i)];
    ImGui::PushID(i);
    const bool selected = i == state.selectedLight();
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth;
    if (selected) flags |= ImGuiTreeNodeFlags_Selected;
    if (i < 2) flags |= ImGuiTreeNodeFlags_DefaultOpen;
    const bool open =
        ImGui::TreeNodeEx("light", flags, tr("Light %d (%s)%s%s"), i + 1, tr(lightColourName(l)),
                          l.enabled ? "" : tr(", off"), selected ? tr(", selected") : "");
    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) state.selectLight(i);
    if (open) {
      ImGui::Checkbox(trId("enabled").c_str(), &s.lights[static_cast<std::size_t>(i)].enabled);
      if (!selected) {
        sameLineIfFits(buttonWidth(tr("select")));
        if (ImGui::SmallButton(tr("select"))) state.selectLight(i);
      }
      sameLineIfFits(buttonWidth(tr("remove")));
      if (ImGui::SmallButton(tr("remove"))) remove = i;
      const bool solo = state.view.solo == i;
      const char* soloLabel = solo ? tr("solo (on)") : tr("solo");
      sameLineIfFits(buttonWidth(soloLabel));
      if (solo) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
      if (ImGui::SmallButton(soloLabel)) state.toggleSolo(i);
      if (solo) ImGui::PopStyleColor();
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip(tr("%s: draw this light alone (the scene is not changed)"),
                          keyText(controlOf(Action::SoloLight).keys[0], i + 1).c_str());
      lightEditor(state, i);
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (remove >= 0) state.removeLight(remove);
  ImGui::BeginDisabled(static_cast<int>(s.lights.size()) >= kMaxLights);
  if (ImGui::Button(tr("add light"))) state.addLight();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::TextDisabled(tr("%d of %d"), static_cast<int>(s.lights.size()), kMaxLights);
}

void ViewerPanel::lightEditor(ViewerState& state, int index) {
  Light& l = state.scene.lights[static_cast<std::size_t>(index)];
  const std::string f = "lights[" + std::to_string(index) + "]";
  colour("ambient", f + ".ambient", l.ambient);
  colour("diffuse", f + ".diffuse", l.diffuse);
  colour("specular", f + ".specular", l.specular);
  slider("azimuth", f + ".azimuth", l.azimuth, -180, 180, "%.1f°", rules::kAngle);
  slider("elevation", f + ".elevation", l.elevation, rules::kLightElevation.min, rules::kLightElevation.max,
         "%.1f°", rules::kLightElevation);
  // The slider spans what a drag and Ctrl+scroll allow; a typed value may go up to the rule's 1e6.
  slider("distance", f + ".distance", l.distance, controls::kLightDistanceMin, controls::kLightDistanceMax,
         "%.2f", rules::kLightDistance, ImGuiSliderFlags_Logarithmic);
  const Attenuation before = l.attenuation;
  bool edited = false;
  // Drags, not sliders: the coefficients have no upper bound, only >= 0.
  const NumberRule& rule = rules::kAttenuationCoefficient;
  const std::string a = f + ".attenuation";
  edited |= drag("constant", a + ".constant", l.attenuation.constant, 0.01, 0, 10, "%.3f", rule);
  edited |= drag("linear", a + ".linear", l.attenuation.linear, 0.001, 0, 2, "%.4f", rule);
  edited |= drag("quadratic", a + ".quadratic", l.attenuation.quadratic, 0.0001, 0, 0.5, "%.5f", rule);
  // Each coefficient may be 0, not all three: the refusal is said under them.
  std::string& refused = attenuationRefusal_;
  if (edited) refused = acceptAttenuationEdit(a, l.attenuation, before).value_or("");
  if (!refused.empty() && refused.rfind(a, 0) == 0) refuse(panelAttenuationRefusal());
  // The egg is centred on the origin, so the light's distance is its distance to the centre.
  ImGui::TextWrapped(tr("attenuation at the egg's centre: %.4f"), l.attenuation.factor(l.distance));
  help(
      "1 / (constant + linear d + quadratic d^2), d = the light's distance to the egg's centre. "
      "Each surface point uses its own distance.");
  attenuationPlot(l);
}

void ViewerPanel::lightRigCombo(ViewerState& state) {
  const LightRig* current = matchingRig(state.scene.lights);
  markNext("light rig", ImGui::CalcItemWidth());
  if (ImGui::BeginCombo(trId("light rig").c_str(), current ? tr(current->name) : tr("custom"))) {
    for (const LightRig& rig : lightRigs()) {
      if (ImGui::Selectable(tr(rig.name), &rig == current)) applyLightRig(state, rig);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr(rig.description));
    }
    ImGui::EndCombo();
  }
  helpText(formatted(tr("Replaces every light. Judge a material under white light; the report's red and blue "
                        "show the equation's sum over the lights. %s takes it back."),
                     keysOf(Action::Undo).c_str()));
}

}  // namespace eggshade
