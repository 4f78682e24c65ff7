// The probe's JSON (docs/command-line.md, `eggshade probe`): printed by the command, written by
// the viewer's EGGSHADE_PROBE_LOG.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "core/frame_plan.hpp"
#include "core/lobe.hpp"
#include "core/probe.hpp"

namespace eggshade {

// One JSON object for pixel (x, y) of the frame `plan` describes: `probe` empty for the
// background, `pixel` the 8-bit colour read there, `lobe` the specular lobe there ("lobe").
std::string probeJson(const FramePlan& plan, int x, int y, const std::optional<ProbeResult>& probe,
                      const std::array<int, 3>& pixel,
                      const std::optional<SpecularLobe>& lobe = std::nullopt);

}  // namespace eggshade
