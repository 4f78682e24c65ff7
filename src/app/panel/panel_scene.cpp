// The panel's Scene section, the same on the desktop and in the page over the file actions
// (app/file_actions.hpp): the scene file's name, the example scenes, Open, Save and the
// screenshot; on the desktop the path field, the recent files and Save As, in the page "copy
// link". Opening and saving are the document's commands; their outcome shows here and as a toast.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <filesystem>
#include <string>
#include <utility>

#include "app/panel/panel_widgets.hpp"
#include "app/panel/viewer_panel.hpp"
#include "app/state/controls.hpp"
#include "app/state/data_paths.hpp"
#include "app/state/file_actions.hpp"
#include "app/state/messages.hpp"

namespace eggshade {

using namespace panel;

void ViewerPanel::showFileOutcome(const FileOutcome& outcome) {
  fileMessage_ = outcome.message;  // a failure: one line, FILE: FIELD: what is allowed
  fileFailed_ = outcome.failed;
  showFileMessage_ = outcome.failed;
  if (!outcome.failed && files_.paths()) recentChanged_ = true;  // the page keeps no recent files
}

void ViewerPanel::openScene(ViewerState& state, const std::string& path) {
  showFileOutcome(openDocument(state, path, files_));
  if (!fileFailed_) path_ = path;
}

void ViewerPanel::saveScene(ViewerState& state, const std::string& path, ViewerState::SaveTarget target) {
  showFileOutcome(saveDocument(state, path, target, files_));
  if (!fileFailed_ && target == ViewerState::SaveTarget::UserScene) path_ = path;
}

void ViewerPanel::setScreenshotResult(std::string text, bool failed) {
  fileMessage_ = std::move(text);
  fileFailed_ = failed;
}

void ViewerPanel::sceneSection(const PanelFrame& frame) {
  ViewerState& state = frame.state;
  if (frame.focusPath) ImGui::SetScrollHereY(0.2f);
  // One line, cut in the middle when long: a wrapped path would move the widgets below it when
  // the unsaved mark comes or goes, between the pointer's hover and its click.
  const std::string shown =
      state.scenePath().empty() ? tr("(built-in default)") : files_.shownName(state.scenePath());
  oneLineText(formatted(tr("file: %s%s"), shown.c_str(), state.unsaved() ? tr("  (unsaved changes)") : ""));
  if (files_.paths()) {
    if (frame.focusPath) ImGui::SetKeyboardFocusHere();  // the path field: type a name, Enter opens it
    // AutoSelectAll: a path is usually replaced as a whole, and O then needs no Ctrl+A.
    const bool enter =
        ImGui::InputText(trId("path").c_str(), &path_,
                         ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    helpText(formatted(tr("Type a path and press Enter to open it (%s focuses this field)."),
                       keysOf(Action::FocusPath).c_str()));
    if (enter) state.requestOpen(path_);
    if (ImGui::BeginCombo(trId("recent").c_str(), tr("open a recent file"))) {
      recentMenu(state);  // one click opens
      ImGui::EndCombo();
    }
    mark("recent");
  }
  // The example scenes open like any file, through the unsaved-changes dialog (the page embeds
  // them); Save then asks where to write a copy rather than writing over the installed example
  // (panel_files.cpp), or in the page downloads one.
  if (ImGui::BeginCombo(trId("examples").c_str(), nullptr, ImGuiComboFlags_NoPreview)) {
    if (ImGui::IsWindowAppearing()) examples_ = exampleScenes();  // read again at each opening
    if (examples_.empty())
      ImGui::TextDisabled("%s", files_.paths() ? tr("no example scenes found (see man eggshade, FILES)")
                                               : tr("no example scenes in this page"));
    int k = 0;
    for (const std::filesystem::path& f : examples_) {
      ImGui::PushID(k);
      if (plainSelectable(f.stem().string())) state.requestOpen(f.string());
      mark("examples." + std::to_string(k++));
      ImGui::PopID();
    }
    ImGui::EndCombo();
  }
  mark("examples");
  if (files_.paths() && ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", exampleScenesDirectory().string().c_str());
  if (ImGui::Button(tr("Open..."))) state.run(Action::Open);
  if (!files_.paths()) help("A scene file from your disk; or drop one on the page.");
  // In a lesson Save is a copy of the lesson's scene (docs/viewer.md "Your scene and the lessons").
  const char* save = state.lesson() >= 0 ? tr("Save a copy of the lesson...") : tr("Save");
  sameLineIfFits(buttonWidth(save));
  if (ImGui::Button(save)) state.requestSave(false);
  if (files_.paths()) {
    sameLineIfFits(buttonWidth(tr("Save As...")));
    if (ImGui::Button(tr("Save As..."))) state.requestSave(true);
  } else {
    help("Downloads the scene as a file (your browser's downloads).");
  }
  const std::string screenshot = withShortcut("screenshot", Action::Screenshot);
  sameLineIfFits(buttonWidth(screenshot.c_str()));
  if (ImGui::Button(screenshot.c_str())) state.requestScreenshot();
  if (!files_.paths()) help("Downloads what the canvas shows, panel included, as a PNG.");
  if (files_.canShare()) {
    if (ImGui::Button(tr("copy link"))) {
      fileMessage_ = files_.share(state);
      fileFailed_ = false;
    }
    help(
        "A link to this page that carries the scene (#scene=) and the comparison's view: whoever "
        "opens it sees what you see.");
  }
  if (!fileMessage_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, fileFailed_ ? kErrorColour : kOkColour);
    ImGui::TextWrapped("%s", fileMessage_.c_str());
    ImGui::PopStyleColor();
    // A new outcome of Open or Save is scrolled into view: it may be an error to read.
    if (std::exchange(showFileMessage_, false)) ImGui::SetScrollHereY(1.0f);
  }
  if (ImGui::Button(tr("reset all to defaults"))) state.run(Action::ResetAll);
  helpText(
      formatted(tr("The built-in default scene and view; the file on disk is not touched until you save, "
                   "and %s takes the reset back."),
                keysOf(Action::Undo).c_str()));
}

}  // namespace eggshade
