// The panel's layout and its smaller sections. Widgets edit the scene's doubles themselves
// (ImGuiDataType_Double; only the colour picker, which ImGui has for floats alone, works on a
// float copy) and write back only on an edit, so an untouched value is never rounded; every typed
// value goes through the scene's rules (panel_widgets).
#include "app/panel/viewer_panel.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // the active item: the window's own move handle (scrollByDrag)

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "app/panel/panel_widgets.hpp"
#include "app/state/controls.hpp"
#include "app/state/file_actions.hpp"
#include "app/state/messages.hpp"
#include "app/state/shader_watcher.hpp"
#include "app/state/viewer_presets.hpp"
#include "core/egg.hpp"

namespace eggshade {

using namespace panel;

const std::vector<ViewerPanel::Section>& ViewerPanel::sections() {
  using Frame = const PanelFrame&;
  constexpr auto opened = [](Frame) { return true; };
  constexpr auto closed = [](Frame) { return false; };
  static const std::vector<Section> table = {
      // First while --shaders is watched: a compiler log must be seen.
      {"Shaders", [](ViewerPanel& p, Frame f) { p.shadersSection(f.stats); }, opened,
       [](Frame f) { return !f.stats.shaderDirectory.empty(); }, nullptr},
      {"Lessons", [](ViewerPanel& p, Frame f) { p.lessonsSection(f.state); }, opened, nullptr, nullptr},
      {"Shading", [](ViewerPanel& p, Frame f) { p.shadingSection(f.state); }, opened, nullptr, nullptr},
      {"Comparison", [](ViewerPanel& p, Frame f) { p.comparisonSection(f.state, f.stats); },
       [](Frame f) { return f.state.comparing(); }, nullptr, nullptr},
      // Open from the start where the scene brings an equation (--equation, a scene file's).
      {"Your equation", [](ViewerPanel& p, Frame f) { p.equationSection(f.state); },
       [](Frame f) { return !f.state.scene.equation.empty(); }, nullptr, nullptr},
      {"Probe", [](ViewerPanel& p, Frame f) { p.probeSection(f.state, f.probe); }, opened, nullptr, nullptr},
      {"Material", [](ViewerPanel& p, Frame f) { p.materialSection(f.state); }, opened, nullptr, nullptr},
      {"Lights", [](ViewerPanel& p, Frame f) { p.lightsSection(f.state); }, opened, nullptr, nullptr},
      {"Camera", [](ViewerPanel& p, Frame f) { p.cameraSection(f.state); }, closed, nullptr, nullptr},
      {"Scene", [](ViewerPanel& p, Frame f) { p.sceneSection(f); }, closed, nullptr,
       [](Frame f) { return f.focusPath; }},
      {"Stats", [](ViewerPanel& p, Frame f) { p.statsSection(f.stats); }, opened, nullptr, nullptr},
      {"Controls", [](ViewerPanel& p, Frame) { p.controlsSection(); }, closed, nullptr, nullptr},
  };
  return table;
}

void ViewerPanel::build(ViewerState& state, const PanelStats& stats, const ProbeDisplay& probe,
                        const SliceDisplay& slice) {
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
    sliceWindow(state, slice);
    return endFrame(state);
  }
  if (!pathInitialised_) {
    path_ = state.scenePath().empty() ? "scene.json" : state.scenePath();
    pathInitialised_ = true;
  }
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  const bool sheet = mode == ViewerState::PanelMode::Sheet;
  bool open = true;
  if (sheet) {
    // A phone held upright: the bottom half, the whole width; its title bar folds it again.
    const float top = std::floor(viewport->WorkSize.y / 2);
    ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x, viewport->WorkPos.y + top), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(viewport->WorkSize.x, viewport->WorkSize.y - top), ImGuiCond_Always);
    ImGui::Begin("eggshade", &open,
                 ImGuiWindowFlags_MenuBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  } else {
    // Back from a sheet (the phone turned on its side), the sidebar's own place again.
    const ImGuiCond place = wasSheet_ ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
    ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + 8, viewport->WorkPos.y + 8), place);
    ImGui::SetNextWindowSize(ImVec2(360 * uiScale_, std::max(200.0f, viewport->WorkSize.y - 16)), place);
    // A sidebar as tall as the window, whatever size imgui.ini kept from an earlier (bigger)
    // window: its scroll bar then reaches every section, and it grows back with the window.
    const float height = std::max(120.0f, viewport->WorkSize.y - 16);
    ImGui::SetNextWindowSizeConstraints(ImVec2(200 * uiScale_, height), ImVec2(FLT_MAX, height));
    if (resizeBy_ != 1 && lastPanelWidth_ > 0)
      ImGui::SetNextWindowSize(ImVec2(lastPanelWidth_ * resizeBy_, height), ImGuiCond_Always);
    ImGui::Begin("eggshade", nullptr, ImGuiWindowFlags_MenuBar);
  }
  wasSheet_ = sheet;
  panelRect_ = currentWindowRect();
  if (sheet) {
    // Right after Begin the last item is the window's title bar: a tap there, or on its close
    // button, folds the sheet.
    mark("panel.sheet");
    if (!open || (ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Left))) state.foldPanel();
  } else {
    lastPanelWidth_ = float(panelRect_->width);  // the width a new UI scale starts from (not the bar's)
  }
  menuBar(state);
  if (openSections_) openAllSections(*openSections_);
  // Widgets fill the panel's width but leave room for their labels on the right.
  ImGui::PushItemWidth(-ImGui::GetFontSize() * 8.5f);
  bool focusPath = state.takeOpenFocusRequest();
  if (focusPath && !files_.paths()) {
    files_.chooseFileToOpen();  // O in the page: the browser's file chooser at once (no path field)
    focusPath = false;
  }
  const PanelFrame frame{state, stats, probe, focusPath};
  for (const Section& section : sections()) {
    if (section.shown && !section.shown(frame)) continue;
    if (section.opensNow && section.opensNow(frame)) ImGui::SetNextItemOpen(true);
    if (!ImGui::CollapsingHeader(trId(section.title).c_str(),
                                 section.startsOpen(frame) ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
      mark(std::string("section.") + section.title);
      continue;
    }
    mark(std::string("section.") + section.title);
    section.body(*this, frame);
  }
  ImGui::PopItemWidth();
  if (sheet) scrollByDrag();
  overflow_["panel"] = std::max(double(contentOverflow()), panelRect_->x + panelRect_->width -
                                                               (viewport->WorkPos.x + viewport->WorkSize.x));
  ImGui::End();
  probeWindow(state, probe);
  sliceWindow(state, slice);
  endFrame(state);
}

