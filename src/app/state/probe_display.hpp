// What the Probe window shows of the probed point: plain data the loop's probe tracker fills
// (app/loop/probe_tracker.hpp) and the panel shows (app/panel/panel_probe.cpp).
#pragma once

#include <array>
#include <optional>

#include "core/lobe.hpp"
#include "core/probe.hpp"
#include "core/scene.hpp"
#include "core/terms.hpp"

namespace eggshade {

// What the Probe window shows.
struct ProbeDisplay {
  bool active = false;   // a point is probed
  bool visible = false;  // the point is in view: `result` is the probe of its pixel, `pixel` read there
  ProbeResult result;    // when not visible: the equation at the kept point and normal
  SpecularModel specular = SpecularModel::Blinn;
  int x = 0, y = 0;               // framebuffer pixel, from the top-left
  std::array<int, 3> pixel{};     // what the scene render wrote there (before overlays, panel)
  std::array<int, 3> expected{};  // what the shading mode writes by the probe's reckoning
  int terms = kAllTerms;
  bool normalsView = false;  // the pixel shows the normal as a colour, not the lighting
  bool wipe = false;         // the pixel lies in one part of a wipe
  // The specular lobe at the point (core/lobe) of the light chosen in the Probe window
  // (ViewOptions::lobeLight), else of the selected light when it is lit, else of the light
  // brightest in specular there; only while the point is visible (it needs its triangle).
  std::optional<SpecularLobe> lobe;
};

}  // namespace eggshade
