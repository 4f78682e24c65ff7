// An offscreen framebuffer (optionally multisampled) with read-back into an Image. Free of GL
// headers: framebuffers and textures are passed by their GL names (unsigned; 0: the window's).
#pragma once

#include <array>
#include <vector>

#include "core/image.hpp"
#include "core/pixel_rect.hpp"
#include "gl/frame_target.hpp"
#include "gl/objects.hpp"

namespace eggshade {

class OffscreenTarget {
 public:
  // Throws std::runtime_error when the size or sample count exceeds what the GL supports.
  // `sampleable`: the (resolved) colour is a texture that draws can read (colourTexture()).
  OffscreenTarget(int width, int height, int samples, bool sampleable = false);
  FrameTarget target() const { return {drawFramebuffer(), width_, height_, samples_}; }
  // Resolves multisampling (if any) and reads the colour back, top row first.
  Image read();
  // Resolves multisampling (if any) into the colour texture of a sampleable target, whose row 0
  // is the image's bottom row (GL's order).
  unsigned resolveToTexture();
  // The colour texture of a sampleable target as the last resolve left it.
  unsigned colourTexture() const { return colourTexture_.get(); }
  // Resolves multisampling (if any) and copies the colour into `framebuffer` (0: the default
  // one), which must be at least as large: how the browser page shows its frame.
  void blitTo(unsigned framebuffer);
  // Multisampled: the samples into the resolved colour (and the scissor test off). What was
  // drawn since the last resolve is then in the resolved colour, which the two below read.
  void resolve();
  // Only the pixels of `rect` (from the top-left): what else the resolved colour holds stays.
  void resolve(const PixelRect& rect);
  // The pixels of `rect` resolved straight into `framebuffer` (the viewer's window), not into
  // the resolved colour: that rectangle of it is out of date until a read of the resolved colour
  // over it (the two below, read(), resolvedPixel) resolves it first. One pass instead of a
  // resolve and a copy, where nothing else reads the rectangle.
  void resolveInto(unsigned framebuffer, const PixelRect& rect);
  // The resolved colour as it is (no new resolve) into `framebuffer`: the viewer shows a kept
  // scene image this way when only its panel changed.
  void blitResolvedTo(unsigned framebuffer);
  // The same for the pixels of `rect` only (from the top-left); the rest of `framebuffer` stays.
  void blitResolvedTo(unsigned framebuffer, const PixelRect& rect);
  // This image resolved and scaled (bilinear) over the whole of `framebuffer` (0: the default
  // one), width×height, or only within `rects` (pixels from the top-left; the mapping is the
  // whole image's, so the rectangles meet without seams): a progressive frame's reduced image
  // shown at the window's size (docs/performance.md "Progressive frames").
  void blitScaledTo(unsigned framebuffer, int width, int height,
                    const std::vector<PixelRect>* rects = nullptr);
  // One pixel (x, y from the top-left) of the resolved colour, as 8-bit RGB.
  std::array<int, 3> resolvedPixel(int x, int y);
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  unsigned drawFramebuffer() const {
    return multisampled_ ? msaaFramebuffer_.get() : resolveFramebuffer_.get();
  }
  int width_, height_, samples_;
  bool multisampled_;
  Framebuffer msaaFramebuffer_, resolveFramebuffer_;
  Renderbuffer msaaColour_, msaaDepth_, colour_, depth_;
  Texture colourTexture_;  // instead of colour_ when sampleable
  // The resolved colour's rectangles that resolveInto() left out of date.
  std::vector<PixelRect> stale_;
  // Resolves the out-of-date rectangles that meet `rect`.
  void freshen(const PixelRect& rect);
};

// The limits that decide whether a W×H×S target can be made: checked before trying.
struct FramebufferLimits {
  int maxRenderbufferSize = 0;
  int maxSamples = 0;
  int maxViewport[2] = {0, 0};
};
FramebufferLimits queryFramebufferLimits();

}  // namespace eggshade
