// Files from the panel: the state's requests (Ctrl+S, Ctrl+Shift+S, Ctrl+O, a dropped or recent
// file), the recent files, and the in-window file browser (folders and scene files, by keyboard
// and mouse; Save asks before replacing a file).
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>

#include "app/panel/panel_widgets.hpp"
#include "app/panel/viewer_panel.hpp"
#include "app/state/animation_export.hpp"
#include "app/state/data_paths.hpp"
#include "app/state/file_actions.hpp"
#include "app/state/messages.hpp"
#include "core/ascii_case.hpp"
#include "core/scene_json.hpp"
#include "core/terminal_text.hpp"

namespace eggshade {

using namespace panel;

namespace {

namespace fs = std::filesystem;

constexpr const char* kBrowserPopup = "###file browser";

bool keyPressed(ImGuiKey key) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key)); }

// Whether `path` is one of the installed example scenes (app/state/data_paths.hpp): Save does not write
// over it, it asks where to put a copy.
bool isExampleScene(const std::string& path) {
  const fs::path examples = exampleScenesDirectory();
  if (path.empty() || examples.empty()) return false;
  std::error_code error;
  const fs::path folder = fs::weakly_canonical(fs::absolute(path, error).parent_path(), error);
  return !error && folder == fs::weakly_canonical(examples, error) && !error;
}

// Whether `chosen` names the user's scene file `scenePath` (however either is spelled).
bool isUserSceneFile(const std::string& chosen, const std::string& scenePath) {
  if (scenePath.empty()) return false;
  std::error_code error;
  const fs::path a = fs::weakly_canonical(fs::absolute(chosen, error), error);
  const fs::path b = fs::weakly_canonical(fs::absolute(scenePath, error), error);
  return a == b;
}

// Where the browser starts: the scene file's folder (the working directory for an example
// scene), else the working directory.
std::string startFolder(const std::string& scenePath) {
  std::error_code error;
  if (!scenePath.empty() && !isExampleScene(scenePath)) {
    const fs::path folder = fs::absolute(scenePath, error).parent_path();
    if (!error && fs::is_directory(folder, error)) return folder.string();
  }
  const fs::path cwd = fs::current_path(error);
  return error ? std::string(".") : cwd.string();
}

// Why the browser's choice `path` cannot be opened (empty when it can): the scene reader's own
// message (FILE: what is wrong), so a mistyped name or a broken file is said in the dialog.
std::string openProblem(const std::string& path) {
  try {
    loadSceneFile(path);
    return {};
  } catch (const std::exception& e) {
    return e.what();
  }
}

// Why nothing can be saved as `path` for what the browser knows: a folder that is not there.
// (A write that fails later is said by the save, as for Ctrl+S.)
std::string folderProblem(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path();
  std::error_code error;
  if (fs::is_directory(folder, error)) return {};
  return terminalSafe(folder.string(), kQuotedPathBytes) + tr(": cannot save there: ") +
         (error                       ? error.message()
          : fs::exists(folder, error) ? tr("not a directory")
                                      : std::strerror(ENOENT));
}

// Why a Save to `path` cannot be done: a name that is only ".json", or its folder.
std::string saveProblem(const std::string& path) {
  const std::string name = fs::path(path).filename().string();
  if (asciiLowercase(name) == ".json")
    return terminalSafe(path, kQuotedPathBytes) + tr(": a file name needs a name before .json");
  return folderProblem(path);
}

// Why the export's file cannot be `path` (panel_export.cpp): its name (the extension decides the
// format, app/state/animation_export.hpp), then its folder, said inside the browser as a Save's are.
std::string exportFileProblem(const std::string& path) {
  if (std::optional<std::string> problem = animationFileProblem(path)) return *problem;
  return folderProblem(path);
}

}  // namespace

