// The panel's Scene section: the scene file's path, recent files, the example scenes, Open, Save
// and the screenshot; opening and saving with their outcome in the section and as a toast.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>

#include "app/panel/panel_widgets.hpp"
#include "app/panel/viewer_panel.hpp"
#include "app/state/controls.hpp"
#include "app/state/data_paths.hpp"
#include "app/state/messages.hpp"
#include "core/scene_json.hpp"

namespace eggshade {

using namespace panel;

void ViewerPanel::openScene(ViewerState& state, const std::string& path) {
  if (auto error = state.openFile(path)) {
    fileMessage_ = *error;  // one line: FILE: FIELD: what is allowed; the current scene stays
    fileFailed_ = true;
    showFileMessage_ = true;
    state.toasts.post(*error, ToastKind::Error);
  } else {
    path_ = path;
    fileMessage_ = std::string(tr("opened")) + " " + path;
    fileFailed_ = false;
    recentChanged_ = true;
    state.toasts.post(fileMessage_, ToastKind::Success);
  }
}

void ViewerPanel::saveScene(ViewerState& state, const std::string& path, ViewerState::SaveTarget target) {
  const bool copy = target == ViewerState::SaveTarget::LessonCopy;
  try {
    // Atomic: a failed save leaves the old file intact.
    saveSceneFile(path, copy ? state.scene : state.userScene());
    fileMessage_ = std::string(copy ? tr("saved a copy of the lesson's scene:") : tr("saved")) + " " + path;
    fileFailed_ = false;
    recentChanged_ = true;
    state.toasts.post(fileMessage_, ToastKind::Success);
    if (copy) {
      state.savedLessonCopy(path);  // the user's scene and its file stay what they were
      return;
    }
    path_ = path;
    state.setSaved(path);  // last: an action waiting for the save (quit, open) goes ahead
  } catch (const std::exception& e) {
    fileMessage_ = e.what();
    fileFailed_ = true;
    showFileMessage_ = true;
    state.toasts.post(e.what(), ToastKind::Error);
    state.saveFailed();
  }
}

void ViewerPanel::setScreenshotResult(std::string text, bool failed) {
  fileMessage_ = std::move(text);
  fileFailed_ = failed;
}

void ViewerPanel::sceneSection(ViewerState& state, bool focusPath) {
  if (focusPath) ImGui::SetNextItemOpen(true);
  if (!ImGui::CollapsingHeader(trId("Scene").c_str())) return;
  if (focusPath) ImGui::SetScrollHereY(0.2f);
  // One line, cut in the middle when long: a wrapped path would move the widgets below it when
  // the unsaved mark comes or goes, between the pointer's hover and its click.
  const char* path = state.scenePath().empty() ? tr("(built-in default)") : state.scenePath().c_str();
  const char* unsavedMark = state.unsaved() ? tr("  (unsaved changes)") : "";
  std::string line(std::snprintf(nullptr, 0, tr("file: %s%s"), path, unsavedMark) + 1, '\0');
  line.resize(
      static_cast<std::size_t>(std::snprintf(line.data(), line.size(), tr("file: %s%s"), path, unsavedMark)));
  oneLineText(line);
  if (focusPath) ImGui::SetKeyboardFocusHere();  // the path field: type a name, Enter opens it
  // AutoSelectAll: a path is usually replaced as a whole, and O then needs no Ctrl+A.
  const bool enter = ImGui::InputText(
      trId("path").c_str(), &path_, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
  help("Type a path and press Enter to open it (O focuses this field).");
  if (enter) state.requestOpen(path_);
  if (ImGui::BeginCombo(trId("recent").c_str(), tr("open a recent file"))) {
    recentMenu(state);  // one click opens
    ImGui::EndCombo();
  }
  mark("recent");
  // The example scenes open like any file (through the unsaved-changes dialog); Save then asks
  // where to write a copy rather than writing over the installed example (panel_files.cpp).
  if (ImGui::BeginCombo(trId("examples").c_str(), nullptr, ImGuiComboFlags_NoPreview)) {
    if (ImGui::IsWindowAppearing()) examples_ = exampleScenes();  // read again at each opening
    if (examples_.empty()) ImGui::TextDisabled("%s", tr("no example scenes found (see man eggshade, FILES)"));
    int k = 0;
    for (const std::filesystem::path& f : examples_) {
      ImGui::PushID(k++);
      if (plainSelectable(f.stem().string())) state.requestOpen(f.string());
      ImGui::PopID();
    }
    ImGui::EndCombo();
  }
  mark("examples");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", exampleScenesDirectory().string().c_str());
  using Kind = ViewerState::FileRequest::Kind;
  if (ImGui::Button(tr("Open..."))) state.requestFile({Kind::Browse, {}});
  // In a lesson Save is a copy of the lesson's scene (docs/viewer.md "Your scene and the lessons").
  const char* save = state.lesson() >= 0 ? tr("Save a copy of the lesson...") : tr("Save");
  sameLineIfFits(buttonWidth(save));
  if (ImGui::Button(save)) state.requestSave(false);
  sameLineIfFits(buttonWidth(tr("Save As...")));
  if (ImGui::Button(tr("Save As..."))) state.requestSave(true);
  const std::string screenshot = withShortcut("screenshot", Action::Screenshot);
  sameLineIfFits(buttonWidth(screenshot.c_str()));
  if (ImGui::Button(screenshot.c_str())) state.requestScreenshot();
  if (!fileMessage_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, fileFailed_ ? kErrorColour : kOkColour);
    ImGui::TextWrapped("%s", fileMessage_.c_str());
    ImGui::PopStyleColor();
    // A new outcome of Open or Save is scrolled into view: it may be an error to read.
    if (std::exchange(showFileMessage_, false)) ImGui::SetScrollHereY(1.0f);
  }
  if (ImGui::Button(tr("reset all to defaults"))) {
    state.resetAll();
    state.nameChange(tr("reset all"));
  }
  help(
      "The built-in default scene and view; the file on disk is not touched until you save, and Ctrl+Z "
      "takes the reset back.");
}

}  // namespace eggshade
