// GIF files in the browser build: none. Its GIFs would need libimagequant and giflib, which
// Debian's Emscripten cannot build for the page; the page's File > Export animation writes APNG
// (.png) instead, and says so for a .gif name (docs/browser.md). Compiled instead of gif.cpp
// (cmake/Web.cmake).
#include <stdexcept>

#include "core/animation_file.hpp"

namespace eggshade {

std::unique_ptr<AnimationEncoder> makeGifEncoder(int, int) {
  throw std::runtime_error(
      "GIF files are the desktop eggshade's (libimagequant and giflib); the page writes an animated PNG: "
      "name the file .png");
}

}  // namespace eggshade
