// The debug callback is synchronous so that an error's message arrives inside the failing call.
#include "gl/debug.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include "gl/gl.hpp"

namespace eggshade {

int loadGlFunctions(GlProcLoader loader) {
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(loader));
  if (!version) return 0;
  const int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
  return (major > 3 || (major == 3 && minor >= 3)) ? major * 10 + minor : 0;
}

bool glDebugRequested() {
  const char* value = std::getenv("EGGSHADE_GL_DEBUG");
  return value && *value && std::string(value) != "0";
}

bool isDebugContext() {
  GLint flags = 0;
  glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
  return (flags & GL_CONTEXT_FLAG_DEBUG_BIT) != 0;
}

GlDebugMessenger::GlDebugMessenger(bool verbose) : verbose_(verbose) {
  available_ = GLAD_GL_KHR_debug && glDebugMessageCallback;
  if (!available_) return;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(reinterpret_cast<GLDEBUGPROC>(&GlDebugMessenger::callback), this);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}

GlDebugMessenger::~GlDebugMessenger() {
  if (available_) glDebugMessageCallback(nullptr, nullptr);
}

void GlDebugMessenger::callback(unsigned source, unsigned type, unsigned id, unsigned severity, int length,
                                const char* message, const void* self) {
  auto* messenger = static_cast<GlDebugMessenger*>(const_cast<void*>(self));
  const std::string text(message,
                         length >= 0 ? static_cast<std::size_t>(length) : std::string(message).size());
  if (messenger->verbose_)
    std::fprintf(stderr, "eggshade: GL debug (type 0x%x, id %u, severity 0x%x): %s\n", type, id, severity,
                 text.c_str());
  // A shader that fails to compile is reported by Program with its log (and, for shaders read
  // from disk, is the user's edit rather than our bug), so the compiler's own message about it
  // is not counted as a GL error.
  if (type == GL_DEBUG_TYPE_ERROR && source != GL_DEBUG_SOURCE_SHADER_COMPILER)
    messenger->errors_.push_back(text);
}

std::vector<std::string> GlDebugMessenger::takeErrors() { return std::exchange(errors_, {}); }

void GlDebugMessenger::checkErrors(const char* where) {
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
    char text[96];
    std::snprintf(text, sizeof text, "glGetError() = 0x%04x at %s", e, where);
    errors_.push_back(text);
  }
}

void labelObject(GLenum identifier, GLuint name, const char* label) {
  if (GLAD_GL_KHR_debug && glObjectLabel) glObjectLabel(identifier, name, -1, label);
}

}  // namespace eggshade
