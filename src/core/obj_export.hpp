// Wavefront OBJ export of the egg mesh (`eggshade mesh`, docs/command-line.md).
#pragma once

#include <string>

#include "core/egg.hpp"

namespace eggshade {

// "v", "vn" and "f a//a b//b c//c" lines (1-based), counter-clockwise seen from outside.
std::string meshToObj(const EggMesh& mesh);

}  // namespace eggshade
