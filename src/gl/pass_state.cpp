// PassState → GL calls, every one every time (a few cheap state changes per draw).
#include "gl/pass_state.hpp"

namespace eggshade {
namespace {

// Top-left rectangles to GL's bottom-left convention.
void glRect(void (*set)(GLint, GLint, GLsizei, GLsizei), const FrameTarget& target, const PixelRect& r) {
  set(r.x, target.height - r.y - r.height, r.width, r.height);
}

}  // namespace

void applyPass(const FrameTarget& target, const PixelRect& viewport, const PixelRect& scissor,
               const PassState& state) {
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  glRect(glViewport, target, viewport);
  glEnable(GL_SCISSOR_TEST);
  glRect(glScissor, target, scissor);
  state.depthTest ? glEnable(GL_DEPTH_TEST) : glDisable(GL_DEPTH_TEST);
  glDepthFunc(state.depthFunc);
  glDepthMask(state.depthWrite ? GL_TRUE : GL_FALSE);
  if (state.cull == Cull::None) {
    glDisable(GL_CULL_FACE);
  } else {
    glEnable(GL_CULL_FACE);
    glCullFace(state.cull == Cull::Back ? GL_BACK : GL_FRONT);
  }
  glFrontFace(GL_CCW);
  if (state.alphaBlend) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  } else {
    glDisable(GL_BLEND);
  }
  const GLboolean colour = state.colourWrite ? GL_TRUE : GL_FALSE;
  glColorMask(colour, colour, colour, colour);
}

void clearPass(const Colour& colour) {
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(float(colour.x), float(colour.y), float(colour.z), 1.0f);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

}  // namespace eggshade
