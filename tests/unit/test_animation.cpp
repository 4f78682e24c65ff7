// The exported animations (core/animation.hpp, core/animation_file.hpp): each kind's frames loop
// without a jump, the subdivisions' documented sequence, the file names and GIF delays; a GIF read
// back by giflib's decoder has its frames, delay and loop, and its dithering keeps a smooth
// gradient's local mean (no bands); an APNG's default image, read by stb_image, is frame 0; the
// export's stepper (core/animation_export.hpp) asks for the frames in order and writes the file.
#include <gif_lib.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "core/animation.hpp"
#include "core/animation_export.hpp"
#include "core/animation_file.hpp"
#include "core/atomic_file.hpp"
#include "core/image.hpp"

namespace eggshade {
namespace {

TEST(Animation, FrameZeroIsTheSceneAndEachKindLoopsWithoutAJump) {
  const Scene scene = defaultScene();
  constexpr int kFrames = 12;
  EXPECT_EQ(animationFrame(scene, AnimationKind::Turntable, 0, kFrames), scene);
  EXPECT_EQ(animationFrame(scene, AnimationKind::Lights, 0, kFrames), scene);
  // The step from the last frame back to frame 0 is an ordinary step: frame K would be frame 0.
  for (int k = 0; k < kFrames; ++k) {
    const Scene turned = animationFrame(scene, AnimationKind::Turntable, k, kFrames);
    EXPECT_DOUBLE_EQ(turned.camera.azimuth, scene.camera.azimuth + 360.0 * k / kFrames);
    EXPECT_EQ(turned.lights, scene.lights);  // the lights stay in the world
    const Scene swept = animationFrame(scene, AnimationKind::Lights, k, kFrames);
    EXPECT_EQ(swept.camera, scene.camera);
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
      EXPECT_NEAR(swept.lights[i].azimuth - scene.lights[i].azimuth,
                  kLightSweepDegrees * std::sin(2 * 3.14159265358979323846 * k / kFrames), 1e-9);
  }
  const double lastStep =
      360 - animationFrame(scene, AnimationKind::Turntable, kFrames - 1, kFrames).camera.azimuth;
  EXPECT_DOUBLE_EQ(lastStep, 360.0 / kFrames);
}

TEST(Animation, SubdivisionsDoubleAtAnEvenPaceUpAndBack) {
  const std::vector<int> expected = {4, 6, 8, 12, 16, 22, 32, 46, 64, 46, 32, 22, 16, 12, 8, 6};
  std::vector<int> got;
  for (int k = 0; k < 16; ++k) got.push_back(animationSubdivisions(k, 16));
  EXPECT_EQ(got, expected);  // the sequence docs/command-line.md states
  for (int frames : {2, 3, 7, 60, 720})
    for (int k = 0; k < frames; ++k) {
      const int n = animationSubdivisions(k, frames);
      EXPECT_TRUE(n >= 4 && n <= 64 && n % 2 == 0) << n;
      EXPECT_EQ(n, animationSubdivisions((frames - k) % frames, frames));  // the way back mirrors the way up
      EXPECT_EQ(animationFrame(defaultScene(), AnimationKind::Subdivisions, k, frames).subdivisions, n);
    }
}

TEST(Animation, TheNameSaysTheFormatAndGifDelaysAreWholeHundredths) {
  EXPECT_EQ(animationFormatOf("a.gif"), AnimationFormat::Gif);
  EXPECT_EQ(animationFormatOf("dir/A.GIF"), AnimationFormat::Gif);
  EXPECT_EQ(animationFormatOf("a.Png"), AnimationFormat::Apng);
  EXPECT_EQ(animationFormatOf("a.jpg"), std::nullopt);
  EXPECT_EQ(animationFormatOf(".gif"), std::nullopt);
  EXPECT_EQ(gifDelayCentiseconds(25), 4);
  EXPECT_EQ(gifDelayCentiseconds(30), 3);
  EXPECT_EQ(gifDelayCentiseconds(60), 2);
  EXPECT_EQ(gifDelayCentiseconds(1), 100);
}

// A smooth gradient with far more than 256 colours (16384; `shift` moves its blue, 0-64): a
// plain rounding to a palette shows it as bands.
Image gradient(int w, int h, int shift) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(2 * x), p[1] = static_cast<std::uint8_t>(2 * y);
      p[2] = static_cast<std::uint8_t>(64 + shift + (x - y) / 2), p[3] = 255;
    }
  return image;
}

