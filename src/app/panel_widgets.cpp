// Widgets over doubles with the scene's rules, and text helpers.
#include "app/panel_widgets.hpp"

#include <algorithm>
#include <cstdio>

namespace eggshade::panel {

bool slider(const char* label, const std::string& field, double& value, double lo, double hi, const char* format,
            const NumberRule& rule, ViewerState& state, ImGuiSliderFlags flags) {
  float f = static_cast<float>(value);
  if (!ImGui::SliderFloat(label, &f, static_cast<float>(lo), static_cast<float>(hi), format, flags)) return false;
  const double previous = value;
  value = f;
  if (auto message = acceptEdit(field, rule, value, previous)) state.setNotice(*message);
  return true;
}

bool colour(const char* label, const std::string& field, Colour& c, ViewerState& state) {
  float f[3] = {float(c.x), float(c.y), float(c.z)};
  // HDR: scene colours may exceed 1; Float: edit the numbers, not 0–255 steps.
  if (!ImGui::ColorEdit3(label, f, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR)) return false;
  const Colour previous = c;
  c = Colour{f[0], f[1], f[2]};
  if (auto message = acceptColourEdit(field, c, previous)) state.setNotice(*message);
  return true;
}

bool shadingCombo(const char* label, Shading& shading) {
  bool changed = false;
  if (ImGui::BeginCombo(label, [&] {
        for (const ShadingName& n : kShadingNames)
          if (n.shading == shading) return n.label;
        return "";
      }())) {
    for (const ShadingName& n : kShadingNames)
      if (ImGui::Selectable(n.label, n.shading == shading)) {
        changed = n.shading != shading;
        shading = n.shading;
      } else if (n.shading == shading) {
        ImGui::SetItemDefaultFocus();
      }
    ImGui::EndCombo();
  }
  return changed;
}

void help(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

std::string vec(const glm::dvec3& v, const char* format) {
  char x[24], y[24], z[24];
  std::snprintf(x, sizeof x, format, v.x);
  std::snprintf(y, sizeof y, format, v.y);
  std::snprintf(z, sizeof z, format, v.z);
  return std::string("(") + x + ", " + y + ", " + z + ")";
}

void swatch(const char* id, const glm::dvec3& c) {
  ImGui::SameLine();
  const ImVec4 colour(float(std::clamp(c.x, 0.0, 1.0)), float(std::clamp(c.y, 0.0, 1.0)),
                      float(std::clamp(c.z, 0.0, 1.0)), 1.0f);
  ImGui::ColorButton(id, colour, ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoDragDrop,
                     ImVec2(ImGui::GetFontSize(), ImGui::GetFontSize()));
}

}  // namespace eggshade::panel
