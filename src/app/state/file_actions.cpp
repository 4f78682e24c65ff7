// The scene file's commands, the same wherever the viewer runs; the desktop's files.
#include "app/state/file_actions.hpp"

#include <exception>
#include <filesystem>

#include "app/state/messages.hpp"
#include "core/scene_json.hpp"

namespace eggshade {

std::string DiskFiles::write(const std::string& path, const Scene& scene) {
  saveSceneFile(path, scene);  // atomic: a failed save leaves the old file intact
  return path;
}

FileOutcome openDocument(ViewerState& state, const std::string& path, const FileActions& files) {
  if (std::optional<std::string> error = state.openFile(path)) {
    state.toasts.post(*error, ToastKind::Error);
    return {*error, true};
  }
  FileOutcome opened{std::string(tr("opened")) + " " + files.shownName(path)};
  state.toasts.post(opened.message, ToastKind::Success);
  return opened;
}

FileOutcome saveDocument(ViewerState& state, const std::string& path, ViewerState::SaveTarget target,
                         FileActions& files) {
  const bool copy = target == ViewerState::SaveTarget::LessonCopy;
  FileOutcome saved;
  try {
    const std::string where = files.write(path, copy ? state.scene : state.userScene());
    saved.message = std::string(copy ? tr("saved a copy of the lesson's scene:") : tr("saved")) + " " + where;
  } catch (const std::exception& e) {
    state.toasts.post(e.what(), ToastKind::Error);
    state.saveFailed();
    return {e.what(), true};
  }
  state.toasts.post(saved.message, ToastKind::Success);
  if (copy)
    state.savedLessonCopy(path);  // the user's scene and its file stay what they were
  else
    state.setSaved(path);  // last: an action waiting for the save (quit, open) goes ahead
  return saved;
}

std::string proposedSaveName(const ViewerState& state, ViewerState::SaveTarget target) {
  if (target == ViewerState::SaveTarget::LessonCopy)
    return "lesson-" + std::to_string(state.lesson() + 1) + ".json";
  if (state.scenePath().empty()) return "scene.json";
  return std::filesystem::path(state.scenePath()).filename().string();
}

void applyLightRig(ViewerState& state, const LightRig& rig) {
  state.scene.lights = rig.lights;  // one change: one undo step
  state.nameChange(std::string(tr("light rig")) + ": " + tr(rig.name));
  const int lights = static_cast<int>(rig.lights.size());
  if (state.selectedLight() >= lights) state.selectLight(0);
  // Not toggleSolo(): it ignores a light the new scene lacks, which would keep a stale solo.
  if (state.view.solo >= lights) state.view.solo = -1;
}

void applyMaterialPreset(ViewerState& state, const MaterialPreset& preset) {
  state.scene.material = preset.material;
  state.nameChange(std::string(tr("material")) + ": " + tr(preset.name));
}

}  // namespace eggshade
