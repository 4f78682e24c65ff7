// The viewer state's commands beyond single edits: undo and redo, closing with unsaved changes,
// the file shortcuts, the UI scale keys, the lessons (with their own history), the lights' reset
// and their animation as a view state.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <string>
#include <utility>
#include <variant>

#include "app/state/data_paths.hpp"
#include "app/state/dropped_files.hpp"
#include "app/state/lessons.hpp"
#include "app/state/messages.hpp"
#include "app/state/viewer_state.hpp"
#include "core/scene_json.hpp"

namespace eggshade {

void ViewerState::requestClose() {
  if (unsaved())
    dialog_ = PendingAction{PendingAction::Kind::Quit, {}};
  else
    quit_ = true;
}

void ViewerState::openDropped(const DropEvent& drop) {
  const std::vector<std::string>& items = drop.uris.empty() ? drop.paths : drop.uris;
  if (items.empty()) return;
  const auto path = localPathFromDrop(items.front());
  if (const auto* refusal = std::get_if<DropRefusal>(&path))
    toasts.post(refusal->message, ToastKind::Error);
  else
    requestOpen(std::get<std::string>(path));
}

void ViewerState::requestOpen(const std::string& path) {
  const PendingAction open{PendingAction::Kind::Open, path};
  if (unsaved())
    dialog_ = open;
  else
    perform(open);
}

void ViewerState::perform(const PendingAction& action) {
  if (action.kind == PendingAction::Kind::Quit)
    quit_ = true;
  else
    fileRequest_ = FileRequest{FileRequest::Kind::Open, action.path};
}

void ViewerState::answerUnsavedDialog(DialogAnswer answer) {
  if (!dialog_) return;
  const PendingAction action = *std::exchange(dialog_, std::nullopt);
  switch (answer) {
    case DialogAnswer::Save:
      afterSave_ = action;  // setSaved() performs it; saveFailed() drops it
      // The user's own scene, in a lesson too: that is what the dialog asked about.
      fileRequest_ = FileRequest{scenePath_.empty() ? FileRequest::Kind::SaveAs : FileRequest::Kind::Save,
                                 {},
                                 SaveTarget::UserScene};
      break;
    case DialogAnswer::Discard: perform(action); break;
    case DialogAnswer::Cancel: break;
  }
}

void ViewerState::onDialogKey(const KeyEvent& e) {
  if (e.repeat) return;
  if (pressed(kDialogKeys.cancel, e))
    answerUnsavedDialog(DialogAnswer::Cancel);
  else if (pressed(kDialogKeys.save, e))
    answerUnsavedDialog(DialogAnswer::Save);
  else if (pressed(kDialogKeys.discard, e))
    answerUnsavedDialog(DialogAnswer::Discard);
}

void ViewerState::requestSave(bool saveAs) {
  using Kind = FileRequest::Kind;
  if (lesson_ >= 0)
    fileRequest_ = FileRequest{Kind::SaveAs, {}, SaveTarget::LessonCopy};
  else
    fileRequest_ =
        FileRequest{saveAs || scenePath_.empty() ? Kind::SaveAs : Kind::Save, {}, SaveTarget::UserScene};
}

void ViewerState::run(Action action, int light) {
  using Kind = FileRequest::Kind;
  switch (action) {
    case Action::None:
    case Action::OpenRecent:  // the menus' lists: the panel opens the chosen entry itself
    case Action::ExpandAll:
    case Action::CollapseAll:
    case Action::ExportAnimation: break;  // the panel's own: View > Expand all, the export dialog
    case Action::Open: fileRequest_ = FileRequest{Kind::Browse, {}}; break;
    case Action::Save:
      requestSave(false);
      break;  // in a lesson: a copy (docs/viewer.md "Your scene and the lessons")
    case Action::SaveAs: requestSave(true); break;
    case Action::Screenshot: requestScreenshot(); break;
    case Action::Quit: requestClose(); break;
    case Action::Undo: undo(); break;
    case Action::Redo: redo(); break;
    case Action::ResetCamera: resetCamera(); break;
    case Action::ResetLights: resetLights(); break;
    case Action::ResetAll: resetAll(); break;
    case Action::Panel:
      // H opens a folded panel and folds an opened one again (a small window's, or presenting:
      // the bar is what gives the eggs the room there); otherwise it hides or shows the panel.
      if (panelMode() == PanelMode::Bar)
        expandPanel();
      else if (view.panelVisible && panelExpanded_ && panelFolds())
        foldPanel();
      else
        view.panelVisible = !view.panelVisible;
      break;
    case Action::Gouraud: setShading(Shading::Gouraud); break;
    case Action::Phong: setShading(Shading::Phong); break;
    case Action::Flat: setShading(Shading::Flat); break;
    case Action::Analytic: setShading(Shading::Analytic); break;
    case Action::NextTerms: cycleTerms(); break;
    case Action::SideBySide: toggleLayout(Layout::Side); break;
    case Action::Difference: toggleLayout(Layout::Difference); break;
    case Action::Wireframe: view.wireframe = !view.wireframe; break;
    case Action::Normals: view.normals = !view.normals; break;
    case Action::LightMarkers: view.lightMarkers = !view.lightMarkers; break;
    case Action::NormalsView: view.normalsView = !view.normalsView; break;
    case Action::AnimateLights: view.animateLights = !view.animateLights; break;
    case Action::SelectLight: selectLight(light); break;
    case Action::SoloLight:
      if (light >= 0 && light < static_cast<int>(scene.lights.size())) toggleSolo(light);
      break;
    case Action::FocusPath:
      view.panelVisible = true;
      expandPanel();
      openFocusRequested_ = true;
      break;
    case Action::Bigger: requestUiScale(+1); break;
    case Action::Smaller: requestUiScale(-1); break;
    case Action::NormalSize: requestUiScale(0); break;
    case Action::Presentation: setPresenting(!presenting_); break;
    case Action::NextStep: nextStep(); break;
    case Action::PreviousStep: previousStep(); break;
    case Action::FirstStep: firstStep(); break;
    case Action::LastStep: lastStep(); break;
  }
}

std::optional<bool> ViewerState::isOn(Action action) const {
  switch (action) {
    case Action::Panel: return view.panelVisible;
    case Action::Gouraud: return !comparing() && scene.shading == Shading::Gouraud;
    case Action::Phong: return !comparing() && scene.shading == Shading::Phong;
    case Action::Flat: return !comparing() && scene.shading == Shading::Flat;
    case Action::Analytic: return !comparing() && scene.shading == Shading::Analytic;
    case Action::SideBySide: return view.comparison.layout == Layout::Side;
    case Action::Difference: return view.comparison.layout == Layout::Difference;
    case Action::Wireframe: return view.wireframe;
    case Action::Normals: return view.normals;
    case Action::LightMarkers: return view.lightMarkers;
    case Action::NormalsView: return view.normalsView;
    case Action::AnimateLights: return view.animateLights;
    case Action::Presentation: return presenting_;
    default: return std::nullopt;
  }
}

void ViewerState::requestUiScale(int step) {
  if (!uiScaleRequest_) uiScaleRequest_ = UiScaleRequest{};  // (clang 14 finds no emplace() for it)
  UiScaleRequest& r = *uiScaleRequest_;
  if (step == 0)
    r = UiScaleRequest{true, 0};
  else
    r.steps += step;
}

void ViewerState::commitChange(bool interacting, double now) {
  // A drag (or a widget held) is one step, recorded when it ends.
  if (interacting || dragging()) return;
  if (scene == history_.recorded()) {
    changeName_.clear();
    scrolled_ = false;
    return;
  }
  const std::string name = changeName_.empty() ? describeChange(history_.recorded(), scene) : changeName_;
  history_.record(scene, name, scrolled_ && changeName_.empty(), now);
  changeName_.clear();
  scrolled_ = false;
}

bool ViewerState::undo() {
  if (dragging()) return false;
  commitChange(false, -1e300);  // an edit not yet recorded is the step to take back (never merged)
  const std::string name = history_.undoName();
  const std::optional<Scene> before = history_.undo();
  if (!before) {
    toasts.post(tr("nothing to undo"));
    return false;
  }
  afterHistoryJump(*before);
  toasts.post(std::string(tr("undo:")) + " " + name);
  return true;
}

bool ViewerState::redo() {
  if (dragging()) return false;
  commitChange(false, -1e300);
  const std::string name = history_.redoName();
  const std::optional<Scene> after = history_.redo();
  if (!after) {
    toasts.post(tr("nothing to redo"));
    return false;
  }
  afterHistoryJump(*after);
  toasts.post(std::string(tr("redo:")) + " " + name);
  return true;
}

void ViewerState::afterHistoryJump(const Scene& s) {
  scene = s;
  changeName_.clear();
  scrolled_ = false;
  // The selection and the solo name lights by index: keep them on lights that exist.
  const int count = static_cast<int>(scene.lights.size());
  if (selected_ >= count) selected_ = count - 1;
  if (selected_ < 0 && count > 0) selected_ = 0;
  if (view.solo >= count) view.solo = -1;
}

namespace {

// The lesson's example scene where it is installed (or in the build tree), else the defaults: a
// missing or broken example never stops a lesson.
Scene lessonStartingScene(const Lesson& lesson) {
  if (lesson.exampleScene) {
    const std::filesystem::path path =
        exampleScenesDirectory() / (std::string(lesson.exampleScene) + ".json");
    std::error_code error;
    if (std::filesystem::is_regular_file(path, error)) {
      try {
        return loadSceneFile(path.string());
      } catch (const std::exception&) {
      }
    }
  }
  return defaultScene();
}

}  // namespace

Scene lessonScene(int index, ViewOptions* view) {
  Scene s = lessonStartingScene(eggshade::lesson(index));
  ViewOptions v;
  if (view) v = *view;
  eggshade::lesson(index).setUp(s, v);
  if (view) *view = v;
  return s;
}

void ViewerState::startLesson(int index) {
  if (index < 0 || index >= lessonCount()) return;
  if (lesson_ < 0) {
    commitChange(false, -1e300);  // an edit not yet recorded belongs to the user's history
    beforeLesson_ = scene;
    viewBeforeLesson_ = view;
    historyBeforeLesson_ = history_;
  }
  lesson_ = index;
  step_ = 0;
  growth_.reset();
  ViewOptions v;
  v.panelVisible = view.panelVisible;  // the student's own choices stay
  v.language = view.language;
  Scene s = lessonScene(index, &v);
  scene = std::move(s);
  view = v;
  history_.reset(scene);  // the lesson's own steps: undo never leaves it for the user's scene
  changeName_.clear();
  scrolled_ = false;
  selected_ = scene.lights.empty() ? -1 : 0;
  probe_.reset();
  drag_ = Drag::None;
}

void ViewerState::adoptLessonScene(const Scene& lessonScene) {
  if (lesson_ < 0) return;
  scene = lessonScene;
  history_.reset(scene);
  selected_ = scene.lights.empty() ? -1 : 0;
}

void ViewerState::leaveLesson() {
  if (lesson_ < 0) return;
  const bool panel = view.panelVisible;
  const Language language = view.language;
  scene = beforeLesson_;
  view = viewBeforeLesson_;
  view.panelVisible = panel;
  view.language = language;
  lesson_ = -1;
  growth_.reset();
  if (historyBeforeLesson_) history_ = *std::exchange(historyBeforeLesson_, std::nullopt);
  changeName_.clear();
  scrolled_ = false;
  selected_ = scene.lights.empty() ? -1 : std::min<int>(selected_, static_cast<int>(scene.lights.size()) - 1);
  probe_.reset();
  drag_ = Drag::None;
}

void ViewerState::resetLights() {
  scene.lights = defaultScene().lights;
  nameChange(tr("reset lights"));
  if (selected_ >= static_cast<int>(scene.lights.size())) selected_ = 0;
  if (view.solo >= static_cast<int>(scene.lights.size())) view.solo = -1;
}

Scene ViewerState::drawnScene() const {
  Scene drawn = scene;
  if (view.animateLights)
    for (Light& l : drawn.lights) l.azimuth = wrapDegrees(l.azimuth + lightOrbit_);
  if (growth_ && scene.subdivisions == growth_->to) drawn.subdivisions = grownSubdivisions();
  return drawn;
}

void ViewerState::setNotice(std::string text) {
  if (!text.empty()) toasts.post(text, ToastKind::Error);
  notice_ = std::move(text);
}

double roundToDecimals(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  // n / 10^d with n and 10^d exact is the double nearest to the decimal n·10^−d; + 0.0 drops −0.
  return std::round(value * scale) / scale + 0.0;
}

float steppedUiScale(float current, int step) {
  if (step == 0) return 1.0f;
  const int count = static_cast<int>(std::size(kUiScales));
  int at = 0;  // the nearest setting to `current`
  for (int k = 0; k < count; ++k)
    if (std::abs(kUiScales[k] - current) < std::abs(kUiScales[at] - current)) at = k;
  at = std::clamp(at + step, 0, count - 1);
  return kUiScales[at];
}

const char* ViewerState::panelModeName(PanelMode mode) {
  switch (mode) {
    case PanelMode::Hidden: return "hidden";
    case PanelMode::Bar: return "bar";
    case PanelMode::Whole: return "whole";
    case PanelMode::Sheet: return "sheet";
  }
  return "hidden";
}

}  // namespace eggshade
