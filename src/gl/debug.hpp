// KHR_debug: GL messages routed to us; in tests any error-type message fails the test.
#pragma once

#include <string>
#include <vector>

namespace eggshade {

// Installs a synchronous debug callback on the current context for its lifetime (a debug
// context reports much more). Keeps the error messages; echoes all messages when `verbose`.
class GlDebugMessenger {
 public:
  explicit GlDebugMessenger(bool verbose = false);
  ~GlDebugMessenger();
  GlDebugMessenger(const GlDebugMessenger&) = delete;
  GlDebugMessenger& operator=(const GlDebugMessenger&) = delete;

  bool available() const { return available_; }
  // Errors (GL_DEBUG_TYPE_ERROR, and glGetError() found by checkErrors) since the last take.
  std::vector<std::string> takeErrors();
  // Drains glGetError() into the error list; call at the end of a frame.
  void checkErrors(const char* where);

 private:
  static void callback(unsigned source, unsigned type, unsigned id, unsigned severity, int length,
                       const char* message, const void* self);
  bool available_ = false;
  bool verbose_ = false;
  std::vector<std::string> errors_;
};

// True when the current context was created with the debug flag.
bool isDebugContext();

// EGGSHADE_GL_DEBUG=1 (any value but empty and 0) asks for a KHR_debug context whose messages go
// to stderr (docs/command-line.md). A GL error fails the command in every run, debug context or
// not (glGetError at the end of each; docs/robustness.md).
bool glDebugRequested();

}  // namespace eggshade
