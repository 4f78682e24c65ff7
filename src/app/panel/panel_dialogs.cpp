// The unsaved-changes dialog (quitting, or opening another file, with changes not saved), Esc's
// innermost-first rule for popups, the keyboard focus between the panel and the scene, and where
// the dialogs stand.
#include <imgui.h>
#include <imgui_internal.h>  // the popup stack: which popup is the innermost

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "app/panel/panel_widgets.hpp"
#include "app/panel/viewer_panel.hpp"
#include "app/state/controls.hpp"
#include "app/state/messages.hpp"
#include "platform/imgui_platform.hpp"

namespace eggshade {

using namespace panel;

namespace {

constexpr const char* kUnsavedPopup = "###unsaved";
constexpr const char* kBrowserPopup = "###file browser";     // panel_files.cpp opens it
constexpr const char* kExportPopup = "###export animation";  // panel_export.cpp opens it

// A dialog's popup id. The dialogs are opened outside every window, in ImGui's implicit one, and
// that is the current window whenever this is asked (after NewFrame, before the panel is built).
ImGuiID dialogId(const char* name) {
  IM_ASSERT(ImGui::GetCurrentWindow()->IsFallbackWindow);
  return ImGui::GetID(name);
}

}  // namespace

void panel::centreNextWindow(ImGuiCond cond) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(
      ImVec2(viewport->WorkPos.x + viewport->WorkSize.x / 2, viewport->WorkPos.y + viewport->WorkSize.y / 2),
      cond, ImVec2(0.5f, 0.5f));
}

ScreenRect panel::currentWindowRect() {
  const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  return {at.x, at.y, size.x, size.y};
}

bool ViewerPanel::popupOpen() const {
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  for (const ImGuiPopupData& popup : g.OpenPopupStack)
    if (popup.PopupId != dialogId(kUnsavedPopup)) return true;
  return false;
}

void ViewerPanel::closeInnermostPopup(ViewerState& state) {
  ImGuiContext& g = *ImGui::GetCurrentContext();
  if (g.OpenPopupStack.empty()) return;
  const ImGuiID innermost = g.OpenPopupStack.back().PopupId;
  if (innermost == dialogId(kUnsavedPopup)) {
    state.answerUnsavedDialog(ViewerState::DialogAnswer::Cancel);
    return;
  }
  if (innermost == dialogId(kBrowserPopup)) {
    browserOpen_ = false;
    if (browser_.files() == BrowserFiles::Animations)
      exportOpen_ = true;  // as its Cancel button: back to the export dialog
    else if (browser_.mode() == FileBrowser::Mode::Save)
      state.saveFailed();  // as its Cancel button
  }
  if (innermost == dialogId(kExportPopup)) closeExportDialog();  // an export under way is cancelled
  ImGui::ClosePopupToLevel(g.OpenPopupStack.Size - 1, true);
}

void ViewerPanel::handleInput(ViewerState& state, const std::vector<InputEvent>& events,
                              const std::function<int(double, double)>& markerAt) {
  const ImGuiIO& io = ImGui::GetIO();
  // The keys are the panel's while a text is edited or a popup, menu or the file browser is
  // open; the unsaved-changes dialog is the state's own (it answers S, D and Esc).
  const bool popup = popupOpen();
  const bool keyboardCaptured =
      io.WantTextInput || popup || (io.WantCaptureKeyboard && !state.unsavedDialog());
  for (const InputEvent& e : events) {
    // Esc closes the innermost thing open first: a text edit (ImGui reverts it itself), then a
    // popup or menu, then the dialog, then the toasts, then presentation mode; it never quits.
    const auto* key = std::get_if<KeyEvent>(&e);
    if (key && key->key == Key::Escape && !key->repeat && popup && !io.WantTextInput) {
      closeInnermostPopup(state);
      continue;
    }
    // The toasts come last, also while the panel has the keyboard (a widget was just clicked),
    // and after them presentation mode, the outermost of all.
    if (key && key->key == Key::Escape && !key->repeat && !io.WantTextInput && !state.unsavedDialog()) {
      state.escapeOutermost();
      continue;
    }
    // A press belongs to the panel if the panel was where it happened (its windows as the last
    // frame drew them), whatever the pointer's hover says now; else it may grab a light's marker.
    const auto* press = std::get_if<MouseButtonEvent>(&e);
    if (press && press->pressed) {
      const bool panel = imGuiTakesPressAt(float(press->x), float(press->y));
      state.handle(e, panel, keyboardCaptured, panel ? -1 : markerAt(press->x, press->y));
      continue;
    }
    state.handle(e, io.WantCaptureMouse, keyboardCaptured);
  }
}

