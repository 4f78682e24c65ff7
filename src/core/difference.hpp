// The difference view (docs/viewer.md, comparison): |left − right| per pixel as a heat map
// with a gain, and the numbers beside it. Pure image arithmetic, so the view, `render --layout
// diff` and the tests compute the same thing.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "core/image.hpp"

namespace eggshade {

struct DifferenceStats {
  std::size_t eggPixels = 0;  // pixels of the egg on either side (the mask)
  double mean = 0;            // mean over them of the largest channel difference, 8-bit steps
  int max = 0;                // the largest difference there
  double shareOver4 = 0;      // share of them whose difference is more than 4 steps
  double shareOver16 = 0;     // ... more than 16 steps
  bool operator==(const DifferenceStats& o) const {
    return eggPixels == o.eggPixels && mean == o.mean && max == o.max && shareOver4 == o.shareOver4 &&
           shareOver16 == o.shareOver16;
  }
};

// The legend's colour of heat h (0–255): black, then blue, magenta, red, yellow, to white, linear
// between the stops at 0, 51, 102, 153, 204 and 255.
std::array<std::uint8_t, 3> heatColour(int h);

// Per pixel d = the largest of |a − b| over R, G and B (8-bit steps) and the colour
// heatColour(min(255, gain·d)); the statistics over the pixels of the egg: where `mask` (same
// size, the egg drawn white on black) has R ≥ kMaskThreshold, i.e. more than half of the pixel
// covered (exactly half, 127 or 128 after a multisample resolve, does not count). The result is
// opaque.
inline constexpr int kMaskThreshold = 136;
Image differenceHeatMap(const Image& a, const Image& b, const Image& mask, int gain, DifferenceStats& stats);

}  // namespace eggshade
