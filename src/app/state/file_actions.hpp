// The scene file's commands (open, save, a light rig, a material preset) over what opening and
// saving mean where the viewer runs (FileActions): the panel, the File menu and the
// unsaved-changes dialog ask for them, and they behave alike on the desktop and in the page.
// No GL, no ImGui: unit-tested alone.
#pragma once

#include <string>

#include "app/state/light_rigs.hpp"
#include "app/state/viewer_presets.hpp"
#include "app/state/viewer_state.hpp"
#include "core/scene.hpp"

namespace eggshade {

// What a scene file is where the viewer runs: on the desktop a path (typed, browsed in the
// panel's file browser, written in place all or nothing: DiskFiles); in the page a file the
// browser hands over (its own chooser) and a download (app/web's PageFiles).
class FileActions {
 public:
  virtual ~FileActions() = default;
  // Writes `scene` to `path` all or nothing (throws std::exception with the one-line error) and
  // returns where the user finds it: the path, or in the page "NAME (your downloads)".
  virtual std::string write(const std::string& path, const Scene& scene) = 0;
  // How messages name the scene file `path`: the path, or in the page the file's name.
  virtual std::string shownName(const std::string& path) const = 0;
  // Whether files are paths the user types and browses: the Scene section's path field, the
  // recent files, Save As and the panel's file browser. In the page a save is a download under
  // the scene's name (proposedSaveName).
  virtual bool paths() const = 0;
  // Where paths() is false: asks the browser's own chooser for a scene file to open.
  virtual void chooseFileToOpen() = 0;
  // Whether the viewer is a program that quits (File > Quit, Ctrl+Q): not the page, whose tab
  // only the browser closes.
  virtual bool quits() const = 0;
  // A link that carries the scene and the view (the page's "copy link"): whether there is one,
  // and sharing it, which returns what to tell the user.
  virtual bool canShare() const = 0;
  virtual std::string share(const ViewerState& state) = 0;
};

// The desktop's: files on disk, written atomically (core/atomic_file.hpp).
class DiskFiles final : public FileActions {
 public:
  std::string write(const std::string& path, const Scene& scene) override;
  std::string shownName(const std::string& path) const override { return path; }
  bool paths() const override { return true; }
  void chooseFileToOpen() override {}  // the panel's file browser does it
  bool quits() const override { return true; }
  bool canShare() const override { return false; }
  std::string share(const ViewerState&) override { return {}; }
};

// What an open or a save came to: the line the Scene section shows, also posted as a toast.
struct FileOutcome {
  std::string message;
  bool failed = false;
};

// Opens the scene file `path` now (requestOpen() asks about unsaved changes first): on success
// its scene replaces the current one; on failure the scene, its file and its unsaved mark stay,
// and the message is the reader's one line (FILE: FIELD: what is allowed).
FileOutcome openDocument(ViewerState& state, const std::string& path, const FileActions& files);
// Saves to `path`: the user's scene (it is then that file's, and an action waiting for the save
// goes ahead), or in a lesson a copy of the lesson's scene (the user's scene and file stay). A
// failure drops the waiting action (ViewerState::saveFailed).
FileOutcome saveDocument(ViewerState& state, const std::string& path, ViewerState::SaveTarget target,
                         FileActions& files);
// The name a save proposes: "lesson-K.json" for a lesson's copy, else the scene file's name, or
// "scene.json" for a scene without one.
std::string proposedSaveName(const ViewerState& state, ViewerState::SaveTarget target);

// Replaces every light by the rig's: one undo step named after it. The selection and the solo
// stay on a light that still exists.
void applyLightRig(ViewerState& state, const LightRig& rig);
// The preset's material: one undo step named after it.
void applyMaterialPreset(ViewerState& state, const MaterialPreset& preset);

}  // namespace eggshade
