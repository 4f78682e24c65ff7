// `eggshade view --timings FILE` (docs/performance.md): where the viewer's frame
// goes, by phase, measured up to each phase's completion, written as JSON when the run ends.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gl/gpu_timer.hpp"

namespace eggshade {

class FrameTimings {
 public:
  // Off (every call a no-op, no GL waits) until enabled, with the file write() writes ("": none,
  // the page, which asks for json()). Needs the GL context: the GPU's timer is made then. Enabling
  // again starts over.
  void enable(std::string path);
  bool enabled() const { return enabled_; }
  void begin();
  // Ends the phase `name` that began at the last lap (or begin): waits for the GL to finish what
  // the phase asked of it, so the time is the phase's own, not the next one's.
  void lap(const char* name);
  void end();
  // This frame's kind (docs/performance.md): full, interactive (with its quality in `detail`),
  // refined or panel-only; the JSON summarises each kind's frames apart.
  void tag(const std::string& kind, const std::string& detail = "");
  // The medians and 95th percentiles of each phase and of the whole frame over the frames after
  // the first (which compiles programs and fills caches), as one JSON object; written
  // atomically. `facts` are added as they are (size, samples, renderer).
  // Each phase's GPU time too, where the GL has timer queries (gl/gpu_timer).
  void write(const std::map<std::string, std::string>& facts);
  std::string json(const std::map<std::string, std::string>& facts);

 private:
  using Clock = std::chrono::steady_clock;
  void collectGpu();
  bool enabled_ = false;
  std::string path_;
  std::optional<GpuPhaseTimer> gpu_;                  // where the GL has timer queries
  std::map<std::string, std::vector<double>> gpuMs_;  // per phase, the frames' GPU times
  Clock::time_point frameStart_, lapStart_;
  std::vector<std::string> order_;                 // the phases in the order they ran
  std::map<std::string, std::vector<double>> ms_;  // per phase, one entry a frame
  std::vector<double> total_;
  std::string kind_, detail_;                 // this frame's, until end()
  std::vector<std::string> kinds_, details_;  // one a frame
};

}  // namespace eggshade
