// The GPU's own time of a frame's phases (docs/performance.md "Progressive frames"): timer queries,
// GL_TIME_ELAPSED (core in OpenGL 3.3; WebGL 2 with EXT_disjoint_timer_query_webgl2), one phase at
// a time, their results read once the GL has them (WebGL: never in the frame that asked).
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "gl/objects.hpp"

namespace eggshade {

class GpuPhaseTimer {
 public:
  // Whether the GL can time its work: always on OpenGL 3.3; WebGL where the browser has the
  // extension (Emscripten enables it when the context is made).
  static bool available();
  GpuPhaseTimer() = default;
  GpuPhaseTimer(GpuPhaseTimer&&) = default;
  GpuPhaseTimer& operator=(GpuPhaseTimer&&) = default;
  // Ends the phase under way, if any, as `name` of frame `frame`, and starts the next.
  void lap(const std::string& name, long frame);
  // Starts a phase whose name comes at its lap(); ends any under way without a result.
  void begin();
  // Ends the phase under way without a result.
  void end();
  struct Result {
    long frame;
    std::string name;
    double ms;
  };
  // The phases whose results have arrived, in order; a result the GL marks disjoint (the GPU's
  // clock jumped: WebGL's GPU_DISJOINT_EXT) is dropped.
  std::vector<Result> collect();

 private:
  struct Pending {
    Query query;
    long frame;
    std::string name;
  };
  std::deque<Pending> pending_;
  std::vector<Query> spare_;
  Query running_;
};

}  // namespace eggshade
