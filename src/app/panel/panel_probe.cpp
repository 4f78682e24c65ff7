// The panel's Probe section and the Probe window: the equation at the probed pixel, term by term,
// next to the colour the scene render wrote there.
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cstdlib>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "app/panel/panel_widgets.hpp"
#include "app/panel/viewer_panel.hpp"
#include "app/state/messages.hpp"

namespace eggshade {

using namespace panel;

void ViewerPanel::probeSection(ViewerState& state, const ProbeDisplay& probe) {
  ImGui::Checkbox(trId("probe mode: a click picks").c_str(), &state.view.probeMode);
  if (state.probe()) {
    ImGui::SameLine();
    if (ImGui::SmallButton(tr("clear##probe"))) state.clearProbe();
  }
  if (!probe.active)
    ImGui::TextDisabled("%s", tr("Ctrl+click the egg to explain a pixel"));
  else
    ImGui::TextDisabled("%s", tr("the numbers are in the Probe window"));
  // The intensity slice (panel_slice.cpp): through the probed point until a line is drawn.
  ImGui::Checkbox(trId("intensity slice").c_str(), &state.view.slice);
  mark("slice.show");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", tr("the shaded values along a line: Shift+drag on the egg draws it"));
}

void ViewerPanel::probeWindow(ViewerState& state, const ProbeDisplay& probe) {
  if (!probe.active) return;
  // Its own window at the right, so the panel keeps its layout and the egg stays in view.
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  const float width = 360 * uiScale_;
  ImGui::SetNextWindowPos(
      ImVec2(viewport->WorkPos.x + viewport->WorkSize.x - width - 8, viewport->WorkPos.y + 8),
      ImGuiCond_FirstUseEver);
  const float height = std::max(200.0f, std::min(viewport->WorkSize.y - 16, 640 * uiScale_));
  ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_FirstUseEver);
  if (lastProbeRect_) {
    const float w = float(lastProbeRect_->width) * resizeBy_;
    if (resizeBy_ != 1) ImGui::SetNextWindowSize(ImVec2(w, height), ImGuiCond_Always);  // a new UI scale
    // Kept inside the window when the window shrank or the probe grew: no text cut at the edge.
    const float right = viewport->WorkPos.x + viewport->WorkSize.x - 8;
    if (float(lastProbeRect_->x) + w > right + 0.5f)
      ImGui::SetNextWindowPos(ImVec2(std::max(viewport->WorkPos.x, right - w), float(lastProbeRect_->y)),
                              ImGuiCond_Always);
  }
  ImGui::SetNextWindowSizeConstraints(ImVec2(200 * uiScale_, 120),
                                      ImVec2(FLT_MAX, std::max(120.0f, viewport->WorkSize.y - 16)));
  bool open = true;
  if (!ImGui::Begin(trId("Probe").c_str(), &open)) {
    ImGui::End();
    return;
  }
  if (!open) state.clearProbe();  // closing the window ends the probe
  const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  probeRect_ = ScreenRect{pos.x, pos.y, size.x, size.y};
  // Columns of numbers: a monospaced font lines them up.
  if (monospace_) ImGui::PushFont(monospace_);
  probeDetails(state, probe);
  if (monospace_) ImGui::PopFont();
  overflow_["probe_window"] =
      std::max(contentOverflow(), pos.x + size.x - (viewport->WorkPos.x + viewport->WorkSize.x));
  ImGui::End();
}

