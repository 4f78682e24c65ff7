// The Dear ImGui panel: edits the one Scene and the view options of a ViewerState live. Its
// sections are spread over viewer_panel.cpp (layout, shading, material, camera, stats),
// panel_lights.cpp, panel_probe.cpp and panel_scene.cpp.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/error_curve.hpp"
#include "app/layout_log.hpp"
#include "app/probe_tracker.hpp"
#include "app/viewer_state.hpp"

namespace eggshade {

// What the panel's Stats and Shaders sections show; filled by the loop.
struct PanelStats {
  double frameMs = 0;  // CPU time of the last drawn frame, input to swap
  std::size_t triangles = 0;
  std::string glRenderer, glVersion;
  int framebufferWidth = 0, framebufferHeight = 0;
  int samples = 0;  // MSAA of the window, 0: off
  bool debugContext = false;
  std::string shaderDirectory;                // --shaders DIR (watched), empty: the embedded shaders
  std::string shaderLog;                      // the last failed reload's compiler log; empty once it compiles
  std::optional<DifferenceStats> difference;  // of the difference view, when it is shown
};

class ViewerPanel {
 public:
  // `uiScale`: the monitor's content scale, for the panel's first size. `errorCurve`: the
  // measurement the Comparison section starts and plots.
  ViewerPanel(float uiScale, ErrorCurve& errorCurve) : uiScale_(uiScale), errorCurve_(errorCurve) {}

  // Builds this frame's panel (between ImGui::NewFrame and Render). Opening and saving scene
  // files happens here; their errors show in the panel.
  void build(ViewerState& state, const PanelStats& stats, const ProbeDisplay& probe);
  // A screenshot's outcome, shown in the Scene section.
  void setScreenshotResult(std::string text, bool failed);
  // Called when the recent-files list changed (to persist it).
  bool takeRecentChanged() { return std::exchange(recentChanged_, false); }
  // The outcome of the last Open, Save or screenshot: part of what the panel shows.
  const std::string& fileMessage() const { return fileMessage_; }
  // Where the panel and the Probe window were drawn in the last frame built (window
  // coordinates); empty when not drawn.
  const std::optional<ScreenRect>& panelRect() const { return panelRect_; }
  const std::optional<ScreenRect>& probeWindowRect() const { return probeRect_; }

 private:
  void shadingSection(ViewerState& state);
  void shadersSection(const PanelStats& stats);
  void probeSection(ViewerState& state, const ProbeDisplay& probe);
  void probeWindow(ViewerState& state, const ProbeDisplay& probe);
  void probeDetails(const ProbeDisplay& probe);
  void comparisonSection(ViewerState& state, const PanelStats& stats);
  void errorCurveSection(ViewerState& state);
  void lessonsSection(ViewerState& state);
  void materialSection(ViewerState& state);
  void lightsSection(ViewerState& state);
  void lightEditor(ViewerState& state, int index);
  void cameraSection(ViewerState& state);
  void sceneSection(ViewerState& state, bool focusPath);
  void statsSection(const PanelStats& stats);
  void controlsSection();
  void openScene(ViewerState& state, const std::string& path);
  void saveScene(ViewerState& state, const std::string& path);

  float uiScale_;
  ErrorCurve& errorCurve_;
  std::string path_;  // the Scene section's path field
  bool pathInitialised_ = false;
  std::string fileMessage_;
  bool fileFailed_ = false;
  bool showFileMessage_ = false;
  bool recentChanged_ = false;
  std::vector<std::filesystem::path> examples_;  // listed when the Examples combo opens
  std::optional<ScreenRect> panelRect_, probeRect_;
};

}  // namespace eggshade