void ViewerPanel::fileRequests(ViewerState& state) {
  using Kind = ViewerState::FileRequest::Kind;
  const std::optional<ViewerState::FileRequest> request = state.takeFileRequest();
  if (!request) return;
  if (request->kind == Kind::Open) return openScene(state, request->path);
  if (!files_.paths()) {
    // The page: the browser's chooser opens a file, a save is a download under the scene's name.
    if (request->kind == Kind::Browse) return files_.chooseFileToOpen();
    return saveScene(state, proposedSaveName(state, request->target), request->target);
  }
  browserSaves_ = request->target;
  const bool copy = request->target == ViewerState::SaveTarget::LessonCopy;
  if (request->kind == Kind::Save && !copy && !state.scenePath().empty() &&
      !isExampleScene(state.scenePath()))
    return saveScene(state, state.scenePath(), request->target);
  // Save As, a Save of a scene with no file yet (or of an example scene), a lesson's copy (under
  // a new name), Open...: the browser.
  const bool save = request->kind != Kind::Browse;
  const std::string name = save ? proposedSaveName(state, request->target) : std::string();
  // Where it was last used, as a desktop file chooser reopens; the first time, by the scene file.
  std::error_code error;
  const bool lastStill = !lastBrowserFolder_.empty() && fs::is_directory(lastBrowserFolder_, error);
  browser_.start(save ? FileBrowser::Mode::Save : FileBrowser::Mode::Open,
                 lastStill ? lastBrowserFolder_ : startFolder(state.scenePath()), name);
  browserOpen_ = browserSelectName_ = true;
  browserFocus_.ask();  // a proposed name is replaced by typing
  browserError_.clear();
  overwrite_.clear();
}

void ViewerPanel::recentMenu(ViewerState& state) {
  if (state.recentFiles().empty()) ImGui::TextDisabled("%s", tr("no recent files"));
  int k = 0;
  for (const std::string& f : state.recentFiles()) {
    std::error_code error;
    const bool exists = fs::is_regular_file(f, error);
    ImGui::PushID(k);
    // The name first (what one looks for), the folder after it, dimmed.
    // Drawn as plain text: a name with "##" in it is shown whole (docs/robustness.md).
    if (plainSelectable(fs::path(f).filename().string(), false, exists ? 0 : ImGuiSelectableFlags_Disabled))
      state.requestOpen(f);
    mark("recent." + std::to_string(k));
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("%s%s", f.c_str(), exists ? "" : tr("\n(no longer there)"));
    ImGui::SameLine();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextUnformatted(fs::path(f).parent_path().c_str());
    ImGui::PopStyleColor();
    ImGui::PopID();
    ++k;
  }
}

