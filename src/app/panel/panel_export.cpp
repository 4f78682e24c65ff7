// File > Export animation's dialog (docs/viewer.md "Exporting an animation"): the choices of
// `render --animate` (kind, frames, frames per second, size; the layout on screen), the file
// chosen in the file browser, and while the loop draws the frames a progress bar with Cancel.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/panel/panel_widgets.hpp"
#include "app/panel/viewer_panel.hpp"
#include "app/state/messages.hpp"
#include "core/name_table.hpp"

namespace eggshade {

using namespace panel;

namespace {

namespace fs = std::filesystem;

constexpr const char* kExportPopup = "###export animation";

// The kinds as the dialog offers them: `render --animate`'s names, with what each one moves.
struct KindChoice {
  AnimationKind kind;
  const char* label;  // English (tr)
};
constexpr KindChoice kKindChoices[] = {
    {AnimationKind::Turntable, "turntable: the camera orbits once"},
    {AnimationKind::Lights, "lights: the lights sweep 45 degrees each way"},
    {AnimationKind::Subdivisions, "subdivisions: N goes 4-64 and back"},
};

// "side by side: gouraud | phong": the layout on screen, which the export draws.
std::string layoutText(const ComparisonOptions& comparison) {
  switch (comparison.layout) {
    case Layout::Single: return tr("single view");
    case Layout::Side: break;
    case Layout::Wipe:
      return std::string(tr("wipe (a divider)")) + ": " + toString(comparison.left) + " | " +
             toString(comparison.right);
    case Layout::Difference:
      return std::string(tr("difference")) + ": " + toString(comparison.left) + " - " +
             toString(comparison.right);
  }
  return std::string(tr("side by side")) + ": " + toString(comparison.left) + " | " +
         toString(comparison.right);
}

// A whole number typed into the dialog; its range is checked when Export is pressed (one line
// naming the field), not clamped while typing.
// `widgets` gets the box the number is typed in (not its label) under `name`.
void numberField(const char* label, const char* name, int& value, float width,
                 std::map<std::string, ScreenRect>& widgets) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  widgets[name] = {at.x, at.y, width, ImGui::GetFrameHeight()};
  ImGui::SetNextItemWidth(width);
  ImGui::InputInt(trId(label).c_str(), &value, 0, 0);
}

}  // namespace

void ViewerPanel::openExportDialog() {
  exportOpen_ = true;
  exportError_.clear();
}

void ViewerPanel::chooseExportFile() {
  // The dialog steps aside while the browser is open (one modal at a time), and comes back when
  // the browser closes, with the chosen name or without.
  exportOpen_ = false;
  const fs::path current = exportSettings_.path;
  std::error_code error;
  const std::string folder = !exportSettings_.path.empty() && fs::is_directory(current.parent_path(), error)
                                 ? current.parent_path().string()
                             : !lastBrowserFolder_.empty() && fs::is_directory(lastBrowserFolder_, error)
                                 ? lastBrowserFolder_
                                 : fs::current_path(error).string();
  browser_.start(FileBrowser::Mode::Save, folder,
                 exportSettings_.path.empty() ? proposedAnimationName(exportSettings_.kind)
                                              : current.filename().string(),
                 BrowserFiles::Animations);
  browserOpen_ = browserSelectName_ = true;
  browserFocus_.ask();
  browserError_.clear();
  overwrite_.clear();
}

void ViewerPanel::closeExportDialog() {
  exportOpen_ = false;
  animationExport_.cancel();  // closing the dialog (Esc) while it draws is its Cancel
}

