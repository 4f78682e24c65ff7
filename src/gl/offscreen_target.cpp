// Colour RGBA8 + depth 24 renderbuffers; a multisampled pair resolved by a blit.
#include "gl/offscreen_target.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "gl/gl.hpp"

namespace eggshade {
namespace {

// The colour is a renderbuffer, or (colour 0) the texture.
void attach(GLuint framebuffer, GLuint colour, GLuint texture, GLuint depth, const char* label) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  if (colour)
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  else
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  if (depth) glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error(std::string("the GL cannot make this offscreen framebuffer (") + label +
                             ", status 0x" +
                             [&] {
                               char hex[16];
                               std::snprintf(hex, sizeof hex, "%04x", status);
                               return std::string(hex);
                             }() +
                             ")");
  labelObject(GL_FRAMEBUFFER, framebuffer, label);
}

Renderbuffer storage(GLenum format, int samples, int width, int height, const char* label) {
  Renderbuffer rb = makeRenderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, rb.get());
  if (samples > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  // A size within GL_MAX_RENDERBUFFER_SIZE may still not fit in memory: say so, do not go on.
  if (glGetError() == GL_OUT_OF_MEMORY)
    throw std::runtime_error("not enough memory for a " + std::to_string(width) + "x" +
                             std::to_string(height) + " image with " + std::to_string(samples) +
                             " sample(s): try a smaller --width/--height or --samples");
  labelObject(GL_RENDERBUFFER, rb.get(), label);
  return rb;
}

// Copies (or, from a multisampled framebuffer, resolves) the pixels of `rect` (from the top-left
// of a target `height` pixels high) from `read` to the same place in `draw`.
void blitRect(GLuint read, GLuint draw, const PixelRect& rect, int height) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, read);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, draw);
  const int x0 = rect.x, x1 = rect.x + rect.width;
  const int y0 = height - rect.y - rect.height, y1 = height - rect.y;  // GL counts rows from the bottom
  glBlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace

FramebufferLimits queryFramebufferLimits() {
  FramebufferLimits l;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &l.maxRenderbufferSize);
  glGetIntegerv(GL_MAX_SAMPLES, &l.maxSamples);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, l.maxViewport);
  return l;
}

OffscreenTarget::OffscreenTarget(int width, int height, int samples, bool sampleable)
    : width_(width), height_(height), samples_(samples), multisampled_(samples > 1) {
  const FramebufferLimits limits = queryFramebufferLimits();
  const int maxSize = std::min({limits.maxRenderbufferSize, limits.maxViewport[0], limits.maxViewport[1]});
  if (width > maxSize || height > maxSize)
    throw std::runtime_error(std::to_string(width) + "x" + std::to_string(height) +
                             " is larger than this GL supports (at most " + std::to_string(maxSize) +
                             " pixels a side)");
  if (samples > std::max(limits.maxSamples, 1))
    throw std::runtime_error("--samples " + std::to_string(samples) +
                             " is more than this GL supports (at most " + std::to_string(limits.maxSamples) +
                             ")");
  try {
    resolveFramebuffer_ = makeFramebuffer();
    if (sampleable) {
      colourTexture_ = makeTexture();
      glBindTexture(GL_TEXTURE_2D, colourTexture_.get());
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glBindTexture(GL_TEXTURE_2D, 0);
      labelObject(GL_TEXTURE, colourTexture_.get(), "offscreen colour (sampleable)");
    } else {
      colour_ = storage(GL_RGBA8, 1, width, height, "offscreen colour");
    }
    if (multisampled_) {
      msaaColour_ = storage(GL_RGBA8, samples, width, height, "offscreen colour (multisampled)");
      msaaDepth_ = storage(GL_DEPTH_COMPONENT24, samples, width, height, "offscreen depth (multisampled)");
      msaaFramebuffer_ = makeFramebuffer();
      attach(msaaFramebuffer_.get(), msaaColour_.get(), 0, msaaDepth_.get(), "offscreen (multisampled)");
      attach(resolveFramebuffer_.get(), colour_.get(), colourTexture_.get(), 0, "offscreen (resolved)");
    } else {
      depth_ = storage(GL_DEPTH_COMPONENT24, 1, width, height, "offscreen depth");
      attach(resolveFramebuffer_.get(), colour_.get(), colourTexture_.get(), depth_.get(), "offscreen");
    }
  } catch (const std::runtime_error& e) {
    // llvmpipe reports an allocation it cannot make as an incomplete framebuffer, not as
    // GL_OUT_OF_MEMORY: either way the user needs the size and what to change.
    throw std::runtime_error("cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
                             " image with " + std::to_string(samples) + " sample(s) (" + e.what() +
                             "; probably out of memory): try a smaller --width/--height or --samples");
  }
}

