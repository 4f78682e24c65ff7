// The panel's Scene section: the scene file's path, recent files, the example scenes, Open, Save
// and the screenshot.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <filesystem>
#include <utility>

#include "app/data_paths.hpp"
#include "app/panel_widgets.hpp"
#include "app/viewer_panel.hpp"
#include "core/scene_json.hpp"

namespace eggshade {

using namespace panel;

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
  const bool enter = ImGui::InputText(
      "path", &path_, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
  if (ImGui::BeginCombo("recent", nullptr, ImGuiComboFlags_NoPreview)) {
    if (state.recentFiles().empty()) ImGui::TextDisabled("no recent files");
    for (const std::string& f : state.recentFiles())
      if (ImGui::Selectable(f.c_str())) path_ = f;
    ImGui::EndCombo();
  }
  // The example scenes open like any file; the path field then holds just the name, so that
  // Save writes a copy in the working directory rather than over the installed example.
  if (ImGui::BeginCombo("examples", nullptr, ImGuiComboFlags_NoPreview)) {
    if (ImGui::IsWindowAppearing()) examples_ = exampleScenes();  // read again at each opening
    if (examples_.empty()) ImGui::TextDisabled("no example scenes found (see man eggshade, FILES)");
    for (const std::filesystem::path& f : examples_)
      if (ImGui::Selectable(f.stem().string().c_str())) {
        openScene(state, f.string());
        if (!fileFailed_) path_ = f.filename().string();
      }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", exampleScenesDirectory().string().c_str());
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

}  // namespace eggshade