void ViewerPanel::exportDialog(ViewerState& state) {
  if (exportOpen_ && !ImGui::IsPopupOpen(kExportPopup)) ImGui::OpenPopup(kExportPopup);
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  centreNextWindow(ImGuiCond_Appearing);
  // A fixed width, the height fitting the content: the lines below wrap (or, a path, are cut in
  // the middle) at the dialog's edge instead of widening it.
  ImGui::SetNextWindowSize(ImVec2(std::min(viewport->WorkSize.x - 32, ImGui::GetFontSize() * 34), 0));
  const std::string title = std::string(tr("Export animation")) + kExportPopup;
  if (!ImGui::BeginPopupModal(title.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) return;
  if (!exportOpen_) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  dialogRect_ = currentWindowRect();
  widgets_["export"] = *dialogRect_;
  const bool running = animationExport_.running();
  AnimationExportSettings& s = exportSettings_;
  const float field = ImGui::GetFontSize() * 6;
  ImGui::BeginDisabled(running);  // the settings of an export under way stay as it draws them
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 20);
  const char* kindLabel = tr(rowOf(kKindChoices, s.kind, &KindChoice::kind).label);
  markNext("export.kind", ImGui::GetFontSize() * 20);
  if (ImGui::BeginCombo(trId("animation").c_str(), kindLabel)) {
    for (const KindChoice& choice : kKindChoices) {
      if (ImGui::Selectable(tr(choice.label), choice.kind == s.kind)) s.kind = choice.kind;
      mark(std::string("export.kind.") +
           rowOf(kAnimationKindNames, choice.kind, &AnimationKindName::kind).key);
    }
    ImGui::EndCombo();
  }
  numberField("frames", "export.frames", s.frames, field, widgets_);
  ImGui::SameLine();
  numberField("frames per second", "export.fps", s.fps, field, widgets_);
  numberField("width", "export.width", s.width, field, widgets_);
  ImGui::SameLine();
  numberField("height", "export.height", s.height, field, widgets_);
  ImGui::TextUnformatted(
      (std::string(tr("layout (as on screen):")) + " " + layoutText(state.view.comparison)).c_str());
  if (files_.paths()) {
    // The file: chosen in the browser; its extension decides the format.
    oneLineText(s.path.empty() ? std::string(tr("no file chosen yet")) : s.path);
    mark("export.path");
    if (ImGui::Button(tr("Choose file..."))) chooseExportFile();
    mark("export.choose");
  } else {
    // The page: a download of this name, an animated PNG (core/gif_web.cpp: no GIFs there).
    if (s.path.empty()) s.path = fs::path(proposedAnimationName(s.kind)).replace_extension(".png").string();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 20);
    ImGui::InputText(trId("download's name").c_str(), &s.path);
    mark("export.name");
    help(
        "The animation is downloaded under this name, as an animated PNG (.png, lossless); GIF files are "
        "the desktop eggshade's.");
  }
  ImGui::EndDisabled();
  ImGui::Separator();
  if (running) {
    const int frames = animationExport_.order()->settings.frames;
    char progress[64];
    std::snprintf(progress, sizeof progress, tr("frame %d of %d"), animationExport_.framesDone(), frames);
    ImGui::ProgressBar(float(animationExport_.progress()), ImVec2(-1, 0), progress);
    mark("export.progress");
  }
  ImGui::BeginDisabled(running);
  if (ImGui::Button(tr("Export"))) {
    const FrameOptions view = state.frameOptions(s.width, s.height);
    std::optional<std::string> refused;
    if (!files_.paths() && animationFormatOf(s.path) == AnimationFormat::Gif)
      refused =
          s.path + tr(": the page writes animated PNG files (.png); GIF files are the desktop eggshade's");
    else
      refused = animationExport_.start(state.drawnScene(), view, s);
    exportError_ = refused.value_or(std::string());
  }
  mark("export.start");
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button(running ? tr("Cancel") : tr("Close"))) {
    if (running)
      animationExport_.cancel();
    else
      exportOpen_ = false;
  }
  mark("export.cancel");
  if (!exportError_.empty()) {
    refuse(exportError_);
    mark("export.error");
  } else if (const std::optional<FileOutcome>& outcome = animationExport_.outcome(); outcome && !running) {
    if (outcome->failed) {
      refuse(outcome->message);
    } else {
      ImGui::PushStyleColor(ImGuiCol_Text, kOkColour);
      ImGui::TextWrapped("%s", outcome->message.c_str());
      ImGui::PopStyleColor();
    }
    mark("export.outcome");
  }
  overflow_["export"] = contentOverflow();
  ImGui::EndPopup();
}

}  // namespace eggshade