void OffscreenTarget::resolve() {
  // A blit is clipped by the scissor test like a draw; the resolve and the copies cover the whole image.
  glDisable(GL_SCISSOR_TEST);
  stale_.clear();
  if (!multisampled_) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaaFramebuffer_.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFramebuffer_.get());
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void OffscreenTarget::resolve(const PixelRect& rect) {
  glDisable(GL_SCISSOR_TEST);
  if (!multisampled_ || rect.empty()) return;
  blitRect(msaaFramebuffer_.get(), resolveFramebuffer_.get(), rect, height_);
}

void OffscreenTarget::resolveInto(unsigned framebuffer, const PixelRect& rect) {
  glDisable(GL_SCISSOR_TEST);
  if (rect.empty()) return;
  if (!multisampled_) {  // the resolved colour is what was drawn: a copy
    blitResolvedTo(framebuffer, rect);
    return;
  }
  blitRect(msaaFramebuffer_.get(), framebuffer, rect, height_);
  stale_.push_back(rect);
}

void OffscreenTarget::freshen(const PixelRect& rect) {
  std::vector<PixelRect> stale = std::move(stale_);
  stale_.clear();
  for (const PixelRect& s : stale) {
    if (!intersect(s, rect).empty())
      resolve(s);
    else
      stale_.push_back(s);
  }
}

unsigned OffscreenTarget::resolveToTexture() {
  resolve();
  return colourTexture_.get();
}

std::array<int, 3> OffscreenTarget::resolvedPixel(int x, int y) {
  freshen(PixelRect{x, y, 1, 1});
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFramebuffer_.get());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::uint8_t p[4] = {0, 0, 0, 0};
  glReadPixels(x, height_ - 1 - y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return {p[0], p[1], p[2]};
}

Image OffscreenTarget::read() {
  resolve();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFramebuffer_.get());
  Image image(width_, height_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  flipRows(image);  // GL's row 0 is the bottom one
  return image;
}

void OffscreenTarget::blitTo(unsigned framebuffer) {
  resolve();
  blitResolvedTo(framebuffer);
}

void OffscreenTarget::blitResolvedTo(unsigned framebuffer) {
  freshen(PixelRect{0, 0, width_, height_});
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFramebuffer_.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  // The destination is cleared before the copy covers it. A WebGL canvas (preserveDrawingBuffer
  // false) is cleared lazily, by the browser, at the first clear, draw or read of each frame, and
  // Chromium does not count a blit as one: the panel drawn after the blit would first clear the
  // copied scene away (a black scene under the panel). A whole clear is cheap where the copy
  // follows it (a software rasteriser marks its tiles).
  glClearColor(0, 0, 0, 1);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void OffscreenTarget::blitResolvedTo(unsigned framebuffer, const PixelRect& rect) {
  freshen(rect);
  glDisable(GL_SCISSOR_TEST);
  if (rect.empty()) return;
  blitRect(resolveFramebuffer_.get(), framebuffer, rect, height_);
}

void OffscreenTarget::blitScaledTo(unsigned framebuffer, int width, int height,
                                   const std::vector<PixelRect>* rects) {
  resolve();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFramebuffer_.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  const GLenum filter = width_ == width && height_ == height ? GL_NEAREST : GL_LINEAR;
  if (!rects) {
    // Cleared first, as blitResolvedTo() says why (a WebGL canvas's lazy clear).
    glClearColor(0, 0, 0, 1);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width, height, GL_COLOR_BUFFER_BIT, filter);
  } else {
    // The whole image's blit, scissored to each rectangle (a blit honours the scissor test).
    glEnable(GL_SCISSOR_TEST);
    for (const PixelRect& r : *rects) {
      if (r.empty()) continue;
      glScissor(r.x, height - r.y - r.height, r.width, r.height);
      glBlitFramebuffer(0, 0, width_, height_, 0, 0, width, height, GL_COLOR_BUFFER_BIT, filter);
    }
    glDisable(GL_SCISSOR_TEST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace eggshade
