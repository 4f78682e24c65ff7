// PNG in and out through stb (Debian's libstb), and the statistics the image tests state.
#include "core/image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <stdexcept>

#include "core/atomic_file.hpp"

namespace eggshade {

std::string encodePng(const Image& image) {
  assert(image.rgba.size() == static_cast<std::size_t>(image.width) * image.height * 4);
  bool opaque = true;
  for (std::size_t k = 3; k < image.rgba.size() && opaque; k += 4) opaque = image.rgba[k] == 255;
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* data = image.rgba.data();
  int channels = 4;
  if (opaque) {
    rgb.reserve(static_cast<std::size_t>(image.width) * image.height * 3);
    for (std::size_t k = 0; k < image.rgba.size(); k += 4)
      rgb.insert(rgb.end(), {image.rgba[k], image.rgba[k + 1], image.rgba[k + 2]});
    data = rgb.data();
    channels = 3;
  }
  std::string out;
  stbi_write_png_to_func(
      [](void* context, void* bytes, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(bytes),
                                                   static_cast<std::size_t>(size));
      },
      &out, image.width, image.height, channels, data, image.width * channels);
  if (out.empty()) throw std::runtime_error("PNG encoding failed");
  return out;
}

void writePng(const std::string& path, const Image& image) { writeFileAtomically(path, encodePng(image)); }

Image readPng(const std::string& path) {
  int w = 0, h = 0, n = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) throw std::runtime_error(path + ": cannot read PNG: " + stbi_failure_reason());
  Image image(w, h);
  std::copy(data, data + image.rgba.size(), image.rgba.begin());
  stbi_image_free(data);
  return image;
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
