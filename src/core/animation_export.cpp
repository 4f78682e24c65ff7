// An animation exported one frame at a time (core/animation_export.hpp).
#include "core/animation_export.hpp"

#include <cassert>
#include <utility>

#include "core/atomic_file.hpp"

namespace eggshade {

AnimationExport::AnimationExport(Scene scene, AnimationKind kind, int frameCount, int fps,
                                 AnimationFormat format)
    : scene_(std::move(scene)),
      kind_(kind),
      frameCount_(frameCount),
      encoder_(makeAnimationEncoder(format, frameCount, fps)) {}

Scene AnimationExport::nextScene() const {
  assert(!complete());
  return animationFrame(scene_, kind_, added_, frameCount_);
}

void AnimationExport::addFrame(const Image& frame) {
  assert(!complete());
  encoder_->addFrame(frame);
  ++added_;
}

void AnimationExport::write(const std::string& path) {
  assert(complete());
  writeFileAtomically(path, encoder_->finish());
}

}  // namespace eggshade
