// The browser build's stand-in for gl/debug.cpp: WebGL 2 needs no loader and has no KHR_debug, so
// errors come from glGetError() only (and the browser's console, which the browser tests watch).
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include "gl/debug.hpp"
#include "gl/gl.hpp"

namespace eggshade {

int loadGlFunctions(GlProcLoader) {
  // Emscripten binds the GL functions statically; what matters is that the context is WebGL 2,
  // whose GL_VERSION reads "OpenGL ES 3.0 (WebGL 2.0 ...)".
  const GLubyte* version = glGetString(GL_VERSION);
  return version && std::strncmp(reinterpret_cast<const char*>(version), "OpenGL ES 3.", 12) == 0 ? 30 : 0;
}

// A page has no environment: EGGSHADE_GL_DEBUG does not apply (it checks glGetError() anyway).
bool glDebugRequested() { return false; }

bool isDebugContext() { return false; }

GlDebugMessenger::GlDebugMessenger(bool verbose) : verbose_(verbose) { available_ = false; }

GlDebugMessenger::~GlDebugMessenger() = default;

void GlDebugMessenger::callback(unsigned, unsigned, unsigned, unsigned, int, const char*, const void*) {}

std::vector<std::string> GlDebugMessenger::takeErrors() { return std::exchange(errors_, {}); }

void GlDebugMessenger::checkErrors(const char* where) {
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
    char text[96];
    std::snprintf(text, sizeof text, "glGetError() = 0x%04x at %s", e, where);
    if (verbose_) std::fprintf(stderr, "eggshade: GL error: %s\n", text);
    errors_.push_back(text);
  }
}

void labelObject(GLenum, GLuint, const char*) {}

}  // namespace eggshade
