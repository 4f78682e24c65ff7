// The scenes of an exported animation's frames (core/animation.hpp).
#include "core/animation.hpp"

#include <cassert>
#include <cmath>

#include "core/ascii_case.hpp"

namespace eggshade {

std::optional<AnimationFormat> animationFormatOf(const std::string& path) {
  const auto endsIn = [&](const std::string& extension) {
    return path.size() > extension.size() &&
           asciiLowercase(path.substr(path.size() - extension.size())) == extension;
  };
  if (endsIn(".gif")) return AnimationFormat::Gif;
  if (endsIn(".png")) return AnimationFormat::Apng;
  return std::nullopt;
}

int gifDelayCentiseconds(int fps) { return static_cast<int>(std::lround(100.0 / fps)); }

int animationSubdivisions(int frame, int frameCount) {
  assert(frameCount > 0 && frame >= 0 && frame < frameCount);
  const double phase = static_cast<double>(frame) / frameCount;  // 0 ≤ phase < 1
  const double t = 1 - std::abs(1 - 2 * phase);                  // 0 → 1 → 0
  const double ratio = static_cast<double>(kAnimationMaxSubdivisions) / kAnimationMinSubdivisions;
  const double n = kAnimationMinSubdivisions * std::pow(ratio, t);
  return 2 * static_cast<int>(std::lround(n / 2));  // 4 ≤ n ≤ 64, so the even result is too
}

Scene animationFrame(const Scene& scene, AnimationKind kind, int frame, int frameCount) {
  assert(frameCount > 0 && frame >= 0 && frame < frameCount);
  constexpr double kPi = 3.14159265358979323846;
  const double phase = static_cast<double>(frame) / frameCount;
  Scene shown = scene;
  switch (kind) {
    case AnimationKind::Turntable: shown.camera.azimuth += 360 * phase; break;
    case AnimationKind::Lights:
      for (Light& light : shown.lights) light.azimuth += kLightSweepDegrees * std::sin(2 * kPi * phase);
      break;
    case AnimationKind::Subdivisions: shown.subdivisions = animationSubdivisions(frame, frameCount); break;
  }
  return shown;
}

}  // namespace eggshade
