// Renderbuffer framebuffers through the system's GL/gl.h (not glad), for legacy GL code.
#define GL_GLEXT_PROTOTYPES 1
#include "legacy_target.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>
#include <string>

namespace eggshade::testing {
namespace {

void storage(GLuint renderbuffer, int samples, GLenum format, int width, int height) {
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
  if (samples > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
}

void attach(GLuint framebuffer, GLuint colour, GLuint depth, const char* who) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  if (depth) glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error(std::string(who) + ": framebuffer incomplete");
}

}  // namespace

LegacyTarget::LegacyTarget(int width, int height, int samples, const char* who)
    : width_(width), height_(height), samples_(samples), who_(who) {
  glGenRenderbuffers(1, &colour_);
  glGenRenderbuffers(1, &depth_);
  glGenFramebuffers(1, &framebuffer_);
  storage(colour_, samples, GL_RGBA8, width, height);
  storage(depth_, samples, GL_DEPTH_COMPONENT24, width, height);
  attach(framebuffer_, colour_, depth_, who);
  if (samples > 1) {
    glGenRenderbuffers(1, &resolvedColour_);
    glGenFramebuffers(1, &resolved_);
    storage(resolvedColour_, 1, GL_RGBA8, width, height);
    attach(resolved_, resolvedColour_, 0, who);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

LegacyTarget::~LegacyTarget() {
  const GLuint framebuffers[] = {framebuffer_, resolved_};
  const GLuint renderbuffers[] = {colour_, depth_, resolvedColour_};
  glDeleteFramebuffers(2, framebuffers);  // 0 is ignored
  glDeleteRenderbuffers(3, renderbuffers);
}

void LegacyTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width_, height_);
}

Image LegacyTarget::read() const {
  GLuint source = framebuffer_;
  if (samples_ > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    source = resolved_;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
  Image image(width_, height_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (glGetError() != GL_NO_ERROR)
    throw std::runtime_error(std::string(who_) + ": GL error reading the frame");
  flipRows(image);  // GL's row 0 is the bottom one
  return image;
}

}  // namespace eggshade::testing
