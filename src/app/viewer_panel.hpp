// The Dear ImGui panel: edits the one Scene and the view options of a ViewerState live.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <utility>

#include "app/viewer_state.hpp"
#include "core/probe.hpp"

namespace eggshade {

// What the panel's Stats section shows; filled by the loop.
struct PanelStats {
  double frameMs = 0;          // CPU time of the last drawn frame, input to swap
  std::size_t triangles = 0;
  std::string glRenderer, glVersion;
  int framebufferWidth = 0, framebufferHeight = 0;
  int samples = 0;             // MSAA of the window, 0: off
  bool debugContext = false;
  std::string shaderDirectory;  // --shaders DIR (watched), empty: the embedded shaders
  std::string shaderLog;        // the last failed reload's compiler log; empty once it compiles
};

// What the Probe section shows; computed by the loop from the mesh and the framebuffer.
struct ProbeDisplay {
  bool active = false;   // a point is probed
  bool visible = false;  // the point is in view: `result` is the probe of its pixel, `pixel` read there
  ProbeResult result;    // when not visible: the equation at the kept point and normal
  Shading shading = Shading::Phong;  // of the view, or of the split view's half, at the pixel
  SpecularModel specular = SpecularModel::Blinn;
  glm::dvec3 eye{0};
  int x = 0, y = 0;               // framebuffer pixel, from the top-left
  std::array<int, 3> pixel{};     // what the scene render wrote there (before overlays, panel)
  std::array<int, 3> expected{};  // what the shading mode writes by the probe's reckoning
  int terms = terms::kAll;
  bool normalsView = false;  // the pixel shows the normal as a colour, not the lighting
};

class ViewerPanel {
 public:
  // `uiScale`: the monitor's content scale, for the panel's first size.
  explicit ViewerPanel(float uiScale) : uiScale_(uiScale) {}

  // Builds this frame's panel (between ImGui::NewFrame and Render); marks the state changed on
  // every edit. Opening and saving scene files happens here; their errors show in the panel.
  void build(ViewerState& state, const PanelStats& stats, const ProbeDisplay& probe);
  // What the scene shows over the split view: the divider and the two shadings' names.
  void drawSplitDecorations(const ViewerState& state, double windowWidth, double windowHeight);
  // A screenshot's outcome, shown in the Scene section.
  void setScreenshotResult(std::string text, bool failed);
  // Called when the recent-files list changed (to persist it).
  bool takeRecentChanged() { return std::exchange(recentChanged_, false); }

 private:
  void shadingSection(ViewerState& state);
  void shadersSection(const PanelStats& stats);
  void probeSection(ViewerState& state, const ProbeDisplay& probe);
  void probeWindow(ViewerState& state, const ProbeDisplay& probe);
  void probeDetails(const ViewerState& state, const ProbeDisplay& probe);
  void comparisonSection(ViewerState& state);
  void materialSection(ViewerState& state);
  void lightsSection(ViewerState& state);
  void cameraSection(ViewerState& state);
  void sceneSection(ViewerState& state, bool focusPath);
  void statsSection(const PanelStats& stats);
  void controlsSection();
  void openScene(ViewerState& state, const std::string& path);
  void saveScene(ViewerState& state, const std::string& path);

  float uiScale_;
  std::string path_;            // the Scene section's path field
  bool pathInitialised_ = false;
  std::string fileMessage_;
  bool fileFailed_ = false;
  bool showFileMessage_ = false;
  bool recentChanged_ = false;
};

}  // namespace eggshade
