// PNG writing (our own zlib encoder) read back by an independent decoder (stb_image): every pixel
// survives, for RGB and RGBA, at sizes where the row filter's edge cases show.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>

#include "core/image.hpp"

namespace eggshade {
namespace {

Image randomImage(int w, int h, bool opaque, unsigned seed) {
  Image image(w, h);
  std::mt19937 random(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      // Half noise, half a smooth gradient (what the Up filter turns into small values).
      const bool noise = (x + y) % 2 == 0;
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<std::uint8_t>(noise ? random() : (x * 7 + y * 3 + c * 50));
      p[3] = opaque ? 255 : static_cast<std::uint8_t>(random());
    }
  return image;
}

Image roundTrip(const Image& image, const char* name) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) / name).string();
  writePng(path, image);
  Image back = readPng(path);
  std::remove(path.c_str());
  return back;
}

TEST(Png, EveryPixelSurvivesAnIndependentDecoder) {
  struct Case {
    int w, h;
    bool opaque;
  };
  for (const Case c : {Case{1, 1, true}, Case{1, 1, false}, Case{3, 2, true}, Case{2, 5, false},
                       Case{257, 131, true}, Case{640, 400, false}}) {
    const Image image = randomImage(c.w, c.h, c.opaque, static_cast<unsigned>(c.w * 1000 + c.h));
    const Image back = roundTrip(image, "eggshade-png-round-trip.png");
    ASSERT_EQ(back.width, c.w);
    ASSERT_EQ(back.height, c.h);
    EXPECT_EQ(back.rgba, image.rgba) << c.w << "x" << c.h << (c.opaque ? " RGB" : " RGBA");
  }
}

TEST(Png, OpaqueImagesAreWrittenAsRgbAndTranslucentOnesAsRgba) {
  // IHDR's colour type is byte 25 of the file: 2 = RGB, 6 = RGBA.
  EXPECT_EQ(encodePng(randomImage(4, 4, true, 1)).at(25), 2);
  EXPECT_EQ(encodePng(randomImage(4, 4, false, 1)).at(25), 6);
  EXPECT_EQ(encodePng(Image(4, 4)).at(25), 6) << "alpha 0 is not opaque";
}

}  // namespace
}  // namespace eggshade
