// The viewer's frame loop as one class, split over six files (docs/development.md "Layout"): viewer.cpp
// owns its construction, the loop and the session the browser steps; viewer_frame.cpp draws a frame
// (the scene into its offscreen target, the composite, the panel); viewer_outputs.cpp its screenshots
// and layout log; viewer_progressive.cpp the progressive frames' reduced images (docs/performance.md);
// viewer_presentation.cpp presentation mode's window; viewer_export.cpp File > Export animation's frames.
// Internal to the viewer: only its files and `eggshade view` (app/commands/view_command.cpp) include it.
#pragma once

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/loop/frame_timings.hpp"
#include "app/loop/probe_tracker.hpp"
#include "app/loop/slice_tracker.hpp"
#include "app/loop/viewer_session.hpp"
#include "app/panel/panel_damage.hpp"
#include "app/panel/scene_decorations.hpp"
#include "app/panel/viewer_panel.hpp"
#include "app/state/animation_export.hpp"
#include "app/state/error_curve.hpp"
#include "app/state/errors.hpp"
#include "app/state/layout_log.hpp"
#include "app/state/shader_watcher.hpp"
#include "app/state/viewer_config.hpp"
#include "app/state/viewer_state.hpp"
#include "core/animation_export.hpp"
#include "core/atomic_file.hpp"
#include "core/damage.hpp"
#include "core/frame_plan.hpp"
#include "core/image.hpp"
#include "core/light_markers.hpp"
#include "core/progressive.hpp"
#include "core/scene_json.hpp"
#include "core/terminal_text.hpp"
#include "gl/debug.hpp"
#include "gl/framebuffer_read.hpp"
#include "gl/gpu_fence.hpp"
#include "gl/imgui_renderer.hpp"
#include "gl/loader.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/overlays.hpp"
#include "gl/renderer.hpp"
#include "platform/glfw_window.hpp"
#include "platform/imgui_platform.hpp"
#include "platform/imgui_pointer.hpp"
#include "platform/user_files.hpp"

namespace eggshade {

using Clock = std::chrono::steady_clock;

// ImGui updates hover and active highlights from the state of the previous frame, so after an
// input the panel is drawn a couple more times before the loop sleeps again.
constexpr int kSettleFrames = 2;

// What the scene's image depends on: when only the panel changes (a hover, a section opened,
// typing), the frame shows the kept image again instead of drawing the scene.
struct ScenePicture {
  FramePlan plan;
  bool wireframe, normals, lightMarkers;
  int selected;
  int hoveredMarker;  // the light whose marker is highlighted (under the pointer, or dragged)
  std::optional<ProbeAnchor> probe;
  int lobeLight;  // the Probe window's lobe is found as the scene is drawn (ProbeTracker::update)
  int shaderGeneration;
  bool operator==(const ScenePicture&) const = default;
};

// Everything a frame's pixels depend on: the loop draws when this differs from the last frame's.
struct Picture {
  ViewerState::Snapshot state;
  FramePlan plan;
  Size window;
  int shaderGeneration = 0;
  std::string probe, shaderLog, fileMessage;
  std::optional<DifferenceStats> difference;
  std::size_t errorPoints = 0;
  std::size_t slices = 0;  // the slice computed last (SliceDisplay::generation)
  bool operator==(const Picture&) const = default;
};

// Members are destroyed in reverse order: the panel's backends and every GL object go before
// the window, which owns the context.
class Viewer {
 public:
  // `dialect`: the GLSL of the window's context (the browser's is GLSL ES 3.00). `files`: what
  // opening and saving a scene file mean (nullptr: the desktop's files, DiskFiles).
  Viewer(const Invocation& inv, Scene scene, GlslDialect dialect = GlslDialect::Core330,
         std::unique_ptr<FileActions> files = nullptr);
  int run();
  // run() in parts, for a loop the viewer does not own (the browser's: app/loop/viewer_session.hpp).
  // Two frames of the panel that are never shown (ImGui sizes new windows in their first frame).
  void prepare();
  // How the loop waits before the next step.
  ViewerSession::Wait nextWait() const;
  // One turn of the loop after its wait: input, shader reloads, and a frame when the picture
  // changed (always with `drawAnyway`). False when the viewer is done: --frames K drawn, or quit.
  bool step(bool drawAnyway = false);
  // The exit status once the loop is over (a failed --screenshot, GL errors in a debug run).
  int exitStatus();
  ViewerState& state() { return state_; }
  Size framebufferSize() const { return window_.framebufferSize(); }
  long framesDrawn() const { return drawn_; }
  bool hasEvents() const { return window_.hasEvents(); }
  bool glFailed() const { return glFailed_; }
  void setBenchFrames(ViewerSession::BenchFrames frames) { bench_ = frames; }
  const ViewerSession::FrameReport& lastFrame() const { return lastFrame_; }
  void startPhaseTimings() { timings_.enable(""); }
  std::string phaseTimings() { return timings_.json(timingFacts()); }
  // The --screenshot write still under way when run() returns (invalid when there is none).
  std::future<void> takeCommandLineScreenshot() { return std::move(commandLineScreenshot_); }

