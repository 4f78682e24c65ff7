// The panel's layout and its smaller sections. Widgets edit the scene's doubles themselves
// (ImGuiDataType_Double; only the colour picker, which ImGui has for floats alone, works on a
// float copy) and write back only on an edit, so an untouched value is never rounded; every typed
// value goes through the scene's rules (panel_widgets).
#include "app/panel/viewer_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cfloat>

#include "app/panel/panel_widgets.hpp"
#include "app/state/controls.hpp"
#include "app/state/messages.hpp"
#include "app/state/viewer_presets.hpp"
#include "core/egg.hpp"

namespace eggshade {

using namespace panel;

namespace {
ScreenRect currentWindowRect() {
  const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  return {pos.x, pos.y, size.x, size.y};
}
}  // namespace

void ViewerPanel::build(ViewerState& state, const PanelStats& stats, const ProbeDisplay& probe) {
  setLanguage(state.view.language);  // what tr() answers in, for this frame's panel and toasts
  if (state.lesson() != refusalsLesson_ || state.scenePath() != refusalsPath_) {
    // "got 5000; kept 20" is about a scene that is gone once a lesson or a file replaced it.
    forgetRefusals();
    attenuationRefusal_.clear();
    refusalsLesson_ = state.lesson();
    refusalsPath_ = state.scenePath();
  }
  lastProbeRect_ = probeRect_;
  panelRect_.reset();
  probeRect_.reset();
  dialogRect_.reset();
  widgets_.clear();
  overflow_.clear();
  recordWidgetsIn(&widgets_);
  const ViewerState::PanelMode mode = state.panelMode();
  if (mode == ViewerState::PanelMode::Hidden) return endFrame(state);
  if (mode == ViewerState::PanelMode::Bar) {
    // A small window: a narrow bar at the left edge; a click (or H) opens the whole panel.
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(viewport->WorkPos);
    ImGui::SetNextWindowSize(
        ImVec2(ImGui::GetFrameHeight() + 2 * ImGui::GetStyle().WindowPadding.x, viewport->WorkSize.y));
    ImGui::Begin("##panel bar", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
    panelRect_ = currentWindowRect();
    if (ImGui::ArrowButton("open the panel", ImGuiDir_Right)) state.expandPanel();
    mark("panel.bar");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", withShortcut("the panel", Action::Panel).c_str());
    if (ImGui::IsWindowHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) state.expandPanel();
    ImGui::End();
    probeWindow(state, probe);
    return endFrame(state);
  }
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
  if (resizeBy_ != 1 && lastPanelWidth_ > 0)
    ImGui::SetNextWindowSize(ImVec2(lastPanelWidth_ * resizeBy_, height), ImGuiCond_Always);
  ImGui::Begin("eggshade", nullptr, ImGuiWindowFlags_MenuBar);
  panelRect_ = currentWindowRect();
  lastPanelWidth_ = float(panelRect_->width);  // the width a new UI scale starts from (not the bar's)
  menuBar(state);
  if (openSections_) openAllSections(*openSections_);
  // Widgets fill the panel's width but leave room for their labels on the right.
  ImGui::PushItemWidth(-ImGui::GetFontSize() * 8.5f);
  const bool focusPath = state.takeOpenFocusRequest();
  shadersSection(stats);  // first while --shaders is watched: a compiler log must be seen
  lessonsSection(state);
  shadingSection(state);
  comparisonSection(state, stats);
  probeSection(state, probe);
  materialSection(state);
  lightsSection(state);
  cameraSection(state);
  sceneSection(state, focusPath);
  statsSection(stats);
  controlsSection();
  ImGui::PopItemWidth();
  overflow_["panel"] = std::max(double(contentOverflow()), panelRect_->x + panelRect_->width -
                                                               (viewport->WorkPos.x + viewport->WorkSize.x));
  ImGui::End();
  probeWindow(state, probe);
  endFrame(state);
}

void ViewerPanel::shadingSection(ViewerState& state) {
  if (!ImGui::CollapsingHeader(trId("Shading").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
  Scene& s = state.scene;
  int shading = static_cast<int>(s.shading);
  // In a comparison the sides have their own shadings (Comparison section), and G, P, F set
  // those: the scene's own is shown greyed, so nothing changes it unseen.
  ImGui::BeginDisabled(state.comparing());
  for (const ShadingName& n : kShadingNames) {
    if (n.shading != kShadingNames[0].shading) ImGui::SameLine();
    ImGui::RadioButton(tr(n.name), &shading, int(n.shading));
  }
  ImGui::EndDisabled();
  help(
      "G / P / F. Gouraud: the equation at the vertices, colours interpolated. Phong: normals "
      "interpolated, the equation per pixel. Flat: one normal per triangle. In a comparison G, P "
      "and F set the side under the pointer (both sides when it is over neither).");
  s.shading = static_cast<Shading>(shading);

  int specular = static_cast<int>(s.specularModel);
  const char* speculars[std::size(kSpecularModelNames)];
  for (std::size_t k = 0; k < std::size(kSpecularModelNames); ++k)
    speculars[k] = tr(kSpecularModelNames[k].label);
  if (ImGui::Combo(trId("specular").c_str(), &specular, speculars, int(std::size(speculars))))
    s.specularModel = static_cast<SpecularModel>(specular);
  int termIndex = 0;
  const char* termNames[std::size(kTermChoices)];
  for (std::size_t k = 0; k < std::size(kTermChoices); ++k) {
    termNames[k] = tr(kTermChoices[k].name);
    if (kTermChoices[k].mask == state.view.terms) termIndex = int(k);
  }
  if (ImGui::Combo((withShortcut("terms", Action::NextTerms) + "###terms").c_str(), &termIndex, termNames,
                   int(std::size(termNames))))
    state.view.terms = kTermChoices[termIndex].mask;
  help(
      "Which part of the equation is drawn, summed over the lights, in every shading mode: ambient "
      "(with emission and the global ambient), diffuse or specular. The three add up to all. A view "
      "option: not saved in the scene.");
  ImGui::Checkbox((withShortcut("normals as colours", Action::NormalsView) + "###normals view").c_str(),
                  &state.view.normalsView);
  help(
      "Replaces the lighting by the shading normal as a colour, RGB = N*0.5+0.5 (+x red, +y green, "
      "+z blue): a wrong normal at a pole or along the seam shows as a jump in hue.");
  ImGui::Checkbox(trId("sRGB output").c_str(), &s.srgb);
  help(
      "Encodes the final colour with the sRGB curve, as GL_FRAMEBUFFER_SRGB does. Off, like the "
      "legacy pipeline of the lab.");

  // Dragging snaps to the even values the mesh needs; a typed odd value is refused.
  subdivisionsSlider("subdivisions", s.subdivisions);
  help(
      "The (u,v) square split into N x N steps; the mesh is rebuilt at once. Even, 4 to 2048 "
      "(click the number to type one, Enter applies it).");
  ImGui::Checkbox((withShortcut("wireframe", Action::Wireframe) + "###wireframe").c_str(),
                  &state.view.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox((withShortcut("normals", Action::Normals) + "###normals").c_str(), &state.view.normals);
  ImGui::Checkbox((withShortcut("light markers", Action::LightMarkers) + "###light markers").c_str(),
                  &state.view.lightMarkers);
  sameLineIfFits(ImGui::GetFrameHeight() + ImGui::CalcTextSize(tr("animate lights")).x +
                 4 * ImGui::GetStyle().ItemInnerSpacing.x);
  ImGui::Checkbox(trId("animate lights").c_str(), &state.view.animateLights);
  help(
      "The lights orbit the egg (the only time the viewer redraws without input). A view: the scene "
      "is not changed, and the lights are back where they were when it stops.");
  colour("background", "background", s.background, state);
  colour("global ambient", "ambient", s.globalAmbient, state);
}

void ViewerPanel::shadersSection(const PanelStats& stats) {
  if (stats.shaderDirectory.empty()) return;
  if (!ImGui::CollapsingHeader(trId("Shaders").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextWrapped(tr("watching %s (checked 4 times a second)"), stats.shaderDirectory.c_str());
  if (stats.shaderLog.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kOkColour);
    ImGui::TextUnformatted(tr("compiled: the programs in use are the files there"));
    ImGui::PopStyleColor();
    return;
  }
  ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
  ImGui::TextWrapped("%s", tr("the last edit does not compile: the last good programs stay in use"));
  ImGui::PopStyleColor();
  // The log as the compiler wrote it, monospaced, its long lines wrapped (none is cut at the
  // panel's edge), scrollable.
  ImGui::BeginChild("shader log", ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 8), true);
  if (monospace_) ImGui::PushFont(monospace_);
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(stats.shaderLog.c_str());
  ImGui::PopTextWrapPos();
  if (monospace_) ImGui::PopFont();
  ImGui::EndChild();
}

void ViewerPanel::materialSection(ViewerState& state) {
  if (!ImGui::CollapsingHeader(trId("Material").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
  Material& m = state.scene.material;
  const auto& presets = materialPresets();
  const char* current = tr("custom");
  for (const MaterialPreset& p : presets)
    if (p.material == m) current = tr(p.name);
  if (ImGui::BeginCombo(trId("preset").c_str(), current)) {
    for (const MaterialPreset& p : presets)
      if (ImGui::Selectable(tr(p.name), current == tr(p.name))) {
        m = p.material;
        state.nameChange(std::string(tr("material")) + ": " + tr(p.name));
      }
    ImGui::EndCombo();
  }
  help(kMaterialPresetSource);
  lightRigCombo(state);
  colour("ambient", "material.ambient", m.ambient, state);
  colour("diffuse", "material.diffuse", m.diffuse, state);
  colour("specular", "material.specular", m.specular, state);
  colour("emission", "material.emission", m.emission, state);
  slider("shininess", "material.shininess", m.shininess, rules::kShininess.min, rules::kShininess.max, "%.1f",
         rules::kShininess, state);
}

void ViewerPanel::cameraSection(ViewerState& state) {
  if (!ImGui::CollapsingHeader(trId("Camera").c_str())) return;
  Camera& c = state.scene.camera;
  slider("azimuth##camera", "camera.azimuth", c.azimuth, -180, 180, "%.1f°", rules::kAngle, state);
  slider("elevation##camera", "camera.elevation", c.elevation, rules::kCameraElevation.min,
         rules::kCameraElevation.max, "%.1f°", rules::kCameraElevation, state);
  slider("distance##camera", "camera.distance", c.distance, rules::kCameraDistance.min,
         rules::kCameraDistance.max, "%.2f", rules::kCameraDistance, state, ImGuiSliderFlags_Logarithmic);
  slider("fov", "camera.fov", c.fov, rules::kFov.min, rules::kFov.max, "%.1f°", rules::kFov, state);
  if (ImGui::Button(withShortcut("reset camera", Action::ResetCamera).c_str())) state.resetCamera();
}

void ViewerPanel::statsSection(const PanelStats& stats) {
  if (!ImGui::CollapsingHeader(trId("Stats").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextWrapped(tr("frame: %.2f ms (drawn only when something changes)"), stats.frameMs);
  ImGui::TextWrapped(tr("triangles: %zu"), stats.triangles);
  ImGui::TextWrapped(tr("framebuffer: %d x %d, MSAA %s"), stats.framebufferWidth, stats.framebufferHeight,
                     stats.samples > 1 ? std::to_string(stats.samples).c_str() : tr("off"));
  ImGui::TextWrapped("GL_RENDERER: %s", stats.glRenderer.c_str());
  ImGui::TextWrapped("GL_VERSION: %s%s", stats.glVersion.c_str(), stats.debugContext ? tr(" (debug)") : "");
  if (!stats.font.empty()) ImGui::TextWrapped(tr("font: %s"), stats.font.c_str());
}

void ViewerPanel::controlsSection() {
  if (!ImGui::CollapsingHeader(trId("Controls").c_str())) return;
  // Two columns, the actions wrapped in theirs: nothing is cut at the panel's edge.
  if (ImGui::BeginTable("controls", 2, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("input", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableSetupColumn("action", ImGuiTableColumnFlags_WidthStretch);
    for (const Control& c : kControls) {
      if (!c.input) continue;  // a menu's item only
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      // Keys are keys in every language; the mouse's gestures are words.
      ImGui::TextUnformatted(c.command == Action::None ? tr(c.input) : c.input);
      ImGui::TableSetColumnIndex(1);
      ImGui::TextWrapped("%s", tr(c.action));
    }
    ImGui::EndTable();
  }
  ImGui::TextWrapped(
      "%s", tr("Click a slider's number (or Ctrl+click the slider) to type a value; Enter applies it."));
}

}  // namespace eggshade