// A finger (or the mouse) pressed on the sheet where nothing takes it (text, the space between
// widgets) and dragged scrolls it, as a phone's pages scroll: Dear ImGui scrolls a window only by
// the wheel and its scroll bar, which is thin under a finger. A drag that began elsewhere (an
// orbit over the eggs) and a widget's own drag (a slider) do not.
void ViewerPanel::scrollByDrag() {
  // A press on a window's empty space makes its move handle the active item (even with NoMove,
  // imgui.cpp's StartMouseMovingWindow): so the press was here, on no widget.
  if (ImGui::GetActiveID() == ImGui::GetCurrentWindow()->MoveId &&
      ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0))
    ImGui::SetScrollY(ImGui::GetScrollY() - ImGui::GetIO().MouseDelta.y);
}

void ViewerPanel::shadingSection(ViewerState& state) {
  Scene& s = state.scene;
  int shading = static_cast<int>(s.shading);
  // In a comparison the sides have their own shadings (Comparison section), and G, P, F, A set
  // those: the scene's own is shown greyed, so nothing changes it unseen.
  ImGui::BeginDisabled(state.comparing());
  for (const ShadingName& n : kShadingNames) {
    // Four in a row do not fit a narrow panel in Polish: the next one wraps when it would not fit.
    if (n.shading != kShadingNames[0].shading)
      sameLineIfFits(ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
                     ImGui::CalcTextSize(tr(n.name)).x);
    ImGui::RadioButton(tr(n.name), &shading, int(n.shading));
  }
  ImGui::EndDisabled();
  const std::string g = keysOf(Action::Gouraud), p = keysOf(Action::Phong), f = keysOf(Action::Flat),
                    a = keysOf(Action::Analytic);
  helpText(formatted(tr("%s / %s / %s / %s. Gouraud: the equation at the vertices, colours interpolated. "
                        "Phong: normals interpolated, the equation per pixel. Flat: one normal per triangle. "
                        "Analytic: Phong with the egg's exact normal at each pixel, so what is left of the "
                        "error is the flat facets'. In a comparison %s, %s, %s and %s set the side under the "
                        "pointer (both sides when it is over neither)."),
                     g.c_str(), p.c_str(), f.c_str(), a.c_str(), g.c_str(), p.c_str(), f.c_str(), a.c_str()));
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
    if (kTermChoices[k].mask == state.view.comparison.terms) termIndex = int(k);
  }
  if (ImGui::Combo((withShortcut("terms", Action::NextTerms) + "###terms").c_str(), &termIndex, termNames,
                   int(std::size(termNames))))
    state.view.comparison.terms = kTermChoices[termIndex].mask;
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
  helpText(
      formatted(tr("The (u,v) square split into N x N steps; the mesh is rebuilt at once. Even, %d to %d "
                   "(click the number to type one, Enter applies it)."),
                kMinSubdivisions, kMaxSubdivisions));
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
  colour("background", "background", s.background);
  colour("global ambient", "ambient", s.globalAmbient);
}

