// PNG files in the browser build, which has no zlib (Debian's Emscripten has no ports): written by
// stb_image_write from libstb-dev's header, which carries its implementation. The browser build
// compiles this file instead of png.cpp (cmake/Web.cmake); nothing there reads PNG files. The
// chunks apng.cpp writes an animated PNG with (core/png_chunks.hpp) are here too, deflated by
// stb's zlib compressor, so the page's File > Export animation writes APNG files.
#include <cassert>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/image.hpp"
#include "core/png_chunks.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO  // written through writeFileAtomically, as png.cpp does
#include <stb_image_write.h>

namespace eggshade {

std::string encodePng(const Image& image) {
  assert(image.rgba.size() == static_cast<std::size_t>(image.width) * image.height * 4);
  bool opaque = true;
  for (std::size_t k = 3; k < image.rgba.size() && opaque; k += 4) opaque = image.rgba[k] == 255;
  const int channels = opaque ? 3 : 4;  // RGB when alpha says nothing, as png.cpp writes
  std::string pixels;
  const std::string* source = nullptr;
  if (opaque) {
    pixels.reserve(image.rgba.size() / 4 * 3);
    for (std::size_t k = 0; k < image.rgba.size(); k += 4)
      pixels.append(reinterpret_cast<const char*>(&image.rgba[k]), 3);
    source = &pixels;
  }
  std::string out;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
  };
  const void* data =
      source ? static_cast<const void*>(source->data()) : static_cast<const void*>(image.rgba.data());
  if (!stbi_write_png_to_func(append, &out, image.width, image.height, channels, data,
                              image.width * channels))
    throw std::runtime_error("PNG encoding failed (stb_image_write)");
  return out;
}

void writePng(const std::string& path, const Image& image) { writeFileAtomically(path, encodePng(image)); }

namespace png {

// The rows filtered with "Up" as png.cpp filters them, then one zlib stream from stb.
std::string deflateRows(const Image& image, bool opaque) {
  assert(image.rgba.size() == static_cast<std::size_t>(image.width) * image.height * 4);
  const std::size_t channels = opaque ? 3 : 4, width = static_cast<std::size_t>(image.width);
  const std::size_t stride = 1 + width * channels;
  std::vector<unsigned char> rows(stride * static_cast<std::size_t>(image.height));
  for (std::size_t y = 0; y < static_cast<std::size_t>(image.height); ++y) {
    unsigned char* row = rows.data() + y * stride;
    row[0] = 2;  // Up; the first row's "above" is zeros
    for (std::size_t x = 0; x < width; ++x)
      for (std::size_t c = 0; c < channels; ++c) {
        const std::uint8_t here = image.rgba[(y * width + x) * 4 + c];
        const std::uint8_t above = y ? image.rgba[((y - 1) * width + x) * 4 + c] : 0;
        row[1 + x * channels + c] = static_cast<unsigned char>(here - above);
      }
  }
  int size = 0;
  unsigned char* compressed = stbi_zlib_compress(rows.data(), static_cast<int>(rows.size()), &size, 8);
  if (!compressed) throw std::runtime_error("PNG encoding failed (stb_image_write)");
  std::string out(reinterpret_cast<const char*>(compressed), static_cast<std::size_t>(size));
  STBIW_FREE(compressed);
  return out;
}

}  // namespace png

}  // namespace eggshade
