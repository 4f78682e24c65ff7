// Move-only RAII owners of GL objects: each GL name has exactly one owner, deleted on destruction.
// Free of GL headers (a GL name is a GLuint, which is unsigned int: gl/objects.cpp checks), so
// that a type holding GL objects (gl/offscreen_target.hpp) can be used by code that sees no GL.
#pragma once

#include <utility>

namespace eggshade {

// Names an object in debug output and tools such as apitrace or RenderDoc (KHR_debug): GL_BUFFER,
// GL_TEXTURE, ... as `identifier`. The object must already exist, i.e. have been bound once after
// glGen*.
void labelObject(unsigned identifier, unsigned name, const char* label);

template <void (*Delete)(unsigned)>
class GlName {
 public:
  GlName() = default;
  explicit GlName(unsigned name) : name_(name) {}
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

  unsigned get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }
  void reset() {
    if (name_) Delete(name_);
    name_ = 0;
  }

 private:
  unsigned name_ = 0;
};

namespace detail {
// glDelete* of one name (gl/objects.cpp).
void deleteBuffer(unsigned name);
void deleteVertexArray(unsigned name);
void deleteFramebuffer(unsigned name);
void deleteRenderbuffer(unsigned name);
void deleteShader(unsigned name);
void deleteProgram(unsigned name);
void deleteTexture(unsigned name);
void deleteQuery(unsigned name);
}  // namespace detail

using Buffer = GlName<detail::deleteBuffer>;
using VertexArray = GlName<detail::deleteVertexArray>;
using Framebuffer = GlName<detail::deleteFramebuffer>;
using Renderbuffer = GlName<detail::deleteRenderbuffer>;
using Shader = GlName<detail::deleteShader>;
using ProgramName = GlName<detail::deleteProgram>;
using Texture = GlName<detail::deleteTexture>;
using Query = GlName<detail::deleteQuery>;

// A new name from glGen*, handed to its owner.
Buffer makeBuffer();
VertexArray makeVertexArray();
Framebuffer makeFramebuffer();
Renderbuffer makeRenderbuffer();
Texture makeTexture();
Query makeQuery();

}  // namespace eggshade
