// The slice's JSON (docs/command-line.md, `eggshade slice`).
#pragma once

#include <string>

#include "core/slice.hpp"

namespace eggshade {

// One JSON object: the line, the samples, each curve's values (8-bit steps, RGB) and where it
// covers the egg, and the crossings with their vertex colours (8-bit steps, not rounded).
// `leftName`, `rightName`: the sides as --left and --right spell them.
std::string sliceJson(const IntensitySlice& slice, const std::string& leftName, const std::string& rightName);

}  // namespace eggshade