void ViewerPanel::probeDetails(ViewerState& state, const ProbeDisplay& probe) {
  const ProbeResult& r = probe.result;
  const bool blinn = probe.specular == SpecularModel::Blinn;
  if (probe.visible)
    ImGui::Text(tr("pixel (%d, %d), %s%s, terms %s"), probe.x, probe.y, tr(displayName(r.shading)),
                probe.wipe ? tr(" half") : "", tr(termsName(probe.terms)));
  else
    ImGui::TextColored(kNoticeColour, "%s", tr("the point is hidden from this camera: no pixel shows it"));
  ImGui::Text("u %.4f  v %.4f", r.u, r.v);
  ImGui::Text("P %s", vec(r.position).c_str());
  ImGui::Text("N %s", vec(r.normal).c_str());
  ImGui::TextDisabled(tr("  analytic %s"), vec(r.surfaceNormal).c_str());
  const glm::dvec3 V = glm::normalize(r.eye - r.position);
  ImGui::Text("V %s", vec(V).c_str());
  for (const LightContribution& c : r.lighting.lights) {
    ImGui::PushID(c.index);
    ImGui::Separator();
    ImGui::Text(tr("light %d   d %.3f   att %.4f"), c.index + 1, c.distance, c.attenuation);
    ImGui::Text(" L %s", vec(c.toLight).c_str());
    ImGui::Text(" %s %s", blinn ? "H" : "R", vec(c.specularVector).c_str());
    ImGui::Text(" N.L %.4f   %s %.4f", c.nDotL, blinn ? "N.H" : "R.V", c.specularBase);
    ImGui::Text(tr(" amb  %s"), vec(c.ambient, "%5.3f").c_str());
    ImGui::Text(tr(" dif  %s"), vec(c.diffuse, "%5.3f").c_str());
    ImGui::Text(tr(" spec %s"), vec(c.specular, "%5.3f").c_str());
    ImGui::PopID();
  }
  ImGui::Separator();
  ImGui::Text(tr("emis+glob %s"), vec(r.lighting.emission + r.lighting.globalAmbient, "%5.3f").c_str());
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", tr("material emission + global ambient x material ambient"));
  ImGui::Text(tr("total     %s"), vec(r.lighting.total, "%5.3f").c_str());
  swatch("##total", r.lighting.total);
  if (!probe.visible) return;
  if (probe.normalsView) {
    const glm::dvec3 n = glm::round((r.normal * 0.5 + 0.5) * 255.0);
    ImGui::Text(tr("written   (%3d, %3d, %3d)"), probe.pixel[0], probe.pixel[1], probe.pixel[2]);
    ImGui::TextWrapped(tr("normals view: the pixel shows N*0.5+0.5 = (%.0f, %.0f, %.0f), not the lighting"),
                       n.x, n.y, n.z);
    return;
  }
  const glm::dvec3 perPixel = glm::round(glm::clamp(r.lighting.total, 0.0, 1.0) * 255.0);
  ImGui::Text(tr("per pixel (%3.0f, %3.0f, %3.0f) = total x 255"), perPixel.x, perPixel.y, perPixel.z);
  ImGui::Text(tr("written   (%3d, %3d, %3d) read back"), probe.pixel[0], probe.pixel[1], probe.pixel[2]);
  swatch("##pixel", glm::dvec3(probe.pixel[0], probe.pixel[1], probe.pixel[2]) / 255.0);
  int worst = 0;
  for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(probe.pixel[k] - int(perPixel[k])));
  if (probe.lobe) lobePlots(state, probe);
  if (r.shading == Shading::Gouraud) {
    ImGui::Text(tr("vertices  (%3d, %3d, %3d) interpolated"), probe.expected[0], probe.expected[1],
                probe.expected[2]);
    ImGui::PushStyleColor(ImGuiCol_Text, kNoticeColour);
    ImGui::TextWrapped(tr("Gouraud writes the colours lit at the triangle's three vertices, clamped and "
                          "interpolated, not the equation at this pixel: the per-pixel value is what Phong "
                          "would write here (%s apart)."),
                       trCount(worst, "%d step", "%d steps").c_str());
    ImGui::PopStyleColor();
  } else {
    ImGui::PushStyleColor(ImGuiCol_Text, worst <= 1 ? kOkColour : kErrorColour);
    if (worst <= 1)
      ImGui::TextWrapped("%s", tr("agree within one 8-bit step: the shader wrote this equation"));
    else
      ImGui::TextWrapped(tr("differ by %s (the pixel straddles the egg's outline?)"),
                         trCount(worst, "%d step", "%d steps").c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace eggshade