// The bytes of the file `path`.
std::string readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct DecodedGif {
  std::vector<Image> frames;
  std::vector<int> delays;
  int loops = -1;  // the NETSCAPE2.0 loop count; -1 without one
};

// giflib's own decoder, from memory.
DecodedGif decodeGif(const std::string& bytes) {
  struct Source {
    const std::string* bytes;
    std::size_t at = 0;
  } source{&bytes};
  const auto read = [](GifFileType* gif, GifByteType* out, int n) {
    auto* s = static_cast<Source*>(gif->UserData);
    const std::size_t count = std::min<std::size_t>(static_cast<std::size_t>(n), s->bytes->size() - s->at);
    std::memcpy(out, s->bytes->data() + s->at, count);
    s->at += count;
    return static_cast<int>(count);
  };
  int error = 0;
  GifFileType* gif = DGifOpen(&source, read, &error);
  EXPECT_NE(gif, nullptr) << GifErrorString(error);
  DecodedGif out;
  if (!gif) return out;
  EXPECT_EQ(DGifSlurp(gif), GIF_OK) << GifErrorString(gif->Error);
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& saved = gif->SavedImages[i];
    const ColorMapObject* map = saved.ImageDesc.ColorMap ? saved.ImageDesc.ColorMap : gif->SColorMap;
    Image image(saved.ImageDesc.Width, saved.ImageDesc.Height);
    for (std::size_t p = 0; p < static_cast<std::size_t>(image.width) * image.height; ++p) {
      const GifColorType& c = map->Colors[saved.RasterBits[p]];
      image.rgba[4 * p] = c.Red, image.rgba[4 * p + 1] = c.Green, image.rgba[4 * p + 2] = c.Blue;
      image.rgba[4 * p + 3] = 255;
    }
    out.frames.push_back(image);
    GraphicsControlBlock control;
    out.delays.push_back(DGifSavedExtensionToGCB(gif, i, &control) == GIF_OK ? control.DelayTime : -1);
    for (int e = 0; e + 1 < saved.ExtensionBlockCount; ++e) {
      const ExtensionBlock& b = saved.ExtensionBlocks[e];
      if (b.Function == APPLICATION_EXT_FUNC_CODE && b.ByteCount == 11 &&
          !std::memcmp(b.Bytes, "NETSCAPE2.0", 11))
        out.loops = saved.ExtensionBlocks[e + 1].Bytes[1] | saved.ExtensionBlocks[e + 1].Bytes[2] << 8;
    }
  }
  DGifCloseFile(gif, &error);
  return out;
}

// The largest difference of the mean of any channel over 4x4 blocks: what the eye sees of a
// dithered image from a little way off. The blocks along the border are left out: the error
// diffusion has nowhere to carry their error to.
double largestBlockMeanDifference(const Image& a, const Image& b) {
  double worst = 0;
  for (int y = 4; y + 8 <= a.height; y += 4)
    for (int x = 4; x + 8 <= a.width; x += 4)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int j = 0; j < 4; ++j)
          for (int i = 0; i < 4; ++i) sum += a.pixel(x + i, y + j)[c] - b.pixel(x + i, y + j)[c];
        worst = std::max(worst, std::abs(sum) / 16.0);
      }
  return worst;
}

