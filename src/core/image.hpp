// 8-bit RGBA images in memory, PNG encoding (zlib) and decoding (stb_image) in png.cpp, and image
// comparison statistics.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace eggshade {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // row 0 is the top row
  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

// Reverses the order of the rows in place (GL reads bottom row first).
void flipRows(Image& image);
// Encodes as PNG (RGB when every alpha is 255, RGBA otherwise).
std::string encodePng(const Image& image);
// Encodes and writes atomically. Throws std::runtime_error naming the file.
void writePng(const std::string& path, const Image& image);
// Reads a PNG (for tests and tools). Throws std::runtime_error naming the file.
Image readPng(const std::string& path);

// Per-channel absolute differences of RGB over the pixels where `mask` (if given, same size, any
// non-zero R) is set.
struct ImageDifference {
  int maxDifference = 0;      // 0–255
  double meanDifference = 0;  // mean over compared pixels of the max channel difference
  double shareOver = 0;       // share of compared pixels whose max channel difference > threshold
  std::size_t comparedPixels = 0;
};
ImageDifference compareImages(const Image& a, const Image& b, int threshold, const Image* mask = nullptr);
// |a − b| per channel, amplified by `gain`, for looking at failures.
Image differenceImage(const Image& a, const Image& b, int gain = 4);

}  // namespace eggshade
