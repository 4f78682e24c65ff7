// The panel's sections. Widgets edit float copies of the scene's doubles and write back only on
// an edit, so an untouched value is never rounded; every edit goes through the range checks.
#include "app/viewer_panel.hpp"

#include <cmath>
#include <cstdio>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/viewer_presets.hpp"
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
  if (!ImGui::SliderFloat(label, &f, static_cast<float>(lo), static_cast<float>(hi), format, flags)) return false;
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

const char* lightColourName(const Light& l) {
  const Colour& d = l.diffuse;
  if (d.x > 0.5 && d.y < 0.3 && d.z < 0.3) return "red";
  if (d.z > 0.5 && d.x < 0.3 && d.y < 0.3) return "blue";
  if (d.y > 0.5 && d.x < 0.3 && d.z < 0.3) return "green";
  if (d.x > 0.5 && d.y > 0.5 && d.z > 0.5) return "white";
  return "mixed";
}

}  // namespace

void ViewerPanel::build(ViewerState& state, const PanelStats& stats) {
  if (!pathInitialised_) {
    path_ = state.scenePath().empty() ? "scene.json" : state.scenePath();
    pathInitialised_ = true;
  }
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + 8, viewport->WorkPos.y + 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(360 * uiScale_, std::max(200.0f, viewport->WorkSize.y - 16)),
                           ImGuiCond_FirstUseEver);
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
  shadingSection(state);
  comparisonSection(state);
  materialSection(state);
  lightsSection(state);
  cameraSection(state);
  sceneSection(state);
  statsSection(stats);
  controlsSection();
  ImGui::PopItemWidth();
  ImGui::End();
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
  help("G / P / F. Gouraud: the equation at the vertices, colours interpolated. Phong: normals "
       "interpolated, the equation per pixel. Flat: one normal per triangle.");
  s.shading = static_cast<Shading>(shading);

  int specular = static_cast<int>(s.specular);
  const char* speculars[] = {"Blinn (half vector N.H)", "Phong (reflection R.V)"};
  if (ImGui::Combo("specular", &specular, speculars, 2)) {
    s.specular = static_cast<SpecularModel>(specular);
    changed = true;
  }
  changed |= ImGui::Checkbox("sRGB output", &s.srgb);
  help("Encodes the final colour with the sRGB curve, as GL_FRAMEBUFFER_SRGB does. Off, like the "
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
  help("The (u,v) square split into N x N steps; the mesh is rebuilt at once. Even, 4 to 2048 "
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

void ViewerPanel::comparisonSection(ViewerState& state) {
  if (!ImGui::CollapsingHeader("Comparison")) return;
  ViewOptions& v = state.view;
  bool changed = ImGui::Checkbox("side by side (C)", &v.compare);
  help("The same camera and lights, two shadings: drag the divider in the scene to move it.");
  changed |= shadingCombo("left", v.compareLeft);
  changed |= shadingCombo("right", v.compareRight);
  float split = static_cast<float>(v.split * 100);
  if (ImGui::SliderFloat("divider", &split, float(controls::kSplitMin * 100), float(controls::kSplitMax * 100),
                         "%.0f %%", ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_NoInput)) {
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
  slider("shininess", m.shininess, limits::kShininessMin, limits::kShininessMax, "%.1f", state, [](double& v) {
    return enforceRange("material.shininess", v, limits::kShininessMin, limits::kShininessMax);
  });
}

void ViewerPanel::lightsSection(ViewerState& state) {
  if (!ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) return;
  Scene& s = state.scene;
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("1-8 select a light; right drag moves it, Ctrl+scroll changes its distance");
  ImGui::PopStyleColor();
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
      colour("ambient", f + ".ambient", l.ambient, state);
      colour("diffuse", f + ".diffuse", l.diffuse, state);
      colour("specular", f + ".specular", l.specular, state);
      slider("azimuth", l.azimuth, -180, 180, "%.1f deg", state,
             [&](double& v) { return enforceFinite(f + ".azimuth", v, 0); });
      slider("elevation", l.elevation, -limits::kLightElevationMax, limits::kLightElevationMax, "%.1f deg",
             state, [&](double& v) {
               return enforceRange(f + ".elevation", v, -limits::kLightElevationMax, limits::kLightElevationMax);
             });
      slider("distance", l.distance, controls::kLightDistanceMin, 100, "%.2f", state,
             [&](double& v) -> std::optional<std::string> {
               if (std::isfinite(v) && v > 0) return std::nullopt;
               v = controls::kLightDistanceMin;
               return f + ".distance: must be above 0; set to " + std::to_string(v).substr(0, 4);
             },
             ImGuiSliderFlags_Logarithmic);
      const Attenuation before = l.attenuation;
      bool att = false;
      float k[3] = {float(l.attenuation.constant), float(l.attenuation.linear), float(l.attenuation.quadratic)};
      // Drags, not sliders: the coefficients have no upper bound, only >= 0.
      if (ImGui::DragFloat("constant", &k[0], 0.01f, 0.0f, 10.0f, "%.3f")) att = true, l.attenuation.constant = k[0];
      if (ImGui::DragFloat("linear", &k[1], 0.001f, 0.0f, 2.0f, "%.4f")) att = true, l.attenuation.linear = k[1];
      if (ImGui::DragFloat("quadratic", &k[2], 0.0001f, 0.0f, 0.5f, "%.5f"))
        att = true, l.attenuation.quadratic = k[2];
      if (att) {
        if (auto message = enforceAttenuation(f + ".attenuation", l.attenuation, before)) state.setNotice(*message);
        state.markChanged();
      }
      // The egg is centred on the origin, so the light's distance is its distance to the centre.
      ImGui::Text("attenuation at the egg's centre: %.4f", l.attenuation.factor(l.distance));
      help("1 / (constant + linear d + quadratic d^2), d = the light's distance to the egg's centre. "
           "Each surface point uses its own distance.");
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
  slider("elevation##camera", c.elevation, -limits::kCameraElevationMax, limits::kCameraElevationMax, "%.1f deg",
         state, [](double& v) {
           return enforceRange("camera.elevation", v, -limits::kCameraElevationMax, limits::kCameraElevationMax);
         });
  slider("distance##camera", c.distance, limits::kCameraDistanceMin, limits::kCameraDistanceMax, "%.2f", state,
         [](double& v) {
           return enforceRange("camera.distance", v, limits::kCameraDistanceMin, limits::kCameraDistanceMax);
         },
         ImGuiSliderFlags_Logarithmic);
  slider("fov", c.fov, limits::kFovMin, limits::kFovMax, "%.1f deg", state,
         [](double& v) { return enforceRange("camera.fov", v, limits::kFovMin, limits::kFovMax); });
  if (ImGui::Button("reset camera (R)")) state.resetCamera();
}

void ViewerPanel::openScene(ViewerState& state, const std::string& path) {
  try {
    Scene loaded = loadSceneFile(path);
    state.loaded(std::move(loaded), path);
    path_ = path;
    fileMessage_ = "opened " + path;
    fileFailed_ = false;
    recentChanged_ = true;
  } catch (const std::exception& e) {
    fileMessage_ = e.what();  // one line: FILE: FIELD: what is allowed
    fileFailed_ = true;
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

void ViewerPanel::sceneSection(ViewerState& state) {
  if (!ImGui::CollapsingHeader("Scene")) return;
  ImGui::TextWrapped("file: %s%s", state.scenePath().empty() ? "(built-in default)" : state.scenePath().c_str(),
                     state.unsaved() ? "  (unsaved changes)" : "");
  bool enter = ImGui::InputText("path", &path_, ImGuiInputTextFlags_EnterReturnsTrue);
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
  const auto name = [](Shading s) { return s == Shading::Gouraud ? "Gouraud" : s == Shading::Phong ? "Phong" : "Flat"; };
  const float y = float(windowHeight) - ImGui::GetFontSize() * 1.8f;
  const char* left = name(state.view.compareLeft);
  const char* right = name(state.view.compareRight);
  const float pad = 8 * uiScale_;
  draw->AddText(ImVec2(x - pad - ImGui::CalcTextSize(left).x, y), IM_COL32(240, 240, 240, 255), left);
  draw->AddText(ImVec2(x + pad, y), IM_COL32(240, 240, 240, 255), right);
  (void)windowWidth;
}

}  // namespace eggshade
