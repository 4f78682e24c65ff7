// The scene's material and lights as OpenGL 2.1 fixed-function state (glLight, glMaterial, local
// viewer): shared by the test oracle and the legacy-pipeline benchmark, through GL/gl.h.
#pragma once

#include "core/lighting.hpp"

namespace eggshade::testing {

// Enables lighting and sets the light model, the material (both faces; two-sided lighting off)
// and one GL light per light of the inputs, in order, with the others disabled. Light positions
// are world coordinates: call it with the view matrix as the modelview. (The fixed-function
// pipeline draws every term: the inputs' term mask is not applied.)
void setFixedFunctionLighting(const LightingInputs& inputs);

}  // namespace eggshade::testing
