// The panel's menu bar (File, Edit, View: every command with its shortcut, so they can be found
// without the README), the UI scale's effect on the windows, and the names of what was drawn
// where (for the window tests).
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "app/panel_widgets.hpp"
#include "app/viewer_panel.hpp"

namespace eggshade {

using namespace panel;

namespace {

// The sections' headers, for View > Expand all (their open state is kept under their ids; the
// Lessons section's header is in the lessons' language, app/lessons.cpp).
constexpr const char* kSections[] = {"Shaders",  "Lessons", "Lekcje", "Shading", "Comparison", "Probe",
                                     "Material", "Lights",  "Camera", "Scene",   "Stats",      "Controls"};

// Where the menu title `label` is about to be drawn in the menu bar: BeginMenu makes a popup
// window the last item when it is open, so the rectangle is taken before.
ScreenRect nextMenuTitle(const char* label) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const ImGuiStyle& style = ImGui::GetStyle();
  return {at.x, at.y, ImGui::CalcTextSize(label).x + style.ItemSpacing.x * 2, ImGui::GetFrameHeight()};
}

}  // namespace

void ViewerPanel::mark(const std::string& name) {
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  widgets_[name] = {lo.x, lo.y, hi.x - lo.x, hi.y - lo.y};
}

void ViewerPanel::markNext(const std::string& name, float width) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  widgets_[name] = {at.x, at.y, width, ImGui::GetFrameHeight()};
}

void ViewerPanel::setUiScale(float uiScale) {
  resizeBy_ = uiScale / uiScale_;
  uiScale_ = uiScale;
}

void ViewerPanel::openAllSections(bool open) {
  ImGuiStorage* storage = ImGui::GetStateStorage();
  for (const char* section : kSections) storage->SetInt(ImGui::GetID(section), open ? 1 : 0);
  for (int i = 0; i < kMaxLights; ++i) {
    ImGui::PushID(i);
    storage->SetInt(ImGui::GetID("light"), open ? 1 : 0);
    ImGui::PopID();
  }
  openSections_.reset();
}

void ViewerPanel::menuBar(ViewerState& state) {
  if (!ImGui::BeginMenuBar()) return;
  using Kind = ViewerState::FileRequest::Kind;
  ScreenRect title = nextMenuTitle("File");
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) state.requestFile({Kind::Browse, {}});
    mark("menu.open");
    const ScreenRect recent{ImGui::GetCursorScreenPos().x, ImGui::GetCursorScreenPos().y,
                            ImGui::GetContentRegionAvail().x, ImGui::GetFrameHeight()};
    if (ImGui::BeginMenu("Open Recent", !state.recentFiles().empty())) {
      recentMenu(state);
      ImGui::EndMenu();
    }
    widgets_["menu.recent"] = recent;
    ImGui::Separator();
    // In a lesson: a copy of the lesson's scene, under a new name (README "Your scene and the lessons").
    if (ImGui::MenuItem(state.lesson() >= 0 ? "Save a copy of the lesson..." : "Save", "Ctrl+S"))
      state.requestSave(false);
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) state.requestSave(true);
    ImGui::Separator();
    if (ImGui::MenuItem("Screenshot", "F12")) state.requestScreenshot();
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) state.requestClose();
    mark("menu.quit");
    ImGui::EndMenu();
  }
  widgets_["menu.file"] = title;
  title = nextMenuTitle("Edit");
  if (ImGui::BeginMenu("Edit")) {
    const UndoHistory& h = state.history();
    const std::string undo = h.canUndo() ? "Undo " + h.undoName() : "Undo";
    const std::string redo = h.canRedo() ? "Redo " + h.redoName() : "Redo";
    if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, h.canUndo())) state.undo();
    if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, h.canRedo())) state.redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Reset camera", "R")) state.resetCamera();
    if (ImGui::MenuItem("Reset lights", "Shift+R")) state.resetLights();
    if (ImGui::MenuItem("Reset all to defaults")) {
      state.resetAll();
      state.nameChange("reset all");
    }
    ImGui::EndMenu();
  }
  widgets_["menu.edit"] = title;
  title = nextMenuTitle("View");
  if (ImGui::BeginMenu("View")) {
    ViewOptions& v = state.view;
    ImGui::MenuItem("Panel", "H", &v.panelVisible);
    ImGui::MenuItem("Wireframe", "W", &v.wireframe);
    ImGui::MenuItem("Normals", "N", &v.normals);
    ImGui::MenuItem("Light markers", "L", &v.lightMarkers);
    ImGui::MenuItem("Normals as colours", "V", &v.normalsView);
    ImGui::MenuItem("Animate lights", nullptr, &v.animateLights);
    ImGui::Separator();
    char scale[48];
    std::snprintf(scale, sizeof scale, "UI scale: %d %%", static_cast<int>(std::lround(uiScale_ * 100)));
    ImGui::TextDisabled("%s", scale);
    if (ImGui::MenuItem("Bigger", "Ctrl+=")) state.requestUiScale(+1);
    if (ImGui::MenuItem("Smaller", "Ctrl+-")) state.requestUiScale(-1);
    if (ImGui::MenuItem("Normal size", "Ctrl+0")) state.requestUiScale(0);
    ImGui::Separator();
    if (ImGui::MenuItem("Expand all sections")) openSections_ = true;
    mark("menu.expand_all");
    if (ImGui::MenuItem("Collapse all sections")) openSections_ = false;
    ImGui::EndMenu();
  }
  widgets_["menu.view"] = title;
  ImGui::EndMenuBar();
}

}  // namespace eggshade
