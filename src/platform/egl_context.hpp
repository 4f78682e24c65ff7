// A headless OpenGL context through EGL: no display server, no window, render into an FBO.
// Free of GL headers so that code using either glad or the system's GL/gl.h can include it.
#pragma once

#include <memory>
#include <string>

namespace eggshade {

struct HeadlessOptions {
  bool debug = false;          // KHR_debug context (the tests always ask for one)
  bool compatibility = false;  // a compatibility profile, for the fixed-function oracle
};

// Which EGL platform gave the context: a GPU driver's device, or Mesa's surfaceless platform.
enum class EglPlatform { Device, Surfaceless, Default };
const char* toString(EglPlatform);

class HeadlessContext {
 public:
  // Creates the context and makes it current. Throws std::runtime_error with the reason.
  // Platform order: EGGSHADE_EGL_PLATFORM (device|surfaceless) when set; otherwise an EGL
  // device that is not a software renderer, then Mesa's surfaceless platform, then the default.
  explicit HeadlessContext(const HeadlessOptions& options = {});
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  void makeCurrent();
  EglPlatform platform() const;
  // eglGetProcAddress, in the shape loadGlFunctions() takes.
  static void (*getProcAddress(const char* name))();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace eggshade
