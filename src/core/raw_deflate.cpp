// Raw DEFLATE through stb's zlib code (libstb-dev): its compressor writes a zlib stream, whose
// 2-byte header and 4-byte Adler-32 trailer are cut off; its decoder reads the raw stream into a
// bounded buffer. Both copies of stb are static to this file: the page's png_web.cpp and the
// desktop's image.cpp have their own.
#include "core/raw_deflate.hpp"

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb_image_write.h>
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG  // the zlib decoder comes with the PNG reader; nothing else is wanted
#define STBI_NO_STDIO
#include <stb_image.h>
#pragma GCC diagnostic pop

namespace eggshade {
namespace {
constexpr int kBestLevel = 9;  // stb_image_write's quality scale (its PNGs use 8)
constexpr std::size_t kZlibHeader = 2, kZlibTrailer = 4;
}  // namespace

std::string deflateRaw(std::string_view bytes) {
  // stb writes no block at all for no data; DEFLATE's empty stream is one final fixed-code block
  // holding only its end code.
  if (bytes.empty()) return std::string("\x03\x00", 2);
  int length = 0;
  std::unique_ptr<unsigned char, decltype(&std::free)> zlib(
      stbi_zlib_compress(reinterpret_cast<unsigned char*>(const_cast<char*>(bytes.data())),
                         static_cast<int>(bytes.size()), &length, kBestLevel),
      &std::free);
  if (!zlib || static_cast<std::size_t>(length) < kZlibHeader + kZlibTrailer) throw std::bad_alloc();
  return std::string(reinterpret_cast<const char*>(zlib.get()) + kZlibHeader,
                     static_cast<std::size_t>(length) - kZlibHeader - kZlibTrailer);
}

std::string inflateRaw(std::string_view data, std::size_t maxBytes) {
  // One byte more than allowed: a stream that fills it is too long, not exactly at the limit.
  std::vector<char> out(maxBytes + 1);
  // stb's decoder reads ahead of the bits it decodes and takes a stream that ends right after its
  // last block (as raw DEFLATE may: zlib's Adler-32 trailer is not there) for a cut one: the
  // stream is given a few zero bytes after it, which the decoder never reaches as data.
  std::string padded(data);
  padded.append(kZlibTrailer, '\0');
  const int length = stbi_zlib_decode_noheader_buffer(out.data(), static_cast<int>(out.size()), padded.data(),
                                                      static_cast<int>(padded.size()));
  if (length < 0)
    throw std::invalid_argument("not raw DEFLATE data, or more than " + std::to_string(maxBytes) +
                                " bytes once decompressed");
  if (static_cast<std::size_t>(length) > maxBytes)
    throw std::invalid_argument("more than " + std::to_string(maxBytes) + " bytes once decompressed");
  return std::string(out.data(), static_cast<std::size_t>(length));
}

}  // namespace eggshade
