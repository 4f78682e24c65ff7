// The animations `eggshade render --animate` exports (docs/command-line.md, "Animations"): the
// scene of frame k of K for each kind, as plain values. Every kind is periodic in k with period K,
// so frame K would be frame 0 again and the exported file loops without a jump.
#pragma once

#include <optional>
#include <string>

#include "core/scene.hpp"

namespace eggshade {

enum class AnimationKind { Turntable, Lights, Subdivisions };

struct AnimationKindName {
  AnimationKind kind;
  const char* key;
};
inline constexpr AnimationKindName kAnimationKindNames[] = {
    {AnimationKind::Turntable, "turntable"},
    {AnimationKind::Lights, "lights"},
    {AnimationKind::Subdivisions, "subdivisions"},
};

// The frame counts and rates an animation may have: at least two frames (one frame is `render`),
// at most 720 (30 s at 24 fps); 1-60 frames per second.
inline constexpr int kMinAnimationFrames = 2, kMaxAnimationFrames = 720;
inline constexpr int kMinAnimationFps = 1, kMaxAnimationFps = 60, kDefaultAnimationFps = 25;
// How far every light swings to each side of its own azimuth in `lights` (degrees).
inline constexpr double kLightSweepDegrees = 45;
// The subdivisions `subdivisions` steps between, up and back.
inline constexpr int kAnimationMinSubdivisions = 4, kAnimationMaxSubdivisions = 64;

// The files an animation is written to (core/animation_file.hpp encodes them).
enum class AnimationFormat { Gif, Apng };
// The format a file name asks for by its extension: .gif a GIF, .png an APNG (either case).
std::optional<AnimationFormat> animationFormatOf(const std::string& path);
// A GIF's frame delay for `fps`: GIF counts delays in whole 1/100 s, so it is round(100 / fps)
// (25 fps: 4, 30 fps: 3, 60 fps: 2, which plays at 50 fps).
int gifDelayCentiseconds(int fps);

// The scene frame `frame` (0 ≤ frame < frameCount) shows; frame 0 is `scene` itself for turntable
// and lights, and `scene` at N = 4 for subdivisions.
// - turntable: the camera's azimuth + 360°·k/K (the camera orbits once; the lights stay, as they
//   are fixed in the world).
// - lights: every light's azimuth + 45°·sin(2πk/K): the highlights sweep to one side across the
//   egg, back through where they were, to the other side and back.
// - subdivisions: N = 4·16^t rounded to an even integer, t going 0 → 1 → 0 linearly over the K
//   frames (a triangle wave): each doubling of N takes the same time (4, 6, 8, 12, 16, 22, 32,
//   46, 64 and back for K = 16), since Gouraud's error shrinks by doubling.
Scene animationFrame(const Scene& scene, AnimationKind kind, int frame, int frameCount);
// The subdivisions of frame `frame` of a `subdivisions` animation.
int animationSubdivisions(int frame, int frameCount);

}  // namespace eggshade
