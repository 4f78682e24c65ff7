// `eggshade render --animate turntable|lights|subdivisions --frames K [--fps F]` (docs/command-line.md,
// "Animations"): the options, and the rules between them and the output's name.
#include <string>

#include "app/cli/cli_options.hpp"
#include "core/animation.hpp"
#include "core/name_table.hpp"
#include "core/terminal_text.hpp"

namespace eggshade::cli_options {

void addAnimation(CLI::App& render, AnimationFlags& f) {
  render
      .add_option("--animate", f.kind,
                  joined(keysOf(kAnimationKindNames)) +
                      ": an animation instead of one image, into OUT.gif (GIF) or OUT.png (APNG): the "
                      "camera orbiting, the lights sweeping, or N going 4-64 and back")
      ->check(kNonEmpty)
      ->check(CLI::IsMember(keysOf(kAnimationKindNames)))
      ->type_name("KIND");
  render
      .add_option("--frames", f.frames,
                  "With --animate: the frames, " + std::to_string(kMinAnimationFrames) + "-" +
                      std::to_string(kMaxAnimationFrames) + " (one loop)")
      ->transform(integerIn(kMinAnimationFrames, kMaxAnimationFrames))
      ->type_name("K");
  render
      .add_option("--fps", f.fps,
                  "With --animate: frames per second, " + std::to_string(kMinAnimationFps) + "-" +
                      std::to_string(kMaxAnimationFps) + " (default " + std::to_string(kDefaultAnimationFps) +
                      "); a GIF's delays are in 1/100 s")
      ->transform(integerIn(kMinAnimationFps, kMaxAnimationFps))
      ->type_name("F");
}

std::optional<std::string> finishAnimation(const AnimationFlags& f, Invocation& inv) {
  const std::optional<AnimationFormat> format = animationFormatOf(inv.output);
  if (f.kind.empty()) {
    if (f.frames != 0 || f.fps != 0)
      return std::string(f.frames != 0 ? "--frames" : "--fps") + ": is for an animation: give --animate " +
             joined(keysOf(kAnimationKindNames));
    if (format == AnimationFormat::Gif)
      return "--output " + terminalSafe(inv.output, kQuotedPathBytes) +
             ": a GIF is written only for an animation (--animate KIND --frames K); one image is a .png";
    return std::nullopt;
  }
  if (f.frames == 0)
    return "--animate " + f.kind + ": needs --frames K, the frames of one loop (" +
           std::to_string(kMinAnimationFrames) + "-" + std::to_string(kMaxAnimationFrames) + ")";
  if (f.kind == "subdivisions" && inv.common.subdivisions)
    return "--subdivisions " + std::to_string(*inv.common.subdivisions) +
           ": the subdivisions animation sets N itself (" + std::to_string(kAnimationMinSubdivisions) + "-" +
           std::to_string(kAnimationMaxSubdivisions) + " and back); leave --subdivisions out";
  AnimationRequest& animation = inv.animation.emplace();
  animation.kind = rowWithKey(kAnimationKindNames, f.kind)->kind;  // the validator took a key
  animation.frames = f.frames;
  if (f.fps != 0) animation.fps = f.fps;
  return std::nullopt;
}

}  // namespace eggshade::cli_options
