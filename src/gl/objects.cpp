// The GL calls behind gl/objects.hpp's owners, out of the header so that it needs no GL.
#include "gl/objects.hpp"

#include <type_traits>

#include "gl/gl.hpp"

namespace eggshade {

static_assert(std::is_same_v<GLuint, unsigned>, "gl/objects.hpp holds GL names as unsigned");
static_assert(std::is_same_v<GLenum, unsigned>, "labelObject takes GL enums as unsigned");

namespace detail {
void deleteBuffer(unsigned name) { glDeleteBuffers(1, &name); }
void deleteVertexArray(unsigned name) { glDeleteVertexArrays(1, &name); }
void deleteFramebuffer(unsigned name) { glDeleteFramebuffers(1, &name); }
void deleteRenderbuffer(unsigned name) { glDeleteRenderbuffers(1, &name); }
void deleteShader(unsigned name) { glDeleteShader(name); }
void deleteProgram(unsigned name) { glDeleteProgram(name); }
void deleteTexture(unsigned name) { glDeleteTextures(1, &name); }
void deleteQuery(unsigned name) { glDeleteQueries(1, &name); }
}  // namespace detail

namespace {

template <typename Owner, typename Generate>
Owner generate(Generate generateNames) {
  GLuint name = 0;
  generateNames(1, &name);
  return Owner(name);
}

}  // namespace

Buffer makeBuffer() { return generate<Buffer>(glGenBuffers); }
VertexArray makeVertexArray() { return generate<VertexArray>(glGenVertexArrays); }
Framebuffer makeFramebuffer() { return generate<Framebuffer>(glGenFramebuffers); }
Renderbuffer makeRenderbuffer() { return generate<Renderbuffer>(glGenRenderbuffers); }
Texture makeTexture() { return generate<Texture>(glGenTextures); }
Query makeQuery() { return generate<Query>(glGenQueries); }

}  // namespace eggshade
