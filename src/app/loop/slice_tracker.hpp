// The intensity slice in the viewer: computed again after a frame whose plan, line or probe
// changed, in the frame's GL, with the frame's renderer (gl/slice_drawing.hpp).
#pragma once

#include <chrono>
#include <optional>

#include "app/state/probe_display.hpp"
#include "app/state/slice_display.hpp"
#include "app/state/viewer_state.hpp"
#include "core/egg.hpp"
#include "core/frame_plan.hpp"
#include "gl/renderer.hpp"
#include "gl/slice_drawing.hpp"

namespace eggshade {

class SliceTracker {
 public:
  // After a frame drawn with `plan`: the slice again when it is shown and what it shows changed,
  // at most every kInterval (a drag of the camera or a light, animated lights): six more images
  // a frame would slow the frame rate down on a software rasteriser. The images are kept while
  // the plan stays: a new line across them is only read.
  // True when it computed one.
  bool update(const ViewerState& state, const FramePlan& plan, EggMeshCache& meshes, Renderer& renderer,
              int samples, const ProbeDisplay& probe, int shaderGeneration);
  // Shown, and what it shows changed since it was computed: the loop draws another frame.
  bool stale(const ViewerState& state, const FramePlan& plan, const ProbeDisplay& probe,
             int shaderGeneration) const;
  const SliceDisplay& display() const { return display_; }

  static constexpr std::chrono::milliseconds kInterval{250};

 private:
  struct Inputs {
    FramePlan plan;
    std::optional<SliceAnchor> line;
    bool probeVisible = false;
    int probeX = 0, probeY = 0;
    int shaderGeneration = 0;
    bool operator==(const Inputs&) const = default;
  };
  static Inputs inputsOf(const ViewerState& state, const FramePlan& plan, const ProbeDisplay& probe,
                         int shaderGeneration);

  // The images of the region sliced, and what they were drawn from.
  struct KeptImages {
    FramePlan plan;
    std::size_t region = 0;
    int shaderGeneration = 0;
    SliceImages images;
  };
  std::optional<KeptImages> kept_;
  std::optional<Inputs> computed_;
  std::chrono::steady_clock::time_point last_{};
  SliceDisplay display_;
};

}  // namespace eggshade
