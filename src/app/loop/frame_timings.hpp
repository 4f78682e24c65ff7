// `eggshade view --timings FILE` (docs/performance.md): where the viewer's frame
// goes, by phase, measured up to each phase's completion, written as JSON when the run ends.
#pragma once

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace eggshade {

class FrameTimings {
 public:
  // Off (every call a no-op, no GL waits) until enabled.
  void enable(std::string path) { path_ = std::move(path); }
  bool enabled() const { return !path_.empty(); }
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
  void write(const std::map<std::string, std::string>& facts) const;

 private:
  using Clock = std::chrono::steady_clock;
  std::string path_;
  Clock::time_point frameStart_, lapStart_;
  std::vector<std::string> order_;                 // the phases in the order they ran
  std::map<std::string, std::vector<double>> ms_;  // per phase, one entry a frame
  std::vector<double> total_;
  std::string kind_, detail_;                 // this frame's, until end()
  std::vector<std::string> kinds_, details_;  // one a frame
};

}  // namespace eggshade
