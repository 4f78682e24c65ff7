// Progressive frames (docs/performance.md "Progressive frames"): while the user drags, scrolls or
// an animation runs, the scene is drawn cheaper (one sample, a coarser mesh, fewer pixels) when
// its full frame costs more than a budget; the full frame comes back once the input rests.
// Which quality, from the measured cost of the last frames. Pure logic: the loop measures.
#pragma once

#include <array>
#include <optional>

#include "core/frame_plan.hpp"

namespace eggshade {

// How one scene image is drawn.
struct FrameQuality {
  double scale = 1.0;  // of the full frame's width and height
  bool multisampled = true;
  // The mesh is drawn at no more than this many subdivisions (0: the scene's own). Never below
  // kCoarsestInteractiveSubdivisions: there Gouraud and Phong keep within a fraction of a step of
  // their finer images (bench/results/results.md, "Image error"), so the lesson is not changed.
  int subdivisionCap = 0;
  bool full() const { return scale == 1.0 && multisampled && subdivisionCap == 0; }
  bool operator==(const FrameQuality&) const = default;
};

inline constexpr int kCoarsestInteractiveSubdivisions = 128;

// The subdivisions an image of `quality` draws for a scene at `subdivisions`.
int drawnSubdivisions(const FrameQuality& quality, int subdivisions);

// `plan` (made at the reduced size) drawn at `quality`'s mesh: every look's subdivisions capped.
void capSubdivisions(FramePlan& plan, const FrameQuality& quality);

// The pixels of a `scale` image of a width×height frame (at least one each way).
int scaledPixels(int pixels, double scale);

struct ProgressiveSettings {
  bool enabled = true;
  double budgetMs = 33;       // an interactive frame's goal (a setting: --progressive-budget)
  double restSeconds = 0.15;  // input resting this long: the full frame is drawn
};

// The choice of the next interactive frame's quality, a ladder from the full frame down: the
// first rung that the last frames' costs say fits the budget. A full frame that fits it keeps
// every frame full (a GPU: nothing changes).
class ProgressiveQuality {
 public:
  static constexpr int kLevels = 6;  // 0: full; 1: one sample, coarser mesh; 2–5: fewer pixels
  explicit ProgressiveQuality(ProgressiveSettings settings = {}) : settings_(settings) {}
  const ProgressiveSettings& settings() const { return settings_; }
  // The quality of rung `level` (0 … kLevels − 1).
  static FrameQuality rung(int level);
  // The quality the next interactive frame is drawn at.
  FrameQuality interactive() const { return rung(settings_.enabled ? level_ : 0); }
  int level() const { return settings_.enabled ? level_ : 0; }
  // The last full frame's measured cost (ms); none measured yet: nullopt.
  std::optional<double> fullMs() const { return fullMs_; }
  // A frame of `quality` took `ms` (the whole frame, input to present): the ladder moves.
  void measured(const FrameQuality& quality, double ms);

 private:
  ProgressiveSettings settings_;
  int level_ = 0;
  std::optional<double> fullMs_;  // the last full frame's cost
  int noGainFrames_ = 0;          // full frames left before reduced ones are tried again
  int costlyReduced_ = 0;         // reduced frames in a row that cost as much as the full one
  // Frames left before a rung found too slow is tried again (no flicker between two rungs).
  std::array<int, kLevels> holdOff_{};
};

// What the loop knows of a frame's input when it decides how to draw the scene.
struct FrameInput {
  double now = 0;             // seconds, on any steady clock
  bool sceneChanged = false;  // what the scene shows differs from the image kept
  bool dragging = false;      // a drag of the camera, a light or the divider is under way
  bool animating = false;     // the lights' orbit runs
  bool scrolled = false;      // a wheel step came this frame
  bool itemActive = false;    // a panel widget is held (a slider being dragged)
};

// When a frame is interactive, when the kept reduced image is refined. A change is interactive
// when it comes in a stream: a drag, a wheel burst, an animation, a slider held and moved again;
// a single change (a click on a radio button) is drawn full at once, never blurred first. The
// reduced image is refined as soon as the stream ends (the button released, the wheel at rest
// `restSeconds`) or once the input of a stream still held has rested `restSeconds`, or as long as
// a full frame takes if that is longer: a refine cannot be cut short (the frame is the GL's), and
// a drag that paused for 0.15 s must not then be frozen for the seconds a two-million-triangle
// frame costs a software rasteriser.
class ProgressiveFrames {
 public:
  explicit ProgressiveFrames(ProgressiveSettings settings = {}) : ladder_(settings) {}
  // The quality to draw the scene at this frame; nullopt: the kept image (of quality `kept`;
  // none yet: nullopt) is shown again.
  std::optional<FrameQuality> choose(const FrameInput& input, const std::optional<FrameQuality>& kept);
  // Whether a kept image of quality `kept` is refined if a frame comes with `input` (the
  // loop's "is a frame wanted").
  bool refineDue(const FrameInput& input, const FrameQuality& kept) const;
  // Seconds until a kept reduced image is refined without more input; nullopt: it is full.
  std::optional<double> secondsToRefine(double now, const FrameQuality& kept) const;
  void measured(const FrameQuality& quality, double ms) { ladder_.measured(quality, ms); }
  const ProgressiveQuality& ladder() const { return ladder_; }

 private:
  bool streaming(const FrameInput& input) const;
  // How long a held stream's input rests before its image is refined (seconds).
  double heldRest() const;
  ProgressiveQuality ladder_;
  static constexpr double kLongAgo = -1e9;
  double lastChange_ = kLongAgo, lastScroll_ = kLongAgo, lastActiveChange_ = kLongAgo;
};

}  // namespace eggshade
