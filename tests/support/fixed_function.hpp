// The reference nobody here wrote: Mesa's own fixed-function lighting (glLight, glMaterial, a
// local viewer) on a compatibility context, drawing the same mesh with the same matrices.
#pragma once

#include "core/egg.hpp"
#include "core/image.hpp"
#include "core/scene.hpp"
#include "platform/egl_context.hpp"

namespace eggshade::testing {

class FixedFunctionOracle {
 public:
  FixedFunctionOracle();  // a debug compatibility context; leaves it current
  // Renders `mesh` lit by the scene (background cleared to `background`), makes its context
  // current for the duration. Throws std::runtime_error on any GL error.
  Image render(const Scene& scene, const EggMesh& mesh, int width, int height, const Colour& background);
  void makeCurrent() { context_.makeCurrent(); }

 private:
  HeadlessContext context_;
};

}  // namespace eggshade::testing
