// The ladder of progressive frames' qualities and how measured costs move along it.
#include "core/progressive.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace eggshade {
namespace {

// Each rung below the first halves the pixels of the one above it (a quarter of the width and
// height at the last): cost on a software rasteriser goes with the pixels shaded.
constexpr std::array<double, ProgressiveQuality::kLevels> kScales{1.0, 1.0, 0.7071, 0.5, 0.3536, 0.25};

// A rung that was too slow is not tried again for this many interactive frames.
constexpr int kHoldOffFrames = 30;
// Reduced frames that cost as much as the full one this many times in a row give way to it.
constexpr int kNoGainFrames = 3;
// A rung is left for the finer one above it when it costs less than this share of the budget: the
// rung above costs about twice as much (its pixels), and must still fit.
constexpr double kStepUpShare = 0.45;

int levelOf(const FrameQuality& quality) {
  for (int level = 0; level < ProgressiveQuality::kLevels; ++level)
    if (ProgressiveQuality::rung(level) == quality) return level;
  assert(!"a quality that is no rung of the ladder");
  return 0;
}

}  // namespace

int drawnSubdivisions(const FrameQuality& quality, int subdivisions) {
  return quality.subdivisionCap > 0 ? std::min(subdivisions, quality.subdivisionCap) : subdivisions;
}

void capSubdivisions(FramePlan& plan, const FrameQuality& quality) {
  plan.subdivisions = drawnSubdivisions(quality, plan.subdivisions);
  for (ViewRegion& region : plan.regions) {
    region.look.subdivisions = drawnSubdivisions(quality, region.look.subdivisions);
    region.compared.subdivisions = drawnSubdivisions(quality, region.compared.subdivisions);
  }
}

int scaledPixels(int pixels, double scale) {
  return std::max(1, static_cast<int>(std::lround(pixels * scale)));
}

FrameQuality ProgressiveQuality::rung(int level) {
  assert(level >= 0 && level < kLevels);
  if (level == 0) return {};
  return {kScales[std::size_t(level)], false, kCoarsestInteractiveSubdivisions};
}

void ProgressiveQuality::measured(const FrameQuality& quality, double ms) {
  if (!settings_.enabled) return;
  const int level = levelOf(quality);
  if (level == 0) {
    // A full frame (refined, or interactive while full frames fit): whether they fit decides,
    // unless reduced frames were just found to cost as much.
    fullMs_ = ms;
    if (ms <= settings_.budgetMs || noGainFrames_ > 0) {
      level_ = 0;
      noGainFrames_ = std::max(0, noGainFrames_ - 1);
    } else {
      level_ = std::max(level_, 1);
      holdOff_[0] = kHoldOffFrames;
    }
    return;
  }
  for (int& frames : holdOff_) frames = std::max(0, frames - 1);
  costlyReduced_ = fullMs_ && ms >= *fullMs_ ? costlyReduced_ + 1 : 0;
  if (costlyReduced_ >= kNoGainFrames) {
    // Reduced, and no cheaper than the full frame, frame after frame (what a frame costs
    // whatever its pixels: the panel, the copy to the window): the full frames come back, for a
    // while. (Several frames: one measure can be off, as the page's are.)
    level_ = 0;
    noGainFrames_ = kHoldOffFrames;
    costlyReduced_ = 0;
  } else if (ms > settings_.budgetMs) {
    holdOff_[std::size_t(level)] = kHoldOffFrames;
    level_ = std::min(level + 1, kLevels - 1);
  } else if (ms < kStepUpShare * settings_.budgetMs && level > 0 && holdOff_[std::size_t(level - 1)] == 0 &&
             (level > 1 || !fullMs_ || *fullMs_ <= settings_.budgetMs)) {
    // Up a rung; to the full frame only if the last one measured fit (a full frame at N = 1024
    // costs twenty rungs at one sample: the next refine measures it again).
    level_ = level - 1;
  } else {
    level_ = level;
  }
}

bool ProgressiveFrames::streaming(const FrameInput& input) const {
  const double rest = ladder_.settings().restSeconds;
  return input.dragging || input.animating || input.scrolled || input.now - lastScroll_ < rest ||
         (input.itemActive && input.now - lastActiveChange_ < rest);
}

std::optional<FrameQuality> ProgressiveFrames::choose(const FrameInput& input,
                                                      const std::optional<FrameQuality>& kept) {
  if (input.scrolled) lastScroll_ = input.now;
  const bool stream = streaming(input);
  if (!kept || input.sceneChanged) {
    lastChange_ = input.now;
    // A held widget's change starts a stream only from its second change.
    lastActiveChange_ = input.itemActive ? input.now : kLongAgo;
    return kept && stream ? ladder_.interactive() : FrameQuality{};
  }
  if (refineDue(input, *kept)) return FrameQuality{};
  return std::nullopt;
}

double ProgressiveFrames::heldRest() const {
  return std::max(ladder_.settings().restSeconds, ladder_.fullMs().value_or(0.0) / 1000);
}

bool ProgressiveFrames::refineDue(const FrameInput& input, const FrameQuality& kept) const {
  return !kept.full() && (!streaming(input) || input.now - lastChange_ >= heldRest());
}

std::optional<double> ProgressiveFrames::secondsToRefine(double now, const FrameQuality& kept) const {
  if (kept.full()) return std::nullopt;
  double seconds = std::max(0.0, lastChange_ + heldRest() - now);
  // A wheel burst or a slider's stream ends sooner, after the plain rest (the loop then asks
  // refineDue() with the input it has: a drag still held waits on).
  const double rest = ladder_.settings().restSeconds;
  for (const double end : {lastScroll_ + rest, lastActiveChange_ + rest})
    if (end > now) seconds = std::min(seconds, end - now);
  return seconds;
}

}  // namespace eggshade
