// Image error of renders against a ground truth, inside the silhouette that both share:
//   eggshade_image_error TRUTH.png IMAGE.png...   → one JSON object per image on stdout
// The silhouette of a coarse egg is a polygon inside the true outline, the same for every
// shading mode, so the pixels near either outline are left out to measure the shading alone.
#include <cstdint>
#include <exception>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "core/image.hpp"

namespace {

using eggshade::Image;

constexpr int kMargin = 2;      // pixels left out along each silhouette (the image tests' erosion)
constexpr int kThreshold = 16;  // "visibly wrong": a channel off by more than 16 of 255

// Pixels that differ from the colour of the top-left corner, which is background in every render
// of the default camera, eroded by kMargin.
Image coverage(const Image& image) {
  const std::uint8_t* bg = image.pixel(0, 0);
  Image raw(image.width, image.height), eroded(image.width, image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      raw.pixel(x, y)[0] = (p[0] != bg[0] || p[1] != bg[1] || p[2] != bg[2]) ? 255 : 0;
    }
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      bool inside = true;
      for (int dy = -kMargin; dy <= kMargin && inside; ++dy)
        for (int dx = -kMargin; dx <= kMargin && inside; ++dx) {
          const int xx = x + dx, yy = y + dy;
          inside = xx >= 0 && yy >= 0 && xx < image.width && yy < image.height && raw.pixel(xx, yy)[0];
        }
      eroded.pixel(x, y)[0] = inside ? 255 : 0;
    }
  return eroded;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: eggshade_image_error TRUTH.png IMAGE.png...\n";
    return 2;
  }
  try {
    const Image truth = eggshade::readPng(argv[1]);
    const Image truthMask = coverage(truth);
    for (int k = 2; k < argc; ++k) {
      const Image image = eggshade::readPng(argv[k]);
      if (image.width != truth.width || image.height != truth.height)
        throw std::runtime_error(std::string(argv[k]) + ": not the size of the ground truth");
      Image mask = coverage(image);
      for (std::size_t p = 0; p < mask.rgba.size(); p += 4) mask.rgba[p] &= truthMask.rgba[p];
      const eggshade::ImageDifference d = eggshade::compareImages(image, truth, kThreshold, &mask);
      nlohmann::ordered_json out;
      out["image"] = argv[k];
      out["mean"] = d.meanDifference;
      out["share_over_16"] = d.shareOver;
      out["max"] = d.maxDifference;
      out["pixels"] = d.comparedPixels;
      std::cout << out.dump() << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "eggshade_image_error: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