void ViewerPanel::fileBrowser(ViewerState& state) {
  if (browserOpen_ && !ImGui::IsPopupOpen(kBrowserPopup)) ImGui::OpenPopup(kBrowserPopup);
  const bool saving = browser_.mode() == FileBrowser::Mode::Save;
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  const ImVec2 size(std::min(viewport->WorkSize.x - 32, 640 * uiScale_),
                    std::min(viewport->WorkSize.y - 32, 480 * uiScale_));
  ImGui::SetNextWindowSize(size, ImGuiCond_Appearing);
  centreNextWindow(ImGuiCond_Appearing);
  // Exporting an animation (panel_export.cpp): the browser names its file, then the dialog is back.
  const bool animation = browser_.files() == BrowserFiles::Animations;
  const bool copy = !animation && browserSaves_ == ViewerState::SaveTarget::LessonCopy;
  const std::string title =
      std::string(!saving               ? tr("Open scene")
                  : animation           ? tr("Export the animation to")
                  : copy                ? tr("Save a copy of the lesson's scene")
                  : state.lesson() >= 0 ? tr("Save your own scene (the one before the lesson)")
                                        : tr("Save scene as")) +
      kBrowserPopup;
  if (!ImGui::BeginPopupModal(title.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) return;
  if (!browserOpen_) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  dialogRect_ = currentWindowRect();
  widgets_["browser"] = *dialogRect_;
  std::optional<std::string> chosen;
  bool cancel = false;
  // The folder, and ways out of it.
  if (ImGui::Button(tr("Up"))) browser_.up();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("the parent folder (Backspace)"));
  sameLineIfFits(buttonWidth(tr("Home")));
  if (ImGui::Button(tr("Home")))
    if (const char* home = std::getenv("HOME")) browser_.enter(home);
  sameLineIfFits(buttonWidth(tr("Working folder")));
  if (ImGui::Button(tr("Working folder"))) browser_.enter(startFolder({}));
  sameLineIfFits(buttonWidth(tr("Examples")));
  const fs::path examples = exampleScenesDirectory();
  ImGui::BeginDisabled(examples.empty());
  if (ImGui::Button(tr("Examples"))) browser_.enter(examples.string());
  ImGui::EndDisabled();
  mark("browser.examples");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("%s", examples.empty() ? tr("no example scenes installed") : examples.c_str());
  oneLineText(browser_.folder());
  if (browser_.omitted() > 0) {  // a huge folder: said above the list, where it is seen
    ImGui::TextDisabled(tr("only the first %zu entries are listed (%zu more): type a name to open another"),
                        kMaxListedEntries, browser_.omitted());
    mark("browser.omitted");
  }
  // The list: folders first, then scene files. Up/Down select, Enter or a double-click opens.
  const int notes = (browserError_.empty() ? 0 : 2) + (overwrite_.empty() ? 0 : 3);  // lines below the name
  const float footer = ImGui::GetFrameHeightWithSpacing() + ImGui::GetTextLineHeightWithSpacing() * notes;
  ImGui::BeginChild("entries", ImVec2(0, -footer), true);
  if (!browser_.listError().empty()) refuse(browser_.listError());
  if (browser_.entries().empty() && browser_.listError().empty())
    ImGui::TextDisabled(
        "%s", animation ? tr("no folders or animation files here") : tr("no folders or scene files here"));
  // Only the rows in view are drawn (ImGuiListClipper): a folder of 50,000 files costs what one
  // of 20 does, idle or under the pointer. The selected row is drawn too when a key moved it, to
  // scroll it into view.
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(browser_.entries().size()));
  const bool scrollToSelected = std::exchange(browserScroll_, false) && browser_.selected() >= 0;
  if (scrollToSelected) clipper.ForceDisplayRangeByIndices(browser_.selected(), browser_.selected() + 1);
  while (clipper.Step()) {
    for (int k = clipper.DisplayStart; k < clipper.DisplayEnd; ++k) {
      const BrowserEntry& e = browser_.entries()[static_cast<std::size_t>(k)];
      const std::string text = e.folder ? e.name + "/" : e.name;
      ImGui::PushID(k);
      if (plainSelectable(text, browser_.selected() == k, ImGuiSelectableFlags_AllowDoubleClick)) {
        browser_.select(k);
        if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) chosen = browser_.accept(true);
      }
      if (scrollToSelected && browser_.selected() == k) ImGui::SetScrollHereY();
      mark("browser." + text);
      ImGui::PopID();
    }
  }
  ImGui::EndChild();
  // The name: typed, or filled in by the selection. Enter chooses it. Back in it after a refused
  // name, the whole name is selected: typing replaces it.
  browserFocus_.beforeField();
  const char* accept = saving ? tr("Save") : tr("Open");
  ImGui::SetNextItemWidth(-buttonWidth(accept) - buttonWidth(tr("Cancel")) - ImGui::GetFontSize() * 4);
  // AutoSelectAll only then: a click into the field otherwise places the cursor, as usual.
  const bool typedEnter = ImGui::InputTextWithHint(
      trId("name").c_str(), saving ? tr("file name") : tr("a file name or path"), &browser_.name,
      ImGuiInputTextFlags_EnterReturnsTrue | (browserSelectName_ ? ImGuiInputTextFlags_AutoSelectAll : 0));
  mark("browser.name");
  browserFocus_.afterField();
  if (ImGui::IsItemActive()) {
    browserSelectName_ = false;   // selected as it became active; edited freely from now on
    mark("browser.name.active");  // the window tests type once it has the keyboard
  }
  const bool typing = ImGui::IsItemActive();
  if (typedEnter) chosen = browser_.accept(false);
  if (!typing && !typedEnter) {
    const int step = keyPressed(ImGuiKey_DownArrow) ? +1 : keyPressed(ImGuiKey_UpArrow) ? -1 : 0;
    if (step != 0) {
      browser_.moveSelection(step);
      browserScroll_ = true;
    }
    if (keyPressed(ImGuiKey_Backspace)) browser_.up();
    if (keyPressed(ImGuiKey_Enter) || keyPressed(ImGuiKey_KeyPadEnter)) chosen = browser_.accept(true);
  } else if (typing && (keyPressed(ImGuiKey_DownArrow) || keyPressed(ImGuiKey_UpArrow))) {
    browser_.moveSelection(keyPressed(ImGuiKey_DownArrow) ? +1 : -1);
    browserScroll_ = true;
  }
  ImGui::SameLine();
  if (ImGui::Button(accept)) chosen = browser_.accept(false);
  mark("browser.accept");
  ImGui::SameLine();
  if (ImGui::Button(tr("Cancel"))) cancel = true;
  mark("browser.cancel");
  if (!browserError_.empty()) {
    refuse(browserError_);
    mark("browser.error");
  }
  // A name that cannot be opened or saved is said here, the dialog staying open to correct it
  // (a mistyped name), rather than after it closed.
  if (chosen) {
    browserError_ = animation ? exportFileProblem(*chosen)
                    : saving  ? saveProblem(*chosen)
                              : openProblem(*chosen);
    if (!browserError_.empty()) {
      chosen.reset();
      overwrite_.clear();
      browserSelectName_ = true;
      browserFocus_.ask();  // back in the name field, to correct it
    }
  }
  // A lesson's copy never goes over the user's own scene file (docs/viewer.md "Your scene and the lessons").
  if (chosen && saving && copy && isUserSceneFile(*chosen, state.scenePath())) {
    browserError_ = fs::path(*chosen).filename().string() + " " +
                    tr("is your own scene (leaving the lesson brings it back): choose another name for the "
                       "lesson's copy");
    overwrite_.clear();
    chosen.reset();
  }
  // Save over an existing file only when asked to.
  if (chosen && saving) {
    std::error_code error;
    if (fs::exists(*chosen, error) && overwrite_ != *chosen) {
      overwrite_ = *chosen;
      chosen.reset();
    }
  }
  if (!overwrite_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kNoticeColour);
    ImGui::TextWrapped(tr("%s exists: replace it?"), fs::path(overwrite_).filename().c_str());
    ImGui::PopStyleColor();
    if (ImGui::Button(tr("Replace"))) chosen = overwrite_;
    mark("browser.replace");
    ImGui::SameLine();
    if (ImGui::Button(tr("Keep it"))) overwrite_.clear();
  }
  overflow_["browser"] = contentOverflow();
  if (cancel || chosen) lastBrowserFolder_ = browser_.folder();
  if (cancel) {
    browserOpen_ = false;
    ImGui::CloseCurrentPopup();
    if (animation)
      exportOpen_ = true;  // back to the export dialog, its file as it was
    else if (saving)
      state.saveFailed();  // a quit waiting for this Save As does not happen
  } else if (chosen) {
    browserOpen_ = false;
    ImGui::CloseCurrentPopup();
    if (animation) {
      exportSettings_.path = *chosen;
      openExportDialog();
    } else if (saving)
      saveScene(state, *chosen, browserSaves_);
    else
      state.requestOpen(*chosen);  // through the unsaved-changes dialog when needed
  }
  ImGui::EndPopup();
}

}  // namespace eggshade
