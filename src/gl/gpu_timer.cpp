// Timer queries around a frame's phases, pooled, read without waiting.
#include "gl/gpu_timer.hpp"

#include <cstring>

#include "gl/gl.hpp"

namespace eggshade {
namespace {

#ifndef GL_GPU_DISJOINT_EXT
constexpr GLenum GL_GPU_DISJOINT_EXT = 0x8FBB;
#endif
#ifndef GL_TIME_ELAPSED
constexpr GLenum GL_TIME_ELAPSED = 0x88BF;  // GL_TIME_ELAPSED_EXT in WebGL 2: the same value
#endif

}  // namespace

bool GpuPhaseTimer::available() {
#ifdef __EMSCRIPTEN__
  // Emscripten's GL_EXTENSIONS lists the extensions the context has, as GL_ names.
  const GLubyte* extensions = glGetString(GL_EXTENSIONS);
  return extensions && std::strstr(reinterpret_cast<const char*>(extensions), "disjoint_timer_query");
#else
  return true;
#endif
}

void GpuPhaseTimer::begin() {
  end();
  if (spare_.empty()) spare_.push_back(makeQuery());
  running_ = std::move(spare_.back());
  spare_.pop_back();
  glBeginQuery(GL_TIME_ELAPSED, running_.get());
}

void GpuPhaseTimer::end() {
  if (!running_) return;
  glEndQuery(GL_TIME_ELAPSED);
  spare_.push_back(std::move(running_));
}

void GpuPhaseTimer::lap(const std::string& name, long frame) {
  if (!running_) return;
  glEndQuery(GL_TIME_ELAPSED);
  pending_.push_back({std::move(running_), frame, name});
  begin();
}

std::vector<GpuPhaseTimer::Result> GpuPhaseTimer::collect() {
  std::vector<Result> results;
#ifdef __EMSCRIPTEN__
  GLint disjoint = 0;
  glGetIntegerv(GL_GPU_DISJOINT_EXT, &disjoint);  // also clears the flag
#else
  const GLint disjoint = 0;
#endif
  while (!pending_.empty()) {
    Pending& p = pending_.front();
    GLuint available = 0;
    glGetQueryObjectuiv(p.query.get(), GL_QUERY_RESULT_AVAILABLE, &available);
    if (!available) break;  // the later ones are not there either
    GLuint nanoseconds = 0;
    glGetQueryObjectuiv(p.query.get(), GL_QUERY_RESULT, &nanoseconds);
    if (!disjoint) results.push_back({p.frame, p.name, nanoseconds / 1e6});
    spare_.push_back(std::move(p.query));
    pending_.pop_front();
  }
  return results;
}

}  // namespace eggshade
