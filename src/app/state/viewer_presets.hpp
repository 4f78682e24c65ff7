// Material presets for the panel: the lab report's default and classic OpenGL materials.
#pragma once

#include <vector>

#include "core/scene.hpp"

namespace eggshade {

struct MaterialPreset {
  const char* name;
  Material material;
};

// First the report's material (white ambient/diffuse/specular, shininess 20, i.e. the built-in
// default); then the classic OpenGL material table, see viewer_presets.cpp for its source.
const std::vector<MaterialPreset>& materialPresets();

// Where the classic values come from, shown in the panel's tooltip.
extern const char* const kMaterialPresetSource;

}  // namespace eggshade