 private:
  // ImGui's windows' places and sizes into imgui.ini: when ImGui asks (WantSaveIniSettings), or
  // `now` (at the end); ViewerConfig writes only a changed layout.
  void keepImGuiLayout(bool now);
  // The frame the state asks for at the window's current size.
  FramePlan plan() const;
  // Where the egg is framed: the window beside the panel and beside a docked Probe window, which
  // docks or undocks only while `pointer` is not over the scene (the egg never moves under it).
  void placeSceneArea(const Size& window, const ImVec2& pointer);
  Picture picture(const FramePlan& plan) const;
  // Whether a frame drawn now would differ from the last one (or input is still settling).
  bool wantsFrame() const;
  void frame(bool fixedRun, bool lastFixedFrame, double seconds);
  // The scene (egg, probe, overlays) into the offscreen scene target, resolved where it can have
  // changed since the last scene drawn.
  // Where the panel-only benchmark puts the pointer this frame (none otherwise).
  std::optional<ImVec2> benchPointer() const;
  // A light marker's radius in framebuffer pixels (core/light_markers.hpp's points).
  double markerPixels() const;
  // Window point (x, y) in `plan`'s pixels.
  glm::dvec2 planPixel(const FramePlan& plan, double x, double y) const;
  // The light whose marker the last scene drawn shows at window point (x, y); −1 for none.
  int markerUnder(double x, double y) const;
  // Where a grabbed marker's light goes for the pointer at window point (x, y): over its sphere,
  // under the pointer (ViewerState::MarkerPlacer).
  std::optional<glm::dvec2> grabbedLightAngles(int light, double x, double y) const;
  // The marker to highlight this frame: the dragged light's, or the one under the pointer.
  void updateHoveredMarker(bool mouseCaptured, const ImVec2& pointer);
  // viewer_equation.cpp: the panel's compile request and a scene's equation that came another
  // way, compiled before the frame is planned; the watchdog after a frame drew the equation.
  void serviceEquation();
  void watchEquation(const FramePlan& plan, double seconds);
  // Draws the scene into its target and adds to `damage` the window's pixels it changed.
  void drawScene(const FramePlan& plan, Damage& damage);
  // What of the scene's image can change while its regions and background stay: the egg (its
  // bounding capsule, the normals' lines included), the light markers (a selected one's rim
  // included) and the probe's arrows, each a box of its own (a light far from the egg would make
  // their common box most of the window). Everything else is the background.
  static std::vector<PixelRect> changingPixels(const FramePlan& plan, const std::optional<ProbeAnchor>& probe,
                                               double markerPixels);
  // Whether two plans' images differ only where changingPixels says: the same regions, layout and
  // background.
  static bool sameBackground(const FramePlan& a, const FramePlan& b);
  // What this frame's input is, for the progressive frames' choice (`sceneChanged`: the scene's
  // image must change); `events`: this frame's (nullptr between frames: none).
  FrameInput frameInput(bool sceneChanged, const std::vector<InputEvent>* events) const;
  // The scene at a reduced `quality` (docs/performance.md "Progressive frames"): drawn into the
  // small target, scaled over the scene's resolved colour; `damage` gets the regions it covers.
  void drawReducedScene(const FrameQuality& quality, const FramePlan& fullPlan, Damage& damage);
  // A frame's cost for the progressive frames' ladder (`drawnAt`: the quality it drew the scene at,
  // none when it did not; `checkMs`: the damage check's time, the tests', left out). On the
  // desktop the frame's own time, input to present; in the page the time until the GL has drawn
  // it, which a later frame learns (measurePreviousFrame()).
  void measureFrame(Clock::time_point start, const std::optional<FrameQuality>& drawnAt, double checkMs);
  void measurePreviousFrame(Clock::time_point start);
  // The page: a frame's fence is not passed yet. The loop keeps stepping (frames with nothing new
  // cost next to nothing) so that no sleep becomes part of the measured cost.
  bool awaitingFrameCost() const;
  void recordCost(const FrameQuality& quality, double ms);
  // The frame's kind, for --timings and lastFrame(): full, interactive, refined or panel-only.
  void tagFrame(const std::optional<FrameQuality>& quality);
  // The wireframe, the normals, the light markers (`markerPixels` their radius in `plan`'s pixels)
  // and the probe's arrows, as the view asks, over the scene drawn into `target`.
  void drawOverlays(const FramePlan& plan, const FrameTarget& target, double markerPixels);
  // The kept scene image into `framebuffer` (the window), all of it or `rect`: the scene's
  // resolved colour, or a progressive frame's reduced image scaled up.
  void showKept(unsigned framebuffer, const PixelRect* rect);
  // The scene's kept image and the panel into the window where `damage` says.
  void composite(const Damage& damage);
  // EGGSHADE_CHECK_DAMAGE=1: the window's image against the same frame drawn whole offscreen.
  void checkDamage(const Damage& damage);
  // Shows the frame: a swap, or the damaged regions (all of them after an expose).
  void present(const Damage& damage, bool newSize);
  // The multisampled target of the framebuffer's size the scene is drawn into.
  OffscreenTarget& sceneTarget(const Size& framebuffer);
  void saveScreenshot(const FrameTarget& target, const std::string& path,
                      bool fromCommandLine);  // "": F12's name
  // EGGSHADE_LAYOUT_LOG=FILE: where the panel and the egg are, written when it changes.
  void writeLayout(const FramePlan& plan, const Size& window, const std::vector<CanvasText>& canvasTexts);
  // What --timings writes besides the times: the framebuffer, samples, layout, present, renderer.
  std::map<std::string, std::string> timingFacts() const;
  // File > Export animation: between frames, a few of its frames drawn and encoded; the file
  // written once the last is (viewer_export.cpp).
  void stepAnimationExport();
  // GL errors so far: in a debug run reported as they come; any makes the exit status 1.
  void checkGl(const char* where);
  // Between frames: a UI scale step asked for (Ctrl+= / Ctrl+- / Ctrl+0) rasterises the fonts again.
  void applyUiScaleRequest();
  // Presentation mode (app/loop/viewer_presentation.cpp): between frames, the window fullscreen or
  // back and the presentation's UI scale or the usual one, as the state asks; a fullscreen the
  // browser or the window manager ended ends presentation mode too.
  void applyPresentation();
  // The fonts rasterised again at UI scale setting `scale`, and what depends on them.
  void useUiScale(float scale);
  // Ctrl+= / Ctrl+- chose `scale`: kept as the usual setting, or presenting as presentation mode's.
  void keepUiScale(float scale);
  // How long the loop may sleep while idle: the shader watch, the next toast
  // to go; nullopt: until the next event.
  std::optional<double> idleTimeout() const;
  double now() const { return std::chrono::duration<double>(Clock::now() - started_).count(); }

