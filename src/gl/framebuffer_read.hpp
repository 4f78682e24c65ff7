// Reading back what a target shows (the window's back buffer, panel included) as an Image.
#pragma once

#include "core/image.hpp"
#include "gl/frame_target.hpp"

namespace eggshade {

// The colour of `target` (for the default framebuffer: its back buffer, read before the swap),
// top row first, alpha 255. A multisampled window framebuffer is resolved by the read itself.
Image readFramebuffer(const FrameTarget& target);

}  // namespace eggshade
