// File > Export animation's choices, rules and progress (app/state/animation_export.hpp).
#include "app/state/animation_export.hpp"

#include <cstdio>
#include <filesystem>
#include <utility>

#include "app/state/messages.hpp"
#include "core/ascii_case.hpp"
#include "core/name_table.hpp"
#include "core/terminal_text.hpp"

namespace eggshade {

namespace {

// "frames: 800 is outside 2-720" in the current language: `format` has %d for the value and
// two more for the range.
std::string outsideRange(const char* format, int value, int low, int high) {
  char text[256];
  std::snprintf(text, sizeof text, tr(format), value, low, high);
  return text;
}

}  // namespace

std::optional<std::string> animationFileProblem(const std::string& path) {
  const std::string shown = terminalSafe(path, kQuotedPathBytes);
  if (path.empty()) return std::string(tr("file: choose where to save the animation (.gif or .png)"));
  const std::string name = std::filesystem::path(path).filename().string();
  const std::string lower = asciiLowercase(name);
  if (lower == ".gif" || lower == ".png")
    return shown + tr(": a file name needs a name before its extension");
  if (!animationFormatOf(name))
    return shown + tr(": the extension decides the format: .gif (GIF) or .png (APNG, lossless)");
  return std::nullopt;
}

std::optional<std::string> animationExportProblem(const AnimationExportSettings& s) {
  if (s.frames < kMinAnimationFrames || s.frames > kMaxAnimationFrames)
    return outsideRange("frames: %d is outside %d-%d (the frames of one loop)", s.frames, kMinAnimationFrames,
                        kMaxAnimationFrames);
  if (s.fps < kMinAnimationFps || s.fps > kMaxAnimationFps)
    return outsideRange("frames per second: %d is outside %d-%d", s.fps, kMinAnimationFps, kMaxAnimationFps);
  if (s.width < kMinExportSide || s.width > kMaxExportSide)
    return outsideRange("width: %d is outside %d-%d pixels", s.width, kMinExportSide, kMaxExportSide);
  if (s.height < kMinExportSide || s.height > kMaxExportSide)
    return outsideRange("height: %d is outside %d-%d pixels", s.height, kMinExportSide, kMaxExportSide);
  return animationFileProblem(s.path);
}

std::string proposedAnimationName(AnimationKind kind) {
  return std::string("eggshade-") + rowOf(kAnimationKindNames, kind, &AnimationKindName::kind).key + ".gif";
}

std::optional<std::string> AnimationExportJob::start(const Scene& scene, const FrameOptions& view,
                                                     const AnimationExportSettings& settings) {
  if (std::optional<std::string> problem = animationExportProblem(settings)) return problem;
  Order order{scene, view, settings, ++generation_};
  order.view.sceneArea = {};  // the whole image: no panel covers an exported frame
  order_ = std::move(order);
  framesDone_ = 0;
  outcome_.reset();
  return std::nullopt;
}

double AnimationExportJob::progress() const {
  if (!order_) return 0;
  return static_cast<double>(framesDone_) / order_->settings.frames;
}

void AnimationExportJob::finished(FileOutcome outcome) {
  order_.reset();
  outcome_ = std::move(outcome);
}

}  // namespace eggshade
