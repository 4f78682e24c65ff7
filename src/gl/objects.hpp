// Move-only RAII owners of GL objects: each GL name has exactly one owner, deleted on destruction.
#pragma once

#include <utility>

#include "gl/gl.hpp"

namespace eggshade {

// Names an object in debug output and tools such as apitrace or RenderDoc (KHR_debug). The
// object must already exist, i.e. have been bound once after glGen*.
void labelObject(GLenum identifier, GLuint name, const char* label);

template <void (*Delete)(GLuint)>
class GlName {
 public:
  GlName() = default;
  explicit GlName(GLuint name) : name_(name) {}
  GlName(GlName&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlName& operator=(GlName&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;
  ~GlName() { reset(); }

  GLuint get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }
  void reset() {
    if (name_) Delete(name_);
    name_ = 0;
  }

 private:
  GLuint name_ = 0;
};

namespace detail {
inline void deleteBuffer(GLuint n) { glDeleteBuffers(1, &n); }
inline void deleteVertexArray(GLuint n) { glDeleteVertexArrays(1, &n); }
inline void deleteFramebuffer(GLuint n) { glDeleteFramebuffers(1, &n); }
inline void deleteRenderbuffer(GLuint n) { glDeleteRenderbuffers(1, &n); }
inline void deleteShader(GLuint n) { glDeleteShader(n); }
inline void deleteProgram(GLuint n) { glDeleteProgram(n); }
inline void deleteTexture(GLuint n) { glDeleteTextures(1, &n); }
}  // namespace detail

using Buffer = GlName<detail::deleteBuffer>;
using VertexArray = GlName<detail::deleteVertexArray>;
using Framebuffer = GlName<detail::deleteFramebuffer>;
using Renderbuffer = GlName<detail::deleteRenderbuffer>;
using Shader = GlName<detail::deleteShader>;
using ProgramName = GlName<detail::deleteProgram>;
using Texture = GlName<detail::deleteTexture>;

namespace detail {
// A new name from a glGen* entry point, handed to its owner.
template <typename Owner, typename Generate>
Owner generate(Generate generateNames) {
  GLuint name = 0;
  generateNames(1, &name);
  return Owner(name);
}
}  // namespace detail

inline Buffer makeBuffer() { return detail::generate<Buffer>(glGenBuffers); }
inline VertexArray makeVertexArray() { return detail::generate<VertexArray>(glGenVertexArrays); }
inline Framebuffer makeFramebuffer() { return detail::generate<Framebuffer>(glGenFramebuffers); }
inline Renderbuffer makeRenderbuffer() { return detail::generate<Renderbuffer>(glGenRenderbuffers); }
inline Texture makeTexture() { return detail::generate<Texture>(glGenTextures); }

}  // namespace eggshade
