// PNG files: written through zlib, read through stb_image (Debian's libstb). Kept apart from
// image.cpp so that a build without zlib (the browser's: Emscripten has no zlib) still has images.
#include <stb_image.h>
#include <zlib.h>

#include <algorithm>
#include <cassert>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/image.hpp"
#include "core/png_chunks.hpp"

namespace eggshade {

namespace png {

// PNG written here rather than by stb_image_write: with zlib at a fast level and the "Up" filter
// (each row minus the row above: the egg's smooth shading and flat background turn into runs of
// small values) a frame is encoded several times faster than by stb, and the file is smaller
// (docs/performance.md). Rows are filtered and deflated one at a time, so the only buffers as
// large as the output are the compressed bytes themselves: on a virtual machine every fresh page
// costs a fault, and the screenshot is part of the viewer's start-up.
std::string deflateRows(const Image& image, bool opaque) {
  assert(image.rgba.size() == static_cast<std::size_t>(image.width) * image.height * 4);
  const std::size_t channels = opaque ? 3 : 4;
  const std::size_t width = static_cast<std::size_t>(image.width);

  z_stream zlib{};
  constexpr int kFastLevel = 3;  // on a default frame: a little slower than level 1, and smaller
  if (deflateInit(&zlib, kFastLevel) != Z_OK) throw std::runtime_error("PNG encoding failed (zlib)");
  struct EndDeflate {
    z_stream* stream;
    ~EndDeflate() { deflateEnd(stream); }
  } endDeflate{&zlib};  // on every way out, exceptions included
  std::string compressed;
  std::vector<std::uint8_t> row(1 + width * channels);  // the filter type byte, then the pixels
  row[0] = 2;  // Up; on the first row the row above counts as zeros, so it is the pixels as they are
  std::vector<Bytef> chunk(64 * 1024);
  // Feeds bytes to zlib and appends what comes out; Z_FINISH ends the stream.
  auto deflateSome = [&](const std::uint8_t* bytes, std::size_t size, int flush) {
    zlib.next_in = const_cast<Bytef*>(bytes);
    zlib.avail_in = static_cast<uInt>(size);
    int status = Z_OK;
    do {
      zlib.next_out = chunk.data();
      zlib.avail_out = static_cast<uInt>(chunk.size());
      status = deflate(&zlib, flush);
      compressed.append(reinterpret_cast<const char*>(chunk.data()), chunk.size() - zlib.avail_out);
    } while (status == Z_OK && (zlib.avail_out == 0 || flush == Z_FINISH));
    const bool ok = flush == Z_FINISH ? status == Z_STREAM_END : status == Z_OK || status == Z_BUF_ERROR;
    if (!ok) throw std::runtime_error("PNG encoding failed (zlib)");
  };
  for (std::size_t y = 0; y < static_cast<std::size_t>(image.height); ++y) {
    const std::uint8_t* pixel = &image.rgba[y * width * 4];
    const std::uint8_t* above = y > 0 ? pixel - width * 4 : nullptr;
    std::uint8_t* outByte = row.data() + 1;
    for (std::size_t x = 0; x < width; ++x)
      for (std::size_t c = 0; c < channels; ++c)
        *outByte++ = static_cast<std::uint8_t>(pixel[x * 4 + c] - (above ? above[x * 4 + c] : 0));
    deflateSome(row.data(), row.size(), Z_NO_FLUSH);
  }
  deflateSome(nullptr, 0, Z_FINISH);
  return compressed;
}

}  // namespace png

std::string encodePng(const Image& image) {
  const bool opaque = png::isOpaque(image);  // RGB when alpha says nothing
  const std::string compressed = png::deflateRows(image, opaque);
  const std::string header = png::headerData(image.width, image.height, opaque);
  std::string out(png::kSignature);
  out.reserve(out.size() + 3 * 12 + header.size() + compressed.size());
  png::appendChunk(out, "IHDR", header);
  png::appendChunk(out, "IDAT", compressed);
  png::appendChunk(out, "IEND", {});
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

}  // namespace eggshade
