// The slice's JSON (docs/command-line.md, `eggshade slice`).
#pragma once

#include <string>

#include "core/pixel_rect.hpp"
#include "core/slice.hpp"

namespace eggshade {

// Where a slice was taken: the layout, the index of the region sliced and its viewport (the image's
// pixels): the slice's coordinates are the viewport's, the JSON's the image's.
struct SliceSource {
  std::string layout;
  std::size_t region = 0;
  PixelRect viewport;
};

// One JSON object: the line, the samples, each curve's values (8-bit steps, RGB) and where it
// covers the egg, and the crossings with their vertex colours (8-bit steps, not rounded), in the
// image's pixels. `leftName`, `rightName`: the sides as --left and --right spell them.
std::string sliceJson(const IntensitySlice& slice, const SliceSource& source, const std::string& leftName,
                      const std::string& rightName);

}  // namespace eggshade
