// The panel's menu bar (File, Edit, View: every command with its shortcut, so they can be found
// without the README), the UI scale's effect on the windows, and the names of what was drawn
// where (for the window tests).
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "app/messages.hpp"
#include "app/panel_widgets.hpp"
#include "app/viewer_panel.hpp"

namespace eggshade {

using namespace panel;

namespace {

// The sections' headers, for View > Expand all (their open state is kept under their ids,
// "###Shading" whatever the language: trId).
constexpr const char* kSections[] = {"Shaders", "Lessons", "Shading", "Comparison", "Probe", "Material",
                                     "Lights",  "Camera",  "Scene",   "Stats",      "Controls"};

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
  for (const char* section : kSections) storage->SetInt(ImGui::GetID(trId(section).c_str()), open ? 1 : 0);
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
  ScreenRect title = nextMenuTitle(tr("File"));
  if (ImGui::BeginMenu(tr("File"))) {
    if (ImGui::MenuItem(tr("Open..."), "Ctrl+O")) state.requestFile({Kind::Browse, {}});
    mark("menu.open");
    const ScreenRect recent{ImGui::GetCursorScreenPos().x, ImGui::GetCursorScreenPos().y,
                            ImGui::GetContentRegionAvail().x, ImGui::GetFrameHeight()};
    if (ImGui::BeginMenu(tr("Open Recent"), !state.recentFiles().empty())) {
      recentMenu(state);
      ImGui::EndMenu();
    }
    widgets_["menu.recent"] = recent;
    ImGui::Separator();
    if (ImGui::MenuItem(tr("Save"), "Ctrl+S"))
      state.requestFile({state.scenePath().empty() ? Kind::SaveAs : Kind::Save, {}});
    if (ImGui::MenuItem(tr("Save As..."), "Ctrl+Shift+S")) state.requestFile({Kind::SaveAs, {}});
    ImGui::Separator();
    if (ImGui::MenuItem(tr("Screenshot"), "F12")) state.requestScreenshot();
    ImGui::Separator();
    if (ImGui::MenuItem(tr("Quit"), "Esc")) state.requestClose();
    ImGui::EndMenu();
  }
  widgets_["menu.file"] = title;
  title = nextMenuTitle(tr("Edit"));
  if (ImGui::BeginMenu(tr("Edit"))) {
    const UndoHistory& h = state.history();
    const std::string undo = h.canUndo() ? std::string(tr("Undo")) + " " + h.undoName() : tr("Undo");
    const std::string redo = h.canRedo() ? std::string(tr("Redo")) + " " + h.redoName() : tr("Redo");
    if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, h.canUndo())) state.undo();
    if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, h.canRedo())) state.redo();
    ImGui::Separator();
    if (ImGui::MenuItem(tr("Reset camera"), "R")) state.resetCamera();
    if (ImGui::MenuItem(tr("Reset lights"), "Shift+R")) state.resetLights();
    if (ImGui::MenuItem(tr("Reset all to defaults"))) {
      state.resetAll();
      state.nameChange(tr("reset all"));
    }
    ImGui::EndMenu();
  }
  widgets_["menu.edit"] = title;
  title = nextMenuTitle(tr("View"));
  if (ImGui::BeginMenu(tr("View"))) {
    ViewOptions& v = state.view;
    ImGui::MenuItem(tr("Panel"), "H", &v.panelVisible);
    ImGui::MenuItem(tr("Wireframe"), "W", &v.wireframe);
    ImGui::MenuItem(tr("Normals"), "N", &v.normals);
    ImGui::MenuItem(tr("Light markers"), "L", &v.lightMarkers);
    ImGui::MenuItem(tr("Normals as colours"), "V", &v.normalsView);
    ImGui::MenuItem(tr("Animate lights"), nullptr, &v.animateLights);
    ImGui::Separator();
    char scale[48];
    std::snprintf(scale, sizeof scale, tr("UI scale: %d %%"), static_cast<int>(std::lround(uiScale_ * 100)));
    ImGui::TextDisabled("%s", scale);
    if (ImGui::MenuItem(tr("Bigger"), "Ctrl+=")) state.requestUiScale(+1);
    if (ImGui::MenuItem(tr("Smaller"), "Ctrl+-")) state.requestUiScale(-1);
    if (ImGui::MenuItem(tr("Normal size"), "Ctrl+0")) state.requestUiScale(0);
    ImGui::Separator();
    if (ImGui::MenuItem(tr("Expand all sections"))) openSections_ = true;
    mark("menu.expand_all");
    if (ImGui::MenuItem(tr("Collapse all sections"))) openSections_ = false;
    ImGui::EndMenu();
  }
  widgets_["menu.view"] = title;
  ImGui::EndMenuBar();
}

}  // namespace eggshade
