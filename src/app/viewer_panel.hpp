// The Dear ImGui panel: edits the one Scene and the view options of a ViewerState live.
#pragma once

#include <cstddef>
#include <string>
#include <utility>

#include "app/viewer_state.hpp"

namespace eggshade {

// What the panel's Stats section shows; filled by the loop.
struct PanelStats {
  double frameMs = 0;          // CPU time of the last drawn frame, input to swap
  std::size_t triangles = 0;
  std::string glRenderer, glVersion;
  int framebufferWidth = 0, framebufferHeight = 0;
  int samples = 0;             // MSAA of the window, 0: off
  bool debugContext = false;
};

class ViewerPanel {
 public:
  // `uiScale`: the monitor's content scale, for the panel's first size.
  explicit ViewerPanel(float uiScale) : uiScale_(uiScale) {}

  // Builds this frame's panel (between ImGui::NewFrame and Render); marks the state changed on
  // every edit. Opening and saving scene files happens here; their errors show in the panel.
  void build(ViewerState& state, const PanelStats& stats);
  // What the scene shows over the split view: the divider and the two shadings' names.
  void drawSplitDecorations(const ViewerState& state, double windowWidth, double windowHeight);
  // A screenshot's outcome, shown in the Scene section.
  void setScreenshotResult(std::string text, bool failed);
  // Called when the recent-files list changed (to persist it).
  bool takeRecentChanged() { return std::exchange(recentChanged_, false); }

 private:
  void shadingSection(ViewerState& state);
  void comparisonSection(ViewerState& state);
  void materialSection(ViewerState& state);
  void lightsSection(ViewerState& state);
  void cameraSection(ViewerState& state);
  void sceneSection(ViewerState& state);
  void statsSection(const PanelStats& stats);
  void controlsSection();
  void openScene(ViewerState& state, const std::string& path);
  void saveScene(ViewerState& state, const std::string& path);

  float uiScale_;
  std::string path_;            // the Scene section's path field
  bool pathInitialised_ = false;
  std::string fileMessage_;
  bool fileFailed_ = false;
  bool recentChanged_ = false;
};

}  // namespace eggshade
