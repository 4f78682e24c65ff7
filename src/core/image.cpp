// Images in memory: row order and the statistics the image tests state.
#include "core/image.hpp"

#include <algorithm>
#include <cassert>
#include <cstdlib>

namespace eggshade {

void flipRows(Image& image) {
  const std::size_t stride = static_cast<std::size_t>(image.width) * 4;
  for (int top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom)
    std::swap_ranges(image.pixel(0, top), image.pixel(0, top) + stride, image.pixel(0, bottom));
}

ImageDifference compareImages(const Image& a, const Image& b, int threshold, const Image* mask) {
  assert(a.width == b.width && a.height == b.height);
  assert(!mask || (mask->width == a.width && mask->height == a.height));
  ImageDifference d;
  double sum = 0;
  std::size_t over = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (mask && mask->pixel(x, y)[0] == 0) continue;
      const std::uint8_t *p = a.pixel(x, y), *q = b.pixel(x, y);
      int diff = 0;
      for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(int(p[c]) - int(q[c])));
      d.maxDifference = std::max(d.maxDifference, diff);
      sum += diff;
      over += diff > threshold;
      ++d.comparedPixels;
    }
  if (d.comparedPixels) {
    d.meanDifference = sum / d.comparedPixels;
    d.shareOver = double(over) / d.comparedPixels;
  }
  return d;
}

Image differenceImage(const Image& a, const Image& b, int gain) {
  assert(a.width == b.width && a.height == b.height);
  Image out(a.width, a.height);
  for (std::size_t k = 0; k < a.rgba.size(); k += 4) {
    for (int c = 0; c < 3; ++c)
      out.rgba[k + c] =
          static_cast<std::uint8_t>(std::min(255, gain * std::abs(int(a.rgba[k + c]) - int(b.rgba[k + c]))));
    out.rgba[k + 3] = 255;
  }
  return out;
}

}  // namespace eggshade