TEST(AnimationFile, AGifHasItsFramesDelayAndLoopAndDithersWithoutBands) {
  const std::vector<Image> frames = {gradient(128, 128, 0), gradient(128, 128, 32), gradient(128, 128, 64)};
  const auto encoder = makeAnimationEncoder(AnimationFormat::Gif, 3, 30);
  for (const Image& f : frames) encoder->addFrame(f);
  const DecodedGif gif = decodeGif(encoder->finish());
  ASSERT_EQ(gif.frames.size(), 3u);
  EXPECT_EQ(gif.delays, (std::vector<int>{3, 3, 3}));
  EXPECT_EQ(gif.loops, 0);  // forever
  for (std::size_t k = 0; k < frames.size(); ++k) {
    ASSERT_EQ(gif.frames[k].width, 128);
    const ImageDifference d = compareImages(gif.frames[k], frames[k], 0);
    // 256 colours for 16384: a pixel is off by up to about a palette step (20/255 here, 24
    // allowed), 6.7 on average (8 allowed), and dithering keeps every inner 4x4 block's mean
    // within 3/255 of the original's (4.5 allowed); rounded to the palette without dithering,
    // this gradient's bands put blocks off by 8 (measured with libimagequant 2.17).
    EXPECT_LE(d.maxDifference, 24) << "frame " << k;
    EXPECT_LE(d.meanDifference, 8.0) << "frame " << k;
    EXPECT_LE(largestBlockMeanDifference(gif.frames[k], frames[k]), 4.5) << "frame " << k;
  }
}

TEST(AnimationFile, AnApngsDefaultImageIsFrameZeroExactly) {
  Image first(37, 21), second(37, 21);
  std::mt19937 random(7);
  for (Image* image : {&first, &second})
    for (std::size_t k = 0; k < image->rgba.size(); ++k)
      image->rgba[k] = k % 4 == 3 ? 255 : static_cast<std::uint8_t>(random());
  const auto encoder = makeAnimationEncoder(AnimationFormat::Apng, 2, 10);
  encoder->addFrame(first);
  encoder->addFrame(second);
  const std::string bytes = encoder->finish();
  EXPECT_NE(bytes.find("acTL"), std::string::npos);
  EXPECT_NE(bytes.find("fdAT"), std::string::npos);
  const std::string path = (std::filesystem::path(::testing::TempDir()) / "eggshade-apng.png").string();
  writeFileAtomically(path, bytes);
  const Image back = readPng(path);  // stb_image: a PNG decoder that skips APNG's chunks
  std::remove(path.c_str());
  EXPECT_EQ(back.rgba, first.rgba);
}

// The stepper both `render --animate` and the viewer's export go through: it asks for each
// frame's scene in order, and writes the encoded file once every frame is in.
TEST(AnimationExport, AsksForEachFramesSceneAndWritesTheFileAtTheEnd) {
  Scene scene = defaultScene();
  scene.camera.azimuth = 10;
  AnimationExport exported(scene, AnimationKind::Turntable, 3, 20, AnimationFormat::Gif);
  std::vector<double> azimuths;
  while (!exported.complete()) {
    azimuths.push_back(exported.nextScene().camera.azimuth);
    exported.addFrame(gradient(32, 16, 8 * exported.framesAdded()));
  }
  EXPECT_EQ(exported.framesAdded(), 3);
  EXPECT_EQ(azimuths, (std::vector<double>{10, 130, 250}));
  const std::string path = (std::filesystem::path(::testing::TempDir()) / "eggshade-export.gif").string();
  std::remove(path.c_str());
  exported.write(path);
  const DecodedGif gif = decodeGif(readFileBytes(path));
  std::remove(path.c_str());
  ASSERT_EQ(gif.frames.size(), 3u);
  EXPECT_EQ(gif.frames[0].width, 32);
  EXPECT_EQ(gif.delays, (std::vector<int>{5, 5, 5}));
}

}  // namespace
}  // namespace eggshade
