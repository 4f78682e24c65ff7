// A framebuffer of renderbuffers for legacy GL code (GL/gl.h, compatibility context): the
// fixed-function test oracle and the legacy-pipeline benchmark draw into one of these.
#pragma once

#include "core/image.hpp"

namespace eggshade::testing {

class LegacyTarget {
 public:
  // RGBA8 colour and 24-bit depth, `samples` > 1 for MSAA (then read() resolves into a
  // single-sampled copy). Throws std::runtime_error, prefixed with `who`, when incomplete.
  // The context must be current here and when the target is destroyed.
  LegacyTarget(int width, int height, int samples, const char* who);
  ~LegacyTarget();
  LegacyTarget(const LegacyTarget&) = delete;
  LegacyTarget& operator=(const LegacyTarget&) = delete;

  // Binds it for drawing, with a viewport over the whole of it.
  void bind() const;
  // The colour, top row first; throws std::runtime_error on a GL error.
  Image read() const;

 private:
  int width_, height_, samples_;
  const char* who_;
  unsigned colour_ = 0, depth_ = 0, resolvedColour_ = 0;  // renderbuffers
  unsigned framebuffer_ = 0, resolved_ = 0;               // framebuffers
};

}  // namespace eggshade::testing