void ViewerPanel::shadersSection(const PanelStats& stats) {
  ImGui::TextWrapped(tr("watching %s (checked %d times a second)"), stats.shaderDirectory.c_str(),
                     static_cast<int>(1 / ShaderWatcher::kPollSeconds + 0.5));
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
  Material& m = state.scene.material;
  const auto& presets = materialPresets();
  const char* current = tr("custom");
  for (const MaterialPreset& p : presets)
    if (p.material == m) current = tr(p.name);
  if (ImGui::BeginCombo(trId("preset").c_str(), current)) {
    for (const MaterialPreset& p : presets)
      if (ImGui::Selectable(tr(p.name), current == tr(p.name))) applyMaterialPreset(state, p);
    ImGui::EndCombo();
  }
  help(kMaterialPresetSource);
  lightRigCombo(state);
  colour("ambient", "material.ambient", m.ambient);
  colour("diffuse", "material.diffuse", m.diffuse);
  colour("specular", "material.specular", m.specular);
  colour("emission", "material.emission", m.emission);
  slider("shininess", "material.shininess", m.shininess, rules::kShininess.min, rules::kShininess.max, "%.1f",
         rules::kShininess);
}

void ViewerPanel::cameraSection(ViewerState& state) {
  Camera& c = state.scene.camera;
  slider("azimuth##camera", "camera.azimuth", c.azimuth, -180, 180, "%.1f°", rules::kAngle);
  slider("elevation##camera", "camera.elevation", c.elevation, rules::kCameraElevation.min,
         rules::kCameraElevation.max, "%.1f°", rules::kCameraElevation);
  slider("distance##camera", "camera.distance", c.distance, rules::kCameraDistance.min,
         rules::kCameraDistance.max, "%.2f", rules::kCameraDistance, ImGuiSliderFlags_Logarithmic);
  slider("fov", "camera.fov", c.fov, rules::kFov.min, rules::kFov.max, "%.1f°", rules::kFov);
  if (ImGui::Button(withShortcut("reset camera", Action::ResetCamera).c_str())) state.resetCamera();
}

void ViewerPanel::statsSection(const PanelStats& stats) {
  ImGui::TextWrapped(tr("frame: %.2f ms (drawn only when something changes)"), stats.frameMs);
  ImGui::TextWrapped(tr("triangles: %zu"), stats.triangles);
  ImGui::TextWrapped(tr("framebuffer: %d x %d, MSAA %s"), stats.framebufferWidth, stats.framebufferHeight,
                     stats.samples > 1 ? std::to_string(stats.samples).c_str() : tr("off"));
  ImGui::TextWrapped("GL_RENDERER: %s", stats.glRenderer.c_str());
  ImGui::TextWrapped("GL_VERSION: %s%s", stats.glVersion.c_str(), stats.debugContext ? tr(" (debug)") : "");
  if (!stats.font.empty()) ImGui::TextWrapped(tr("font: %s"), stats.font.c_str());
}

void ViewerPanel::controlsSection() {
  // Two columns, the actions wrapped in theirs: nothing is cut at the panel's edge.
  if (ImGui::BeginTable("controls", 2, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("input", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableSetupColumn("action", ImGuiTableColumnFlags_WidthStretch);
    for (const Control& c : kControls) {
      const std::string keys = inputText(c);
      if (keys.empty() || !offered(c.command)) continue;  // a menu's item only, or not here
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      // Keys are keys in every language; the mouse's gestures are words.
      ImGui::TextUnformatted(c.gesture ? tr(c.gesture) : keys.c_str());
      ImGui::TableSetColumnIndex(1);
      ImGui::TextWrapped("%s", tr(c.action));
    }
    ImGui::EndTable();
  }
  ImGui::TextWrapped(
      "%s", tr("Click a slider's number (or Ctrl+click the slider) to type a value; Enter applies it."));
}

}  // namespace eggshade
