// An animation exported one frame at a time (docs/command-line.md "Animations", docs/viewer.md
// "Exporting an animation"): the scene of each frame to draw, the drawn frames encoded as they
// come, and the file written atomically at the end. `render --animate` draws all the frames in
// one loop; the viewer draws a few between its own frames. The page has it too, with APNG alone
// (core/gif_web.cpp).
#pragma once

#include <memory>
#include <string>

#include "core/animation.hpp"
#include "core/animation_file.hpp"
#include "core/image.hpp"
#include "core/scene.hpp"

namespace eggshade {

class AnimationExport {
 public:
  // `frameCount` frames of `kind` over `scene`, `fps` a second, into a file of `format`.
  AnimationExport(Scene scene, AnimationKind kind, int frameCount, int fps, AnimationFormat format);
  int frameCount() const { return frameCount_; }
  int framesAdded() const { return added_; }
  bool complete() const { return added_ == frameCount_; }
  // The scene the next frame shows (core/animation.hpp's animationFrame); only before complete().
  Scene nextScene() const;
  // The next frame, drawn from nextScene(); every frame has the first one's size.
  void addFrame(const Image& frame);
  // Once complete(): the encoded file written to `path` all or nothing (core/atomic_file.hpp).
  // Throws std::runtime_error with the one-line reason when encoding or writing fails.
  void write(const std::string& path);

 private:
  Scene scene_;
  AnimationKind kind_;
  int frameCount_;
  int added_ = 0;
  std::unique_ptr<AnimationEncoder> encoder_;
};

}  // namespace eggshade
