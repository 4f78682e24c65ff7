// PNG files in the browser build, which has no zlib (Debian's Emscripten has no ports): written by
// stb_image_write from libstb-dev's header, which carries its implementation. The browser build
// compiles this file instead of png.cpp (cmake/Web.cmake); nothing there reads PNG files.
#include <cassert>
#include <stdexcept>
#include <string>

#include "core/atomic_file.hpp"
#include "core/image.hpp"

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

}  // namespace eggshade