void ViewerPanel::unsavedDialog(ViewerState& state) {
  const std::optional<ViewerState::PendingAction>& pending = state.unsavedDialog();
  if (pending && !ImGui::IsPopupOpen(kUnsavedPopup)) ImGui::OpenPopup(kUnsavedPopup);
  centreNextWindow(ImGuiCond_Always);
  if (!ImGui::BeginPopupModal(
          (std::string(tr("Unsaved changes")) + kUnsavedPopup).c_str(), nullptr,
          ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove))
    return;
  if (!pending) {  // answered with a key: the state has closed it
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  const bool quitting = pending->kind == ViewerState::PendingAction::Kind::Quit;
  const std::string name = state.scenePath().empty()
                               ? tr("The default scene")
                               : std::filesystem::path(state.scenePath()).filename().string();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28);
  // In a lesson the question is about the user's own scene, not the lesson's (docs/viewer.md
  // "Your scene and the lessons"): Save writes that one.
  if (state.lesson() >= 0)
    ImGui::TextWrapped(tr("Your own scene (%s, the one leaving the lesson brings back) has unsaved changes."),
                       state.scenePath().empty() ? tr("the default scene") : name.c_str());
  else
    ImGui::TextWrapped(tr("%s has unsaved changes."), name.c_str());  // "The default scene", "egg.json"
  if (quitting)
    ImGui::TextWrapped("%s", tr("Save them before quitting?"));
  else
    ImGui::TextWrapped(tr("Save them before opening %s?"),
                       std::filesystem::path(pending->path).filename().c_str());
  ImGui::PopTextWrapPos();
  ImGui::Spacing();
  using Answer = ViewerState::DialogAnswer;
  if (ImGui::Button(withKey("Save", kDialogKeys.save).c_str())) state.answerUnsavedDialog(Answer::Save);
  mark("dialog.save");
  ImGui::SameLine();
  const std::string discard = quitting ? withKey("Quit without saving", kDialogKeys.discard)
                                       : withKey("Open without saving", kDialogKeys.discard);
  if (ImGui::Button(discard.c_str())) state.answerUnsavedDialog(Answer::Discard);
  mark("dialog.discard");
  ImGui::SameLine();
  if (ImGui::Button(withKey("Cancel", kDialogKeys.cancel).c_str())) state.answerUnsavedDialog(Answer::Cancel);
  mark("dialog.cancel");
  dialogRect_ = currentWindowRect();
  widgets_["dialog"] = *dialogRect_;
  overflow_["dialog"] = contentOverflow();
  ImGui::EndPopup();
}

void ViewerPanel::endFrame(ViewerState& state) {
  resizeBy_ = 1;  // the windows followed a new UI scale once
  fileRequests(state);
  unsavedDialog(state);
  fileBrowser(state);
  exportDialog(state);
  toasts(state);
  // ImGui's convention is that the keyboard goes to the window last clicked. With the pointer
  // over the scene and nothing being edited, the scene has it: Tab must not reach into the panel
  // (and switch a field into text entry) while the scene's shortcuts are meant.
  // (In 1.86 the keyboard focus is the navigation's: a pending SetKeyboardFocusHere, such as O's,
  // is a navigation request that needs the window to keep it.)
  const ImGuiIO& io = ImGui::GetIO();
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  const bool focusPending =
      g.NavAnyRequest || g.NavMoveSubmitted || g.NavMoveScoringItems || g.NavMoveForwardToNextFrame;
  if (!ImGui::IsWindowHovered(ImGuiHoveredFlags_AnyWindow) && !ImGui::IsAnyItemActive() &&
      !io.WantTextInput && !focusPending &&
      !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel) &&
      ImGui::IsWindowFocused(ImGuiFocusedFlags_AnyWindow))
    ImGui::SetWindowFocus(nullptr);
}

}  // namespace eggshade
