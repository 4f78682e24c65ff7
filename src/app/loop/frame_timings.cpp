// Timers with a GL finish at each lap, and the statistics written as JSON.
#include "app/loop/frame_timings.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/json_text.hpp"
#include "gl/renderer.hpp"

namespace eggshade {
namespace {

// Median and 95th percentile of all but the first value (`dropFirst`), or of all.
nlohmann::ordered_json summary(std::vector<double> values, bool dropFirst = true) {
  if (dropFirst && values.size() > 1) values.erase(values.begin());
  std::sort(values.begin(), values.end());
  auto at = [&](double q) {
    return values.empty() ? 0.0
                          : values[std::min(values.size() - 1, std::size_t(q * (values.size() - 1) + 0.5))];
  };
  return {{"median_ms", at(0.5)}, {"p95_ms", at(0.95)}, {"frames", values.size()}};
}

}  // namespace

void FrameTimings::enable(std::string path) {
  *this = FrameTimings();
  enabled_ = true;
  path_ = std::move(path);
  if (GpuPhaseTimer::available()) gpu_.emplace();
}

void FrameTimings::collectGpu() {
  if (!gpu_) return;
  for (const GpuPhaseTimer::Result& r : gpu_->collect()) {
    std::vector<double>& phase = gpuMs_[r.name];
    // One entry a frame, as for the wall times: a frame whose result never came counts as none.
    if (r.frame >= 0) phase.resize(std::max(phase.size(), std::size_t(r.frame)), -1.0);
    phase.push_back(r.ms);
  }
}

void FrameTimings::begin() {
  if (!enabled()) return;
  Renderer::finish();  // nothing of the last frame is left to count against this one
  collectGpu();
  if (gpu_) gpu_->begin();
  frameStart_ = lapStart_ = Clock::now();
}

void FrameTimings::lap(const char* name) {
  if (!enabled()) return;
  Renderer::finish();
  const Clock::time_point now = Clock::now();
  if (!ms_.count(name)) order_.push_back(name);
  auto& phase = ms_[name];
  // A phase a frame skipped (the last frame's swap) counts as 0 there, so the columns line up.
  phase.resize(total_.size(), 0.0);
  phase.push_back(std::chrono::duration<double, std::milli>(now - lapStart_).count());
  if (gpu_) gpu_->lap(name, long(total_.size()));
  lapStart_ = now;
}

void FrameTimings::end() {
  if (!enabled()) return;
  if (gpu_) gpu_->end();
  total_.push_back(std::chrono::duration<double, std::milli>(Clock::now() - frameStart_).count());
  kinds_.push_back(kind_.empty() ? "full" : kind_);
  details_.push_back(detail_);
  kind_.clear(), detail_.clear();
}

void FrameTimings::tag(const std::string& kind, const std::string& detail) {
  kind_ = kind;
  detail_ = detail;
}

void FrameTimings::write(const std::map<std::string, std::string>& facts) {
  if (!enabled() || path_.empty()) return;
  writeFileAtomically(path_, json(facts) + "\n");
}

std::string FrameTimings::json(const std::map<std::string, std::string>& facts) {
  if (!enabled()) return "{}";
  Renderer::finish();
  collectGpu();
  nlohmann::ordered_json out;
  for (const auto& [key, value] : facts) out[key] = value;
  out["frames_drawn"] = total_.size();
  nlohmann::ordered_json phases = nlohmann::ordered_json::array();
  for (const std::string& name : order_) {
    std::vector<double> values = ms_.at(name);
    values.resize(total_.size(), 0.0);
    nlohmann::ordered_json phase = summary(values);
    phase["name"] = name;
    // The GPU's own time of the phase (frames whose result came; the first left out as above).
    if (const auto gpu = gpuMs_.find(name); gpu != gpuMs_.end()) {
      std::vector<double> arrived;
      for (std::size_t k = 1; k < gpu->second.size(); ++k)
        if (gpu->second[k] >= 0) arrived.push_back(gpu->second[k]);
      const nlohmann::ordered_json g = summary(arrived, false);
      phase["gpu_median_ms"] = g["median_ms"];
      phase["gpu_p95_ms"] = g["p95_ms"];
    }
    phases.push_back(phase);
  }
  out["phases"] = phases;
  out["gpu_timer"] = gpu_ ? "GL_TIME_ELAPSED" : "none";
  out["frame"] = summary(total_);
  // Each kind's frames apart (the first frame of the run left out, as above): an interactive
  // frame's time against the refined one's is what progressive frames are for.
  nlohmann::ordered_json kinds = nlohmann::ordered_json::object();
  for (const char* kind : {"full", "interactive", "refined", "panel-only"}) {
    std::vector<double> values;
    std::map<std::string, int> qualities;
    for (std::size_t k = 1; k < total_.size(); ++k)
      if (kinds_[k] == kind) {
        values.push_back(total_[k]);
        if (!details_[k].empty()) ++qualities[details_[k]];
      }
    nlohmann::ordered_json entry = summary(values, false);
    if (!qualities.empty()) entry["qualities"] = qualities;
    kinds[kind] = entry;
  }
  out["kinds"] = kinds;
  return jsonText(out, 1);
}

}  // namespace eggshade
