// The panel's sections. Widgets edit float copies of the scene's doubles and write back only on
// an edit, so an untouched value is never rounded; every edit goes through the range checks.
#include "app/viewer_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <glm/geometric.hpp>
#include <vector>

#include "app/viewer_presets.hpp"
#include "core/camera.hpp"
#include "core/egg.hpp"
#include "core/scene_json.hpp"

namespace eggshade {
namespace {

const ImVec4 kNoticeColour(1.0f, 0.85f, 0.3f, 1.0f);
const ImVec4 kErrorColour(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kOkColour(0.5f, 0.9f, 0.5f, 1.0f);

// A slider over a double. Sliders stay inside [lo, hi]; a value typed with Ctrl+click may leave
// the slider's range (where the contract allows more) and `check` then says what it changed.
template <typename Check>
bool slider(const char* label, double& value, double lo, double hi, const char* format, ViewerState& state,
            Check check, ImGuiSliderFlags flags = 0) {
  float f = static_cast<float>(value);
  if (!ImGui::SliderFloat(label, &f, static_cast<float>(lo), static_cast<float>(hi), format, flags))
    return false;
  value = f;
  if (auto message = check(value)) state.setNotice(*message);
  state.markChanged();
  return true;
}

bool colour(const char* label, const std::string& field, Colour& c, ViewerState& state) {
  float f[3] = {float(c.x), float(c.y), float(c.z)};
  // HDR: scene colours may exceed 1 (CONTRACT 3); Float: edit the numbers, not 0–255 steps.
  if (!ImGui::ColorEdit3(label, f, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR)) return false;
  c = Colour{f[0], f[1], f[2]};
  if (auto message = enforceColour(field, c)) state.setNotice(*message);
  state.markChanged();
  return true;
}

bool shadingCombo(const char* label, Shading& shading) {
  int current = static_cast<int>(shading);
  const char* names[] = {"Gouraud (per vertex)", "Phong (per fragment)", "Flat (per face)"};
  if (!ImGui::Combo(label, &current, names, 3)) return false;
  shading = static_cast<Shading>(current);
  return true;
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

// "( 0.123, -0.456,  0.789)" with a fixed width, so that columns of vectors line up.
std::string vec(const glm::dvec3& v, const char* format = "%6.3f") {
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

const char* shadingName(Shading s) {
  return s == Shading::Gouraud ? "Gouraud" : s == Shading::Phong ? "Phong" : "Flat";
}

// Points of the analytic egg on a coarse (u,v) grid: enough for its nearest and farthest points
// from a light to within a fraction of a unit, at no cost per frame worth caching further.
const std::vector<glm::dvec3>& eggSamples() {
  static const std::vector<glm::dvec3> points = [] {
    std::vector<glm::dvec3> p;
    constexpr int kGrid = 48;
    for (int i = 0; i <= kGrid; ++i)
      for (int j = 0; j < kGrid; ++j) p.push_back(eggPosition(double(i) / kGrid, double(j) / kGrid));
    return p;
  }();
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
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "attenuation, d = 0 to %.1f", range);
  ImGui::PlotLines("##attenuation", values, kSamples, 0, overlay, 0.0f, top * 1.05f,
                   ImVec2(0, ImGui::GetFontSize() * 4.5f));
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  const ImVec2 pad = ImGui::GetStyle().FramePadding;
  const auto xOf = [&](double d) { return float(lo.x + pad.x + (hi.x - lo.x - 2 * pad.x) * d / range); };
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddLine(ImVec2(xOf(nearest), lo.y + pad.y), ImVec2(xOf(nearest), hi.y - pad.y),
                IM_COL32(90, 230, 90, 255), 2);
  draw->AddLine(ImVec2(xOf(farthest), lo.y + pad.y), ImVec2(xOf(farthest), hi.y - pad.y),
                IM_COL32(255, 160, 50, 255), 2);
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "1 / (constant + linear d + quadratic d^2) against the distance d.\n"
        "Green: the egg's nearest point from this light; orange: its farthest.");
  ImGui::Text("egg near %.2f: %.3f, far %.2f: %.3f", nearest, light.attenuation.factor(nearest), farthest,
              light.attenuation.factor(farthest));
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

void ViewerPanel::build(ViewerState& state, const PanelStats& stats, const ProbeDisplay& probe) {
  if (!pathInitialised_) {
    path_ = state.scenePath().empty() ? "scene.json" : state.scenePath();
    pathInitialised_ = true;
  }
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + 8, viewport->WorkPos.y + 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(360 * uiScale_, std::max(200.0f, viewport->WorkSize.y - 16)),
                           ImGuiCond_FirstUseEver);
  // A sidebar as tall as the window, whatever size imgui.ini kept from an earlier (bigger)
  // window: its scroll bar then reaches every section, and it grows back with the window.
  const float height = std::max(120.0f, viewport->WorkSize.y - 16);
  ImGui::SetNextWindowSizeConstraints(ImVec2(200 * uiScale_, height), ImVec2(FLT_MAX, height));
  ImGui::Begin("eggshade");
  // Widgets fill the panel's width but leave room for their labels on the right.
  ImGui::PushItemWidth(-ImGui::GetFontSize() * 8.5f);
  if (!state.notice().empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kNoticeColour);
    ImGui::TextWrapped("%s", state.notice().c_str());
    ImGui::PopStyleColor();
    if (ImGui::SmallButton("dismiss")) state.setNotice({});
    ImGui::Separator();
  }
  const bool focusPath = state.takeOpenFocusRequest();
  shadersSection(stats);
  shadingSection(state);
  probeSection(state, probe);
  comparisonSection(state);
  materialSection(state);
  lightsSection(state);
  cameraSection(state);
  sceneSection(state, focusPath);
  statsSection(stats);
  controlsSection();
  ImGui::PopItemWidth();
  ImGui::End();
  probeWindow(state, probe);
}

void ViewerPanel::shadingSection(ViewerState& state) {
  if (!ImGui::CollapsingHeader("Shading", ImGuiTreeNodeFlags_DefaultOpen)) return;
  Scene& s = state.scene;
  int shading = static_cast<int>(s.shading);
  bool changed = false;
  changed |= ImGui::RadioButton("Gouraud", &shading, int(Shading::Gouraud));
  ImGui::SameLine();
  changed |= ImGui::RadioButton("Phong", &shading, int(Shading::Phong));
  ImGui::SameLine();
  changed |= ImGui::RadioButton("Flat", &shading, int(Shading::Flat));
  help(
      "G / P / F. Gouraud: the equation at the vertices, colours interpolated. Phong: normals "
      "interpolated, the equation per pixel. Flat: one normal per triangle.");
  s.shading = static_cast<Shading>(shading);

  int specular = static_cast<int>(s.specular);
  const char* speculars[] = {"Blinn (half vector N.H)", "Phong (reflection R.V)"};
  if (ImGui::Combo("specular", &specular, speculars, 2)) {
    s.specular = static_cast<SpecularModel>(specular);
    changed = true;
  }
  int termIndex = state.view.terms == terms::kAmbient    ? 1
                  : state.view.terms == terms::kDiffuse  ? 2
                  : state.view.terms == terms::kSpecular ? 3
                                                         : 0;
  const char* termNames[] = {"all", "ambient", "diffuse", "specular"};
  if (ImGui::Combo("terms (T)", &termIndex, termNames, 4)) {
    const int masks[] = {terms::kAll, terms::kAmbient, terms::kDiffuse, terms::kSpecular};
    state.view.terms = masks[termIndex];
    changed = true;
  }
  help(
      "Which part of the equation is drawn, summed over the lights, in every shading mode: ambient "
      "(with emission and the scene ambient), diffuse or specular. The three add up to all. A view "
      "option: not saved in the scene.");
  changed |= ImGui::Checkbox("normals as colours (V)", &state.view.normalsView);
  help(
      "Replaces the lighting by the shading normal as a colour, RGB = N*0.5+0.5 (+x red, +y green, "
      "+z blue): a wrong normal at a pole or along the seam shows as a jump in hue.");
  changed |= ImGui::Checkbox("sRGB output", &s.srgb);
  help(
      "Encodes the final colour with the sRGB curve, as GL_FRAMEBUFFER_SRGB does. Off, like the "
      "legacy pipeline of the lab.");

  int n = s.subdivisions;
  if (ImGui::SliderInt("subdivisions", &n, kMinSubdivisions, kMaxSubdivisions, "%d",
                       ImGuiSliderFlags_Logarithmic)) {
    // Dragging snaps to the even values the mesh needs; a typed odd value is reported.
    const bool dragging = ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left);
    if (dragging && n % 2 && n < kMaxSubdivisions) ++n;
    if (auto message = enforceSubdivisions(n)) state.setNotice(*message);
    s.subdivisions = n;
    changed = true;
  }
  help(
      "The (u,v) square split into N x N steps; the mesh is rebuilt at once. Even, 4 to 2048 "
      "(Ctrl+click to type).");
  changed |= ImGui::Checkbox("wireframe (W)", &state.view.wireframe);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("normals (N)", &state.view.normals);
  changed |= ImGui::Checkbox("light markers (L)", &state.view.lightMarkers);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("animate lights", &state.view.animateLights);
  help("The lights orbit the egg; the only time the viewer redraws without input.");
  colour("background", "background", s.background, state);
  colour("scene ambient", "ambient", s.ambient, state);
  if (changed) state.markChanged();
}

void ViewerPanel::shadersSection(const PanelStats& stats) {
  if (stats.shaderDirectory.empty()) return;
  if (!ImGui::CollapsingHeader("Shaders", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextWrapped("watching %s (checked 4 times a second)", stats.shaderDirectory.c_str());
  if (stats.shaderLog.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kOkColour);
    ImGui::TextUnformatted("compiled: the programs in use are the files there");
    ImGui::PopStyleColor();
    return;
  }
  ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
  ImGui::TextWrapped("the last edit does not compile: the last good programs stay in use");
  ImGui::PopStyleColor();
  // The log as the compiler wrote it, in the (monospace) default font, scrollable both ways.
  ImGui::BeginChild("shader log", ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 8), true,
                    ImGuiWindowFlags_HorizontalScrollbar);
  ImGui::TextUnformatted(stats.shaderLog.c_str());
  ImGui::EndChild();
}

void ViewerPanel::probeSection(ViewerState& state, const ProbeDisplay& probe) {
  if (!ImGui::CollapsingHeader("Probe", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (ImGui::Checkbox("probe mode: a click picks", &state.view.probeMode)) state.markChanged();
  if (state.probe()) {
    ImGui::SameLine();
    if (ImGui::SmallButton("clear##probe")) state.clearProbe();
  }
  if (!probe.active)
    ImGui::TextDisabled("Ctrl+click the egg to explain a pixel");
  else
    ImGui::TextDisabled("the numbers are in the Probe window");
}

void ViewerPanel::probeWindow(ViewerState& state, const ProbeDisplay& probe) {
  if (!probe.active) return;
  // Its own window at the right, so the panel keeps its layout and the egg stays in view.
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  const float width = 330 * uiScale_;
  ImGui::SetNextWindowPos(
      ImVec2(viewport->WorkPos.x + viewport->WorkSize.x - width - 8, viewport->WorkPos.y + 8),
      ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(
      ImVec2(width, std::max(200.0f, std::min(viewport->WorkSize.y - 16, 640 * uiScale_))),
      ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSizeConstraints(ImVec2(200 * uiScale_, 120),
                                      ImVec2(FLT_MAX, std::max(120.0f, viewport->WorkSize.y - 16)));
  bool open = true;
  if (!ImGui::Begin("Probe", &open)) {
    ImGui::End();
    return;
  }
  if (!open) state.clearProbe();  // closing the window ends the probe
  probeDetails(state, probe);
  ImGui::End();
}

void ViewerPanel::probeDetails(const ViewerState& state, const ProbeDisplay& probe) {
  const ProbeResult& r = probe.result;
  const bool blinn = probe.specular == SpecularModel::Blinn;
  if (probe.visible)
    ImGui::Text("pixel (%d, %d), %s%s, terms %s", probe.x, probe.y, shadingName(probe.shading),
                state.view.compare ? " half" : "", termsName(probe.terms));
  else
    ImGui::TextColored(kNoticeColour, "the point is hidden from this camera: no pixel shows it");
  ImGui::Text("u %.4f  v %.4f", r.u, r.v);
  ImGui::Text("P %s", vec(r.position).c_str());
  ImGui::Text("N %s", vec(r.normal).c_str());
  ImGui::TextDisabled("  analytic %s", vec(r.surfaceNormal).c_str());
  const glm::dvec3 V = glm::normalize(probe.eye - r.position);
  ImGui::Text("V %s", vec(V).c_str());
  for (const LightContribution& c : r.lighting.lights) {
    ImGui::PushID(c.index);
    ImGui::Separator();
    ImGui::Text("light %d   d %.3f   att %.4f", c.index + 1, c.distance, c.attenuation);
    ImGui::Text(" L %s", vec(c.toLight).c_str());
    ImGui::Text(" %s %s", blinn ? "H" : "R", vec(c.specularVector).c_str());
    ImGui::Text(" N.L %.4f   %s %.4f", c.nDotL, blinn ? "N.H" : "R.V", c.specularBase);
    ImGui::Text(" amb  %s", vec(c.ambient, "%5.3f").c_str());
    ImGui::Text(" dif  %s", vec(c.diffuse, "%5.3f").c_str());
    ImGui::Text(" spec %s", vec(c.specular, "%5.3f").c_str());
    ImGui::PopID();
  }
  ImGui::Separator();
  ImGui::Text("emis+glob %s", vec(r.lighting.emission + r.lighting.globalAmbient, "%5.3f").c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("material emission + scene ambient x material ambient");
  ImGui::Text("total     %s", vec(r.total, "%5.3f").c_str());
  swatch("##total", r.total);
  if (!probe.visible) return;
  if (probe.normalsView) {
    const glm::dvec3 n = glm::round((r.normal * 0.5 + 0.5) * 255.0);
    ImGui::Text("written   (%3d, %3d, %3d)", probe.pixel[0], probe.pixel[1], probe.pixel[2]);
    ImGui::TextWrapped("normals view: the pixel shows N*0.5+0.5 = (%.0f, %.0f, %.0f), not the lighting", n.x,
                       n.y, n.z);
    return;
  }
  const glm::dvec3 perPixel = glm::round(glm::clamp(r.total, 0.0, 1.0) * 255.0);
  ImGui::Text("per pixel (%3.0f, %3.0f, %3.0f) = total x 255", perPixel.x, perPixel.y, perPixel.z);
  ImGui::Text("written   (%3d, %3d, %3d) read back", probe.pixel[0], probe.pixel[1], probe.pixel[2]);
  swatch("##pixel", glm::dvec3(probe.pixel[0], probe.pixel[1], probe.pixel[2]) / 255.0);
  int worst = 0;
  for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(probe.pixel[k] - int(perPixel[k])));
  if (probe.shading == Shading::Gouraud) {
    ImGui::Text("vertices  (%3d, %3d, %3d) interpolated", probe.expected[0], probe.expected[1],
                probe.expected[2]);
    ImGui::PushStyleColor(ImGuiCol_Text, kNoticeColour);
    ImGui::TextWrapped(
        "Gouraud writes the colours lit at the triangle's three vertices, clamped and "
        "interpolated, not the equation at this pixel: the per-pixel value is what Phong "
        "would write here (%d steps apart).",
        worst);
    ImGui::PopStyleColor();
  } else {
    ImGui::PushStyleColor(ImGuiCol_Text, worst <= 1 ? kOkColour : kErrorColour);
    if (worst <= 1)
      ImGui::TextWrapped("agree within one 8-bit step: the shader wrote this equation");
    else
      ImGui::TextWrapped("differ by %d steps (the pixel straddles the egg's outline?)", worst);
    ImGui::PopStyleColor();
  }
}

void ViewerPanel::comparisonSection(ViewerState& state) {
  if (!ImGui::CollapsingHeader("Comparison")) return;
  ViewOptions& v = state.view;
  bool changed = ImGui::Checkbox("side by side (C)", &v.compare);
  help("The same camera and lights, two shadings: drag the divider in the scene to move it.");
  changed |= shadingCombo("left", v.compareLeft);
  changed |= shadingCombo("right", v.compareRight);
  float split = static_cast<float>(v.split * 100);
  if (ImGui::SliderFloat("divider", &split, float(controls::kSplitMin * 100),
                         float(controls::kSplitMax * 100), "%.0f %%",
                         ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_NoInput)) {
    v.split = split / 100.0;
    changed = true;
  }
  if (changed) state.markChanged();
}

void ViewerPanel::materialSection(ViewerState& state) {
  if (!ImGui::CollapsingHeader("Material", ImGuiTreeNodeFlags_DefaultOpen)) return;
  Material& m = state.scene.material;
  const auto& presets = materialPresets();
  const char* current = "custom";
  for (const MaterialPreset& p : presets)
    if (p.material.ambient == m.ambient && p.material.diffuse == m.diffuse &&
        p.material.specular == m.specular && p.material.emission == m.emission &&
        p.material.shininess == m.shininess)
      current = p.name;
  if (ImGui::BeginCombo("preset", current)) {
    for (const MaterialPreset& p : presets)
      if (ImGui::Selectable(p.name, current == p.name)) {
        m = p.material;
        state.markChanged();
      }
    ImGui::EndCombo();
  }
  help(kMaterialPresetSource);
  colour("ambient", "material.ambient", m.ambient, state);
  colour("diffuse", "material.diffuse", m.diffuse, state);
  colour("specular", "material.specular", m.specular, state);
  colour("emission", "material.emission", m.emission, state);
  slider("shininess", m.shininess, limits::kShininessMin, limits::kShininessMax, "%.1f", state,
         [](double& v) {
           return enforceRange("material.shininess", v, limits::kShininessMin, limits::kShininessMax);
         });
}

void ViewerPanel::lightsSection(ViewerState& state) {
  if (!ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) return;
  Scene& s = state.scene;
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped(
      "1-8 select a light, Shift+1-8 solo it; right drag moves it, Ctrl+scroll changes "
      "its distance");
  ImGui::PopStyleColor();
  if (state.view.solo >= 0) {
    ImGui::PushStyleColor(ImGuiCol_Text, kNoticeColour);
    ImGui::Text("solo: light %d only, the others drawn off", state.view.solo + 1);
    ImGui::PopStyleColor();
    ImGui::SameLine();
    if (ImGui::SmallButton("all lights")) state.toggleSolo(state.view.solo);
  }
  int remove = -1;
  for (int i = 0; i < static_cast<int>(s.lights.size()); ++i) {
    Light& l = s.lights[static_cast<std::size_t>(i)];
    ImGui::PushID(i);
    const bool selected = i == state.selectedLight();
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth;
    if (selected) flags |= ImGuiTreeNodeFlags_Selected;
    if (i < 2) flags |= ImGuiTreeNodeFlags_DefaultOpen;
    const bool open = ImGui::TreeNodeEx("light", flags, "Light %d (%s)%s%s", i + 1, lightColourName(l),
                                        l.enabled ? "" : ", off", selected ? "  [selected]" : "");
    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) state.selectLight(i);
    if (open) {
      const std::string f = "lights[" + std::to_string(i) + "]";
      if (ImGui::Checkbox("enabled", &l.enabled)) state.markChanged();
      ImGui::SameLine();
      if (!selected && ImGui::SmallButton("select")) state.selectLight(i);
      ImGui::SameLine();
      if (ImGui::SmallButton("remove")) remove = i;
      ImGui::SameLine();
      const bool solo = state.view.solo == i;
      if (solo) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
      if (ImGui::SmallButton(solo ? "solo (on)" : "solo")) state.toggleSolo(i);
      if (solo) ImGui::PopStyleColor();
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Shift+%d: draw this light alone (the scene is not changed)", i + 1);
      colour("ambient", f + ".ambient", l.ambient, state);
      colour("diffuse", f + ".diffuse", l.diffuse, state);
      colour("specular", f + ".specular", l.specular, state);
      slider("azimuth", l.azimuth, -180, 180, "%.1f deg", state,
             [&](double& v) { return enforceFinite(f + ".azimuth", v, 0); });
      slider("elevation", l.elevation, -limits::kLightElevationMax, limits::kLightElevationMax, "%.1f deg",
             state, [&](double& v) {
               return enforceRange(f + ".elevation", v, -limits::kLightElevationMax,
                                   limits::kLightElevationMax);
             });
      slider(
          "distance", l.distance, controls::kLightDistanceMin, 100, "%.2f", state,
          [&](double& v) -> std::optional<std::string> {
            if (std::isfinite(v) && v > 0 && v <= limits::kLightDistanceMax) return std::nullopt;
            if (std::isfinite(v) && v > 0) {  // typed (Ctrl+click) beyond what floats keep finite
              v = limits::kLightDistanceMax;
              return f + ".distance: must be at most 1e6; set to 1e6";
            }
            v = controls::kLightDistanceMin;
            return f + ".distance: must be above 0; set to " + std::to_string(v).substr(0, 4);
          },
          ImGuiSliderFlags_Logarithmic);
      const Attenuation before = l.attenuation;
      bool att = false;
      float k[3] = {float(l.attenuation.constant), float(l.attenuation.linear),
                    float(l.attenuation.quadratic)};
      // Drags, not sliders: the coefficients have no upper bound, only >= 0.
      if (ImGui::DragFloat("constant", &k[0], 0.01f, 0.0f, 10.0f, "%.3f"))
        att = true, l.attenuation.constant = k[0];
      if (ImGui::DragFloat("linear", &k[1], 0.001f, 0.0f, 2.0f, "%.4f"))
        att = true, l.attenuation.linear = k[1];
      if (ImGui::DragFloat("quadratic", &k[2], 0.0001f, 0.0f, 0.5f, "%.5f"))
        att = true, l.attenuation.quadratic = k[2];
      if (att) {
        if (auto message = enforceAttenuation(f + ".attenuation", l.attenuation, before))
          state.setNotice(*message);
        state.markChanged();
      }
      // The egg is centred on the origin, so the light's distance is its distance to the centre.
      ImGui::Text("attenuation at the egg's centre: %.4f", l.attenuation.factor(l.distance));
      help(
          "1 / (constant + linear d + quadratic d^2), d = the light's distance to the egg's centre. "
          "Each surface point uses its own distance.");
      attenuationPlot(l);
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (remove >= 0) state.removeLight(remove);
  ImGui::BeginDisabled(static_cast<int>(s.lights.size()) >= kMaxLights);
  if (ImGui::Button("add light")) state.addLight();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::TextDisabled("%d of %d", static_cast<int>(s.lights.size()), kMaxLights);
}

void ViewerPanel::cameraSection(ViewerState& state) {
  if (!ImGui::CollapsingHeader("Camera")) return;
  Camera& c = state.scene.camera;
  slider("azimuth##camera", c.azimuth, -180, 180, "%.1f deg", state,
         [](double& v) { return enforceFinite("camera.azimuth", v, 0); });
  slider("elevation##camera", c.elevation, -limits::kCameraElevationMax, limits::kCameraElevationMax,
         "%.1f deg", state, [](double& v) {
           return enforceRange("camera.elevation", v, -limits::kCameraElevationMax,
                               limits::kCameraElevationMax);
         });
  slider(
      "distance##camera", c.distance, limits::kCameraDistanceMin, limits::kCameraDistanceMax, "%.2f", state,
      [](double& v) {
        return enforceRange("camera.distance", v, limits::kCameraDistanceMin, limits::kCameraDistanceMax);
      },
      ImGuiSliderFlags_Logarithmic);
  slider("fov", c.fov, limits::kFovMin, limits::kFovMax, "%.1f deg", state,
         [](double& v) { return enforceRange("camera.fov", v, limits::kFovMin, limits::kFovMax); });
  if (ImGui::Button("reset camera (R)")) state.resetCamera();
}

void ViewerPanel::openScene(ViewerState& state, const std::string& path) {
  if (auto error = state.openFile(path)) {
    fileMessage_ = *error;  // one line: FILE: FIELD: what is allowed; the current scene stays
    fileFailed_ = true;
    showFileMessage_ = true;
  } else {
    path_ = path;
    fileMessage_ = "opened " + path;
    fileFailed_ = false;
    recentChanged_ = true;
  }
  state.markChanged();
}

void ViewerPanel::saveScene(ViewerState& state, const std::string& path) {
  try {
    saveSceneFile(path, state.scene);  // atomic: a failed save leaves the old file intact
    state.setSaved(path);
    fileMessage_ = "saved " + path;
    fileFailed_ = false;
    recentChanged_ = true;
  } catch (const std::exception& e) {
    fileMessage_ = e.what();
    fileFailed_ = true;
  }
  state.markChanged();
}

void ViewerPanel::setScreenshotResult(std::string text, bool failed) {
  fileMessage_ = std::move(text);
  fileFailed_ = failed;
}

void ViewerPanel::sceneSection(ViewerState& state, bool focusPath) {
  if (focusPath) ImGui::SetNextItemOpen(true);
  if (!ImGui::CollapsingHeader("Scene")) return;
  if (focusPath) ImGui::SetScrollHereY(0.2f);
  ImGui::TextWrapped("file: %s%s",
                     state.scenePath().empty() ? "(built-in default)" : state.scenePath().c_str(),
                     state.unsaved() ? "  (unsaved changes)" : "");
  if (focusPath) ImGui::SetKeyboardFocusHere();  // the path field: type a name, Enter opens it
  // AutoSelectAll: a path is usually replaced as a whole, and O then needs no Ctrl+A.
  bool enter = ImGui::InputText("path", &path_,
                                ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
  if (ImGui::BeginCombo("recent", nullptr, ImGuiComboFlags_NoPreview)) {
    if (state.recentFiles().empty()) ImGui::TextDisabled("no recent files");
    for (const std::string& f : state.recentFiles())
      if (ImGui::Selectable(f.c_str())) path_ = f;
    ImGui::EndCombo();
  }
  if (ImGui::Button("open") || enter) openScene(state, path_);
  ImGui::SameLine();
  if (ImGui::Button("save")) saveScene(state, path_);
  ImGui::SameLine();
  if (ImGui::Button("screenshot (F12)")) state.requestScreenshot();
  if (!fileMessage_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, fileFailed_ ? kErrorColour : kOkColour);
    ImGui::TextWrapped("%s", fileMessage_.c_str());
    ImGui::PopStyleColor();
    // A new outcome of Open or Save is scrolled into view: it may be an error to read.
    if (std::exchange(showFileMessage_, false)) ImGui::SetScrollHereY(1.0f);
  }
  if (ImGui::Button("reset all to defaults")) state.resetAll();
  help("The built-in default scene and view; the file on disk is not touched until you save.");
}

void ViewerPanel::statsSection(const PanelStats& stats) {
  if (!ImGui::CollapsingHeader("Stats", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::Text("frame: %.2f ms (drawn only when something changes)", stats.frameMs);
  ImGui::Text("triangles: %zu", stats.triangles);
  ImGui::Text("framebuffer: %d x %d, MSAA %s", stats.framebufferWidth, stats.framebufferHeight,
              stats.samples > 1 ? std::to_string(stats.samples).c_str() : "off");
  ImGui::TextWrapped("GL_RENDERER: %s", stats.glRenderer.c_str());
  ImGui::TextWrapped("GL_VERSION: %s%s", stats.glVersion.c_str(), stats.debugContext ? " (debug)" : "");
}

void ViewerPanel::controlsSection() {
  if (!ImGui::CollapsingHeader("Controls")) return;
  ImGui::TextUnformatted(
      "left drag      orbit the camera\n"
      "scroll         zoom\n"
      "right drag     move the selected light\n"
      "ctrl+scroll    the selected light's distance\n"
      "1-8            select a light\n"
      "shift+1-8      solo a light (again: all lights)\n"
      "ctrl+click     probe the lighting at a point\n"
      "T              terms: all/ambient/diffuse/specular\n"
      "V              normals as colours (RGB = N*0.5+0.5)\n"
      "O              open a scene: focus the path field\n"
      "G / P / F      Gouraud / Phong / Flat\n"
      "C              side-by-side comparison\n"
      "W / N / L      wireframe / normals / light markers\n"
      "R              reset the camera\n"
      "F12            screenshot (PNG in the working directory)\n"
      "H              hide the panel\n"
      "Esc            quit\n"
      "Ctrl+click a slider to type a value.");
}

void ViewerPanel::drawSplitDecorations(const ViewerState& state, double windowWidth, double windowHeight) {
  if (!state.view.compare) return;
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const float x = static_cast<float>(state.dividerX());
  draw->AddLine(ImVec2(x, 0), ImVec2(x, float(windowHeight)), IM_COL32(230, 230, 230, 200), 2.0f * uiScale_);
  const auto name = [](Shading s) {
    return s == Shading::Gouraud ? "Gouraud" : s == Shading::Phong ? "Phong" : "Flat";
  };
  const float y = float(windowHeight) - ImGui::GetFontSize() * 1.8f;
  const char* left = name(state.view.compareLeft);
  const char* right = name(state.view.compareRight);
  const float pad = 8 * uiScale_;
  draw->AddText(ImVec2(x - pad - ImGui::CalcTextSize(left).x, y), IM_COL32(240, 240, 240, 255), left);
  draw->AddText(ImVec2(x + pad, y), IM_COL32(240, 240, 240, 255), right);
  (void)windowWidth;
}

}  // namespace eggshade
