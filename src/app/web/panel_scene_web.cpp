// The panel's Scene section in the browser, where panel_scene.cpp's paths mean nothing: a scene
// file is chosen on the user's disk (or dropped on the page; app/web/web_main.cpp opens it), saved as
// a download, and shared as a link that carries it (#scene=). The browser build compiles this
// file instead of panel_scene.cpp (cmake/Web.cmake).
#include <imgui.h>

#include <filesystem>
#include <utility>

#include "app/cli/page_options.hpp"
#include "app/panel/panel_widgets.hpp"
#include "app/panel/viewer_panel.hpp"
#include "app/state/controls.hpp"
#include "app/state/data_paths.hpp"
#include "app/state/messages.hpp"
#include "core/scene_json.hpp"
#include "platform/browser_page.hpp"
#include "platform/user_files.hpp"

namespace eggshade {

using namespace panel;

namespace {

std::string baseName(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

LinkView linkView(const ViewOptions& view) {
  LinkView link;
  link.termMask = view.terms;
  link.layout = view.layout;
  link.left = view.left;
  link.right = view.right;
  link.diffGain = view.diffGain;
  link.language = languageCode(view.language);
  return link;
}

}  // namespace

void ViewerPanel::openScene(ViewerState& state, const std::string& path) {
  if (auto error = state.openFile(path)) {
    fileMessage_ = *error;  // one line: FILE: FIELD: what is allowed; the current scene stays
    fileFailed_ = true;
  } else {
    fileMessage_ = "opened " + baseName(path);
    fileFailed_ = false;
  }
}

void ViewerPanel::saveScene(ViewerState& state, const std::string& path, ViewerState::SaveTarget target) {
  const bool copy = target == ViewerState::SaveTarget::LessonCopy;
  try {
    // Into the page's memory, then handed over as a download.
    saveSceneFile(path, copy ? state.scene : state.userScene());
    fileMessage_ = "saved to " + handOverUserFile(path);
    if (!copy) state.setSaved(path);
    fileFailed_ = false;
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
  // O: the file chooser at once (the key press lets the page open it).
  if (focusPath) browser::chooseFile();
  if (!ImGui::CollapsingHeader(trId("Scene").c_str())) return;
  const std::string name = state.scenePath().empty() ? "scene.json" : baseName(state.scenePath());
  ImGui::TextWrapped(tr("file: %s%s"), state.scenePath().empty() ? tr("(built-in default)") : name.c_str(),
                     state.unsaved() ? tr("  (unsaved changes)") : "");
  // The example scenes are part of the page (cmake/Web.cmake embeds them); Save downloads a copy.
  if (ImGui::BeginCombo(trId("examples").c_str(), nullptr, ImGuiComboFlags_NoPreview)) {
    if (ImGui::IsWindowAppearing()) examples_ = exampleScenes();
    if (examples_.empty()) ImGui::TextDisabled("%s", tr("no example scenes in this page"));
    for (const std::filesystem::path& f : examples_)
      if (ImGui::Selectable(f.stem().string().c_str())) openScene(state, f.string());
    ImGui::EndCombo();
  }
  if (ImGui::Button(tr("open... (O)"))) browser::chooseFile();
  help("A scene file from your disk; or drop one on the page.");
  ImGui::SameLine();
  if (ImGui::Button(tr("save")))
    saveScene(state, name,
              state.lesson() >= 0 ? ViewerState::SaveTarget::LessonCopy : ViewerState::SaveTarget::UserScene);
  help("Downloads the scene as a file (your browser's downloads).");
  ImGui::SameLine();
  if (ImGui::Button(withShortcut("screenshot", Action::Screenshot).c_str())) state.requestScreenshot();
  help("Downloads what the canvas shows, panel included, as a PNG.");
  if (ImGui::Button(tr("copy link"))) {
    browser::shareLink(pageLink(browser::pageAddress(), state.scene, linkView(state.view)));
    fileMessage_ = tr("the link is under the page (and on the clipboard where the browser allows)");
    fileFailed_ = false;
  }
  help(
      "A link to this page that carries the scene (#scene=) and the comparison's view: whoever "
      "opens it sees what you see.");
  if (!fileMessage_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, fileFailed_ ? kErrorColour : kOkColour);
    ImGui::TextWrapped("%s", fileMessage_.c_str());
    ImGui::PopStyleColor();
  }
  if (ImGui::Button(tr("reset all to defaults"))) state.resetAll();
  help("The built-in default scene and view.");
}

}  // namespace eggshade
