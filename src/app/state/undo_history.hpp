// Undo and redo of the scene (docs/viewer.md): a bounded list of steps, each the scene before
// and after one finished change (a drag, a typed value, a preset, a rig...). View options are not
// steps: they are not part of the scene and its file.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace eggshade {

class UndoHistory {
 public:
  static constexpr std::size_t kDefaultLimit = 200;  // a scene is ~1 KB: the history stays small
  // Consecutive mergeable changes of the same name this close together are one step (the notches
  // of one turn of the wheel).
  static constexpr double kMergeSeconds = 1.0;

  explicit UndoHistory(const Scene& current, std::size_t limit = kDefaultLimit);

  // A new document (a file opened): no steps, `current` is what is recorded.
  void reset(const Scene& current);
  // Records the change from the last recorded scene to `current` as one step named `name` (does
  // nothing when they are equal). A `mergeable` change within kMergeSeconds of a previous one of
  // the same name extends that step instead. Clears the redo steps. True when recorded.
  bool record(const Scene& current, const std::string& name, bool mergeable, double now);
  // The scene recorded last: what the scene is when no change is pending.
  const Scene& recorded() const { return recorded_; }

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  // The names of the steps undo and redo would take back or do again ("" when none).
  std::string undoName() const { return undo_.empty() ? std::string() : undo_.back().name; }
  std::string redoName() const { return redo_.empty() ? std::string() : redo_.back().name; }
  std::size_t undoCount() const { return undo_.size(); }
  std::size_t redoCount() const { return redo_.size(); }
  // The scene to show after undoing (redoing) one step; nullopt when there is none.
  std::optional<Scene> undo();
  std::optional<Scene> redo();

 private:
  struct Step {
    Scene before, after;
    std::string name;
    bool mergeable = false;
    double time = 0;
  };
  std::size_t limit_;
  std::vector<Step> undo_, redo_;
  Scene recorded_;
};

// What changed between two scenes, for a step's name: "camera", "light 2", "material", "lights"
// (added or removed), "shading"...; "scene" when several parts changed.
std::string describeChange(const Scene& before, const Scene& after);

}  // namespace eggshade
