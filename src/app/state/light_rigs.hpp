// Light rigs for the panel, beside the material presets: a material is judged under white light,
// the lab's red and blue lights show the equation's per-light sums. Choosing one replaces every
// light (one undoable change).
#pragma once

#include <vector>

#include "core/scene.hpp"

namespace eggshade {

struct LightRig {
  const char* name;
  const char* description;  // the panel's tooltip
  std::vector<Light> lights;
};

// The report's red and blue lights (the default scene's), white key and fill, a three-point rig
// (key, fill, rim) and one white light.
const std::vector<LightRig>& lightRigs();
// The rig whose lights `lights` are exactly, nullptr when none is.
const LightRig* matchingRig(const std::vector<Light>& lights);

}  // namespace eggshade