  const Invocation& inv_;
  std::unique_ptr<FileActions> files_;  // before the panel, which holds it
  bool debug_;
  GlfwWindow window_;
  int glVersion_;
  ViewerState state_;
  std::optional<GlDebugMessenger> messenger_;
  EggMeshCache meshes_;  // the one CPU mesh of the renderer, the probe and the overlays
  std::optional<Renderer> renderer_;
  std::optional<Overlays> overlays_;
  ViewerConfig config_;
  std::optional<ImGuiPlatform> imguiPlatform_;
  ImGuiPointer imguiPointer_;  // the pointer ImGui is shown: at the frame's button events
  std::optional<ImGuiRenderer> imguiRenderer_;
  std::unique_ptr<OffscreenTarget> scene_;  // the scene's image, multisampled and resolved
  std::optional<ScenePicture> sceneDrawn_;  // what it shows
  FrameQuality drawnQuality_;               // and at which quality (full, or a progressive frame's)
  ProgressiveFrames progressive_;
  std::unique_ptr<OffscreenTarget> reduced_;  // a progressive frame's reduced image (one sample)
  bool keptReduced_ = false;                  // the image shown is reduced_'s, scaled (showKept)
  ViewerSession::FrameReport lastFrame_;      // what the last frame was (tagFrame)
  int hoveredMarker_ = -1;                    // the light whose marker is highlighted
  struct SceneEdges {
    double left, right;  // the scene area's, window coordinates
    int windowWidth;
  };
  std::optional<SceneEdges> sceneEdges_;       // as placeSceneArea last set them
  std::vector<PixelRect> resolvedLast_;        // what changingPixels was for it
  std::vector<PixelRect> resolvedIntoWindow_;  // this frame's scene boxes resolved into the window
  // docs/viewer.md "The viewer's frame": the window keeps its pixels (GLX_MESA_copy_sub_buffer) and a
  // frame redraws and shows only what changed, or (false) every frame is whole and swapped.
  bool presentRegions_ = false;
  Size windowDrawn_;         // the size of the window's last frame (0 x 0: none yet)
  bool showAll_ = false;     // the window was exposed: all of the kept frame to be shown again
  bool swappedLast_ = true;  // the last frame was swapped: the back buffer's pixels are undefined
  PanelDamage panelDamage_;
  struct DamageCheck {
    bool enabled = false;
    std::optional<std::string> failure;  // the first frame that differed, and where
  } damageCheck_;
  int sceneSamples_ = 0;
  // EGGSHADE_BENCH_PANEL_ONLY=1, EGGSHADE_BENCH_INTERACTIVE=1, or the page's frame timing
  ViewerSession::BenchFrames bench_ = ViewerSession::BenchFrames::None;
  FrameTimings timings_;
  AnimationExportJob animationExport_;  // File > Export animation: before the panel, which holds it
  std::optional<ViewerPanel> panel_;
  PanelStats stats_;
  ShaderWatcher shaders_;
  int shaderGeneration_ = 0;  // counts reloads: the programs changed, so the picture did
  ProbeTracker probe_;
  SliceTracker slice_;
  ErrorCurve errorCurve_;
  std::optional<OffscreenTarget> errorCurveTarget_;  // while errorCurve_ runs: its images are drawn there
  std::optional<AnimationExport> exporting_;         // the export's encoder while animationExport_ runs
  int exportingGeneration_ = 0;                      // which of animationExport_'s orders it is
  std::optional<OffscreenTarget> exportTarget_;      // its frames are drawn there, at the export's size
  EggMeshCache exportMeshes_;                        // its meshes (subdivisions steps N every frame)
  Picture lastDrawn_;
  int settle_ = kSettleFrames;
  std::string title_;
  std::string layoutLogPath_, lastLayout_;
  bool glFailed_ = false;
  std::string firstGlError_;
  long drawn_ = 0;              // frames drawn by step()
  Clock::time_point lastStep_;  // when step() last drew (or found the window minimised)
#ifdef __EMSCRIPTEN__
  // The page's frame whose cost a fence will tell (measurePreviousFrame): when it began, at which
  // quality, how long its damage check took.
  GpuFence frameFence_;
  Clock::time_point awaitedFrameStart_;
  std::optional<FrameQuality> awaitingCost_;
  double awaitedCheckMs_ = 0;
#endif
  std::optional<std::string> screenshotError_;
  std::future<void> commandLineScreenshot_;  // --screenshot: encoded and written off this thread
  Clock::time_point started_ = Clock::now();
  struct Presentation {
    bool on = false;          // what the window and the UI scale were last set for
    bool fullscreen = false;  // the window was seen fullscreen since
    float usualScale = 1;     // the UI scale setting to go back to
  } presentation_;
};

}  // namespace eggshade
