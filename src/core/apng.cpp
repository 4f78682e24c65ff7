// Animated PNG (the APNG extension of PNG: acTL, fcTL and fdAT chunks), lossless: every frame is
// the whole image, deflated as png.cpp deflates a PNG's, so a frame's pixels are exactly those
// `render` writes. Frame 0 is also the file's default image (IDAT): a viewer without APNG shows it.
#include <cassert>

#include "core/animation_file.hpp"
#include "core/png_chunks.hpp"

namespace eggshade {
namespace {

class ApngEncoder final : public AnimationEncoder {
 public:
  ApngEncoder(int frameCount, int fps) : frameCount_(frameCount), fps_(fps) {}

  void addFrame(const Image& frame) override {
    assert(added_ < frameCount_);
    if (added_ == 0) {
      width_ = frame.width, height_ = frame.height;
      opaque_ = png::isOpaque(frame);
      out_ = png::kSignature;
      png::appendChunk(out_, "IHDR", png::headerData(width_, height_, opaque_));
      std::string control;  // acTL: the frame count, and 0 plays: loop forever
      png::appendBigEndian32(control, static_cast<std::uint32_t>(frameCount_));
      png::appendBigEndian32(control, 0);
      png::appendChunk(out_, "acTL", control);
    }
    assert(frame.width == width_ && frame.height == height_ && png::isOpaque(frame) == opaque_);
    std::string frameControl;  // fcTL: the whole image, shown 1/fps s, replacing the previous frame
    png::appendBigEndian32(frameControl, sequence_++);
    png::appendBigEndian32(frameControl, static_cast<std::uint32_t>(width_));
    png::appendBigEndian32(frameControl, static_cast<std::uint32_t>(height_));
    png::appendBigEndian32(frameControl, 0);                                 // x offset
    png::appendBigEndian32(frameControl, 0);                                 // y offset
    png::appendBigEndian16(frameControl, 1);                                 // delay numerator
    png::appendBigEndian16(frameControl, static_cast<std::uint16_t>(fps_));  // delay denominator
    frameControl += {0, 0};  // dispose: none; blend: source (the frame replaces what was there)
    png::appendChunk(out_, "fcTL", frameControl);
    const std::string pixels = png::deflateRows(frame, opaque_);
    if (added_ == 0) {
      png::appendChunk(out_, "IDAT", pixels);
    } else {
      std::string data;  // fdAT: a sequence number, then what an IDAT would hold
      png::appendBigEndian32(data, sequence_++);
      data += pixels;
      png::appendChunk(out_, "fdAT", data);
    }
    ++added_;
  }

  std::string finish() override {
    assert(added_ == frameCount_);
    png::appendChunk(out_, "IEND", {});
    return std::move(out_);
  }

 private:
  int frameCount_, fps_;
  int added_ = 0;
  std::uint32_t sequence_ = 0;  // fcTL and fdAT count together
  int width_ = 0, height_ = 0;
  bool opaque_ = true;
  std::string out_;
};

}  // namespace

std::unique_ptr<AnimationEncoder> makeApngEncoder(int frameCount, int fps) {
  return std::make_unique<ApngEncoder>(frameCount, fps);
}

}  // namespace eggshade
