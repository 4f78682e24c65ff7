// Heat colours and the difference statistics.
#include "core/difference.hpp"

#include <algorithm>
#include <cassert>
#include <cstdlib>

namespace eggshade {
namespace {

struct Stop {
  int at;
  std::uint8_t r, g, b;
};
constexpr Stop kStops[] = {{0, 0, 0, 0},       {51, 40, 0, 120},   {102, 170, 0, 140},
                           {153, 240, 40, 40}, {204, 255, 180, 0}, {255, 255, 255, 255}};

}  // namespace

std::array<std::uint8_t, 3> heatColour(int h) {
  h = std::clamp(h, 0, 255);
  for (std::size_t k = 1; k < std::size(kStops); ++k) {
    const Stop &lo = kStops[k - 1], &hi = kStops[k];
    if (h > hi.at) continue;
    const int span = hi.at - lo.at, t = h - lo.at;
    // Rounded to the nearest step, in integers, so that any reimplementation agrees exactly.
    auto mix = [&](int a, int b) {
      return static_cast<std::uint8_t>((a * (span - t) + b * t + span / 2) / span);
    };
    return {mix(lo.r, hi.r), mix(lo.g, hi.g), mix(lo.b, hi.b)};
  }
  return {255, 255, 255};
}

Image differenceHeatMap(const Image& a, const Image& b, const Image& mask, int gain, DifferenceStats& stats) {
  assert(a.width == b.width && a.height == b.height && a.width == mask.width && a.height == mask.height);
  Image out(a.width, a.height);
  stats = {};
  double sum = 0;
  std::size_t over4 = 0, over16 = 0;
  for (std::size_t k = 0; k < a.rgba.size(); k += 4) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgba[k + c]) - int(b.rgba[k + c])));
    const auto colour = heatColour(std::min(255, gain * d));
    out.rgba[k] = colour[0], out.rgba[k + 1] = colour[1], out.rgba[k + 2] = colour[2], out.rgba[k + 3] = 255;
    if (mask.rgba[k] < kMaskThreshold) continue;
    ++stats.eggPixels;
    sum += d;
    stats.max = std::max(stats.max, d);
    over4 += d > 4;
    over16 += d > 16;
  }
  if (stats.eggPixels) {
    stats.mean = sum / stats.eggPixels;
    stats.shareOver4 = double(over4) / stats.eggPixels;
    stats.shareOver16 = double(over16) / stats.eggPixels;
  }
  return out;
}

}  // namespace eggshade
