// The GL state a draw runs with, declared as a value and applied whole before the draw.
//
// The state contract of src/gl: every draw first calls applyPass() with the target, the rectangle
// it draws into and a complete PassState, so no draw depends on what another one left behind and
// none restores anything afterwards. What applyPass does not cover is bound by the draw itself:
// its program, vertex array and uniforms. Front faces are counter-clockwise (the egg and the
// marker spheres are built so). Dear ImGui's renderer saves and restores the state it changes.
// Internal to src/gl (it needs GL's headers): what a target is, the app sees in gl/frame_target.hpp.
#pragma once

#include "core/frame_plan.hpp"
#include "gl/frame_target.hpp"
#include "gl/gl.hpp"

namespace eggshade {

enum class Cull { None, Back, Front };

struct PassState {
  bool depthTest = true;
  GLenum depthFunc = GL_LESS;
  bool depthWrite = true;
  Cull cull = Cull::Back;
  bool alphaBlend = false;  // source alpha over what is there
  bool colourWrite = true;  // false: depth only
};

// Binds the target, maps the viewport to `viewport` and limits drawing (and clearing) to
// `scissor`, both from the target's top-left, then sets every piece of `state`.
void applyPass(const FrameTarget& target, const PixelRect& viewport, const PixelRect& scissor,
               const PassState& state);

// Clears colour and depth inside `scissor` (applyPass has set it) to `colour` and the far plane.
void clearPass(const Colour& colour);

}  // namespace eggshade
