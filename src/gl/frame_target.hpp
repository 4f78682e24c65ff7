// What the renderer, the overlays and the panel draw into, as plain data the app can hold without
// seeing GL (gl/pass_state.hpp's applyPass binds it).
#pragma once

namespace eggshade {

// A framebuffer (0: the window's) of a size in pixels, with its MSAA samples (0 or 1: none).
// `framebuffer` is its GL name (a GLuint, which is unsigned: gl/objects.cpp checks).
struct FrameTarget {
  unsigned framebuffer = 0;
  int width = 0, height = 0;
  int samples = 0;
};

}  // namespace eggshade
