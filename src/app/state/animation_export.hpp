// File > Export animation (docs/viewer.md "Exporting an animation"), without GL or ImGui: the
// dialog's choices and their rules, and the export the dialog starts and the loop carries out a
// few frames per viewer frame (app/loop/viewer_export.cpp, through core/animation_export.hpp as
// `render --animate` does), with its progress and its outcome. Unit-tested alone.
#pragma once

#include <optional>
#include <string>

#include "app/state/file_actions.hpp"
#include "core/animation.hpp"
#include "core/frame_plan.hpp"
#include "core/scene.hpp"

namespace eggshade {

// The exported image's width and height in pixels: the range the dialog allows.
inline constexpr int kMinExportSide = 16, kMaxExportSide = 4096;

// What the dialog chooses, as `render --animate` takes it (kind, frames, fps, the size, the
// output file); the layout is the one on screen when the export starts.
struct AnimationExportSettings {
  AnimationKind kind = AnimationKind::Turntable;
  int frames = 48;
  int fps = kDefaultAnimationFps;
  int width = 640, height = 480;
  std::string path;  // chosen in the file browser; empty: none yet
};

// Why `path` cannot be an animation's file name (one line: the name, what is allowed), or
// nullopt when it can: .gif is a GIF, .png an APNG (the extension decides), and it needs a name
// before the extension.
std::optional<std::string> animationFileProblem(const std::string& path);
// Why `settings` cannot be exported (one line naming the field and its allowed range; the file's
// name by animationFileProblem), or nullopt.
std::optional<std::string> animationExportProblem(const AnimationExportSettings& settings);
// The name the file browser proposes: "eggshade-turntable.gif" (the kind's name).
std::string proposedAnimationName(AnimationKind kind);

class AnimationExportJob {
 public:
  // What the loop draws: every frame of `settings` over `scene`, planned with `view` (the
  // layout, sides, terms and solo on screen) over the whole image. `generation` tells one export
  // from the next, so a loop still holding a dropped export's frames starts again.
  struct Order {
    Scene scene;
    FrameOptions view;
    AnimationExportSettings settings;
    int generation = 0;
  };
  // Starts exporting `settings` (a running export is dropped): the problem's line and nothing
  // started when the settings are refused (animationExportProblem).
  std::optional<std::string> start(const Scene& scene, const FrameOptions& view,
                                   const AnimationExportSettings& settings);
  // Stops the export under way: nothing is written (the loop drops the frames drawn so far).
  void cancel() { order_.reset(); }
  bool running() const { return order_.has_value(); }
  const std::optional<Order>& order() const { return order_; }
  int framesDone() const { return framesDone_; }
  // 0 to 1: the share of the frames drawn and encoded.
  double progress() const;

  // The loop's reports: `framesDone` frames of the running export are encoded; it ended (the
  // file written, or the one-line reason it failed).
  void progressed(int framesDone) { framesDone_ = framesDone; }
  void finished(FileOutcome outcome);
  // How the last export that ended came out (none before the first, or after a cancel).
  const std::optional<FileOutcome>& outcome() const { return outcome_; }

 private:
  std::optional<Order> order_;
  int generation_ = 0;
  int framesDone_ = 0;
  std::optional<FileOutcome> outcome_;
};

}  // namespace eggshade
