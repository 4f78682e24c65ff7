// Image statistics for the browser tests: a page's screenshot against `eggshade render` over the
// egg's interior, and whether two screenshots differ there; in a box of a screenshot, how many
// pixels have a plot's colour, and how many differ from another screenshot's. Prints one JSON object.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "core/image.hpp"

using eggshade::Image;

namespace {

int largestChannelDifference(const std::uint8_t* p, const std::uint8_t* q) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p[c]) - int(q[c])));
  return d;
}

// The egg's interior: pixels of `reference` that differ from its background (the top-left
// pixel) by more than 8 in some channel, shrunk by `erode` pixels so that the silhouette, where
// two rasterisers' multisampling may differ, is left out. With `steps` > 0, pixels next to a
// step larger than that in the reference are left out too: Flat shading's facet edges, which
// are discontinuities like the silhouette.
Image interiorMask(const Image& reference, int erode, int steps) {
  const std::uint8_t* background = reference.pixel(0, 0);
  Image mask(reference.width, reference.height);
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x) {
      const std::uint8_t* p = reference.pixel(x, y);
      mask.pixel(x, y)[0] = largestChannelDifference(p, background) > 8 ? 255 : 0;
    }
  for (int step = 0; step < erode; ++step) {
    Image shrunk = mask;
    for (int y = 0; y < mask.height; ++y)
      for (int x = 0; x < mask.width; ++x) {
        bool keep = mask.pixel(x, y)[0] != 0;
        for (int dy = -1; dy <= 1 && keep; ++dy)
          for (int dx = -1; dx <= 1 && keep; ++dx) {
            const int nx = x + dx, ny = y + dy;
            keep = nx >= 0 && ny >= 0 && nx < mask.width && ny < mask.height && mask.pixel(nx, ny)[0] != 0;
          }
        shrunk.pixel(x, y)[0] = keep ? 255 : 0;
      }
    mask = shrunk;
  }
  if (steps > 0) {
    Image kept = mask;
    for (int y = 1; y + 1 < mask.height; ++y)
      for (int x = 1; x + 1 < mask.width; ++x)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (largestChannelDifference(reference.pixel(x, y), reference.pixel(x + dx, y + dy)) > steps)
              kept.pixel(x, y)[0] = 0;
    mask = kept;
  }
  return mask;
}

// The box X Y W H (argv[first..first+3]) of `image`, kept inside it.
struct Box {
  int x0, y0, x1, y1;
};
Box boxOf(const Image& image, char** argv, int first) {
  const int x = std::atoi(argv[first]), y = std::atoi(argv[first + 1]);
  return {std::clamp(x, 0, image.width), std::clamp(y, 0, image.height),
          std::clamp(x + std::atoi(argv[first + 2]), 0, image.width),
          std::clamp(y + std::atoi(argv[first + 3]), 0, image.height)};
}

// In the box: the pixels within 12 of (R, G, B) in every channel (a plot's curve of that colour),
// or, given `other`, those whose largest channel differs from other's by more than 16.
long countInBox(const Image& image, const Box& box, const int* colour, const Image* other) {
  long count = 0;
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (other) {
        count += largestChannelDifference(p, other->pixel(x, y)) > 16;
        continue;
      }
      bool near = true;
      for (int c = 0; c < 3; ++c) near = near && std::abs(int(p[c]) - colour[c]) <= 12;
      count += near;
    }
  return count;
}

int usage() {
  std::fprintf(
      stderr,
      "usage: web_image_check compare REFERENCE.png ACTUAL.png ERODE STEPS THRESHOLD [DIFF.png]\n"
      "         statistics over REFERENCE's egg interior (eroded by ERODE pixels, and without the\n"
      "         pixels next to steps over STEPS if STEPS > 0): mean and max of the largest channel\n"
      "         difference, share of pixels over THRESHOLD; DIFF: |a-b| x8\n"
      "       web_image_check colour IMAGE.png R G B X Y W H\n"
      "         {\"pixels\": the pixels of the box within 12 of (R, G, B)}\n"
      "       web_image_check identical A.png B.png\n"
      "         {\"pixels\": the pixels differing at all, \"max\": the largest channel difference}\n"
      "       web_image_check differ A.png B.png X Y W H\n"
      "         {\"pixels\": the pixels of the box differing by more than 16, \"share\": of the box}\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string command = argc > 1 ? argv[1] : "";
  try {
    if (command == "colour" && argc == 10) {
      const Image image = eggshade::readPng(argv[2]);
      const int colour[3] = {std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5])};
      std::printf("{\"pixels\":%ld}\n", countInBox(image, boxOf(image, argv, 6), colour, nullptr));
      return 0;
    }
    if (command == "identical" && argc == 4) {
      const Image a = eggshade::readPng(argv[2]), b = eggshade::readPng(argv[3]);
      if (a.width != b.width || a.height != b.height) return usage();
      const eggshade::ImageDifference d = eggshade::compareImages(a, b, 0);
      std::printf("{\"pixels\":%ld,\"max\":%d}\n", long(d.shareOver * a.width * a.height + 0.5),
                  d.maxDifference);
      return 0;
    }
    if (command == "differ" && argc == 8) {
      const Image a = eggshade::readPng(argv[2]), b = eggshade::readPng(argv[3]);
      if (a.width != b.width || a.height != b.height) return usage();
      const Box box = boxOf(a, argv, 4);
      const long pixels = countInBox(a, box, nullptr, &b);
      const long area = std::max(1L, long(box.x1 - box.x0) * (box.y1 - box.y0));
      std::printf("{\"pixels\":%ld,\"share\":%.6f}\n", pixels, double(pixels) / area);
      return 0;
    }
    if (argc < 7 || command != "compare") return usage();
    const Image reference = eggshade::readPng(argv[2]), actual = eggshade::readPng(argv[3]);
    if (reference.width != actual.width || reference.height != actual.height) {
      std::printf("{\"error\":\"sizes differ: %dx%d and %dx%d\"}\n", reference.width, reference.height,
                  actual.width, actual.height);
      return 1;
    }
    const Image mask = interiorMask(reference, std::atoi(argv[4]), std::atoi(argv[5]));
    const eggshade::ImageDifference d = eggshade::compareImages(reference, actual, std::atoi(argv[6]), &mask);
    if (argc > 7) eggshade::writePng(argv[7], eggshade::differenceImage(reference, actual, 8));
    std::printf("{\"compared\":%zu,\"mean\":%.4f,\"max\":%d,\"share_over\":%.6f}\n", d.comparedPixels,
                d.meanDifference, d.maxDifference, d.shareOver);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "web_image_check: %s\n", e.what());
    return 1;
  }
}
