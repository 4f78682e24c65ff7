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

  // A probe click (window coordinates) becomes the state's probe point, found in `plan`, the
  // frame about to be drawn; a click on the background ends the probe. The loop calls it before
  // the frame's picture is recorded and its scene drawn: the frame shows the new point, and
  // nothing is written into the state while drawing.
  void pick(ViewerState& state, const ProbeRequest& request, const FramePlan& plan, EggMeshCache& meshes,
            double windowWidth, double windowHeight);
  // After the scene is drawn into `scene` and before anything is drawn over it: the kept point
  // explained at the pixel that shows it now, with the colour read there (the scene is resolved
  // for that when a pixel is read), and a click on the background logged with its pixel.
  void update(const ViewerState& state, const FramePlan& plan, EggMeshCache& meshes, OffscreenTarget& scene);
  // A pick waits for the scene drawn in its frame, whose pixels it reads.
  bool pending() const { return picked_; }
  const ProbeDisplay& display() const { return display_; }
  // The arrows of the marker: N, V, then each light's L (in its colour) and H or R.
  std::vector<ProbeArrow> arrows(const FramePlan& plan) const;
  // The JSON of the last result, "hidden …" while the point is out of view: what the panel
  // shows changes with it.
  const std::string& signature() const { return signature_; }
  // A failure to write the log, once, for the panel's notice: the loop takes it before the next
  // frame's picture is recorded.
  bool hasLogError() const { return logError_.has_value(); }
  std::optional<std::string> takeLogError() { return std::exchange(logError_, std::nullopt); }

 private:
  void log(const std::string& json);

  bool picked_ = false;
  std::optional<std::array<int, 2>> backgroundPick_;  // the pixel of a click on the background
  ProbeDisplay display_;
  std::string signature_;
  std::string logPath_;
  std::optional<std::string> logError_;
  bool logFailed_ = false;
};

}  // namespace eggshade
