// Animated image files for `render --animate` (docs/command-line.md, "Animations"): APNG,
// lossless (apng.cpp, zlib), and GIF, each frame quantised to its own 256 colours by
// libimagequant with dithering and written by giflib (gif.cpp). Frames are encoded as they come,
// so only the file's bytes are held, never all the frames. The browser's build has the APNG one
// (core/png_web.cpp deflates it) and no GIFs (core/gif_web.cpp).
#pragma once

#include <memory>
#include <string>

#include "core/animation.hpp"
#include "core/image.hpp"

namespace eggshade {

class AnimationEncoder {
 public:
  virtual ~AnimationEncoder() = default;
  // The next frame; every frame has the first one's size and is opaque.
  virtual void addFrame(const Image& frame) = 0;
  // The whole file, once the encoder's frame count has been added. Throws std::runtime_error
  // when the encoding fails.
  virtual std::string finish() = 0;
};

// An encoder of `frameCount` frames shown `fps` times a second, looping forever.
std::unique_ptr<AnimationEncoder> makeApngEncoder(int frameCount, int fps);
std::unique_ptr<AnimationEncoder> makeGifEncoder(int frameCount, int fps);
inline std::unique_ptr<AnimationEncoder> makeAnimationEncoder(AnimationFormat format, int frameCount,
                                                              int fps) {
  return format == AnimationFormat::Gif ? makeGifEncoder(frameCount, fps) : makeApngEncoder(frameCount, fps);
}

}  // namespace eggshade
