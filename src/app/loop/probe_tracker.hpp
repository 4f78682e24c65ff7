// The lighting probe in the viewer: a pick turned into a point kept in world space, followed as
// the camera and the lights move, explained at the pixel that shows it now, and logged.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "app/state/probe_display.hpp"
#include "app/state/viewer_state.hpp"
#include "core/egg.hpp"
#include "core/frame_plan.hpp"
#include "core/probe.hpp"
#include "gl/frame_target.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/overlays.hpp"

namespace eggshade {

class ProbeTracker {
 public:
  // EGGSHADE_PROBE_LOG=FILE: each new probe result is written there in the JSON of `eggshade
  // probe` (a debugging and testing hook; a file that cannot be written is reported once).
  ProbeTracker();

  // After the scene is drawn into `scene` and before anything is drawn over it: a pending pick
  // (window coordinates) becomes the state's probe point (or ends it, on the background), then
  // the kept point is explained at the pixel that shows it now, with the colour read there (the
  // scene is resolved for that when a pixel is read).
  void update(ViewerState& state, const FramePlan& plan, EggMeshCache& meshes, OffscreenTarget& scene,
              double windowWidth, double windowHeight);
  void pick(const ProbeRequest& request) { pending_ = request; }
  // A pick waits for the next scene drawn (the point is found in it).
  bool pending() const { return pending_.has_value(); }
  const ProbeDisplay& display() const { return display_; }
  // The arrows of the marker: N, V, then each light's L (in its colour) and H or R.
  std::vector<ProbeArrow> arrows(const FramePlan& plan) const;
  // The JSON of the last result, "hidden …" while the point is out of view: what the panel
  // shows changes with it.
  const std::string& signature() const { return signature_; }
  // A failure to write the log, once, for the panel's notice.
  std::optional<std::string> takeLogError() { return std::exchange(logError_, std::nullopt); }

 private:
  void log(const std::string& json);

  std::optional<ProbeRequest> pending_;
  ProbeDisplay display_;
  std::string signature_;
  std::string logPath_;
  std::optional<std::string> logError_;
  bool logFailed_ = false;
};

}  // namespace eggshade
