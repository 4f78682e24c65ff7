// `eggshade view`: the window, the renderer, the overlays and the panel, and the event loop that
// draws a frame only when what it would show differs from what the last one showed.
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/error_curve.hpp"
#include "app/errors.hpp"
#include "app/frame_timings.hpp"
#include "app/layout_log.hpp"
#include "app/probe_tracker.hpp"
#include "app/scene_decorations.hpp"
#include "app/shader_watcher.hpp"
#include "app/viewer_config.hpp"
#include "app/viewer_panel.hpp"
#include "app/viewer_session.hpp"
#include "app/viewer_state.hpp"
#include "core/atomic_file.hpp"
#include "core/frame_plan.hpp"
#include "core/image.hpp"
#include "core/scene_json.hpp"
#include "gl/debug.hpp"
#include "gl/framebuffer_read.hpp"
#include "gl/imgui_renderer.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/overlays.hpp"
#include "gl/renderer.hpp"
#include "platform/glfw_window.hpp"
#include "platform/imgui_platform.hpp"
#include "platform/user_files.hpp"

namespace eggshade {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kDefaultSamples = 4;
// ImGui updates hover and active highlights from the state of the previous frame, so after an
// input the panel is drawn a couple more times before the loop sleeps again.
constexpr int kSettleFrames = 2;
// While a text field is edited its cursor blinks: the loop wakes this often to draw it.
constexpr double kCursorBlinkSeconds = 0.5;

// eggshade-YYYYmmdd-HHMMSS.png in the working directory, with -2, -3… if taken.
std::string screenshotName() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  std::string name = std::string("eggshade-") + stamp + ".png";
  for (int k = 2; fs::exists(name); ++k)
    name = std::string("eggshade-") + stamp + "-" + std::to_string(k) + ".png";
  return name;
}

std::string absolute(const std::string& path) {
  std::error_code error;
  const fs::path p = fs::absolute(path, error);
  return error ? path : p.string();
}

WindowOptions windowOptions(const Invocation& inv, bool debug) {
  WindowOptions o;
  o.width = inv.common.width;
  o.height = inv.common.height;
  // The window's own framebuffer has one sample: the scene is drawn multisampled offscreen and
  // resolved into it once, and the panel, drawn on top, pays for one sample a pixel, not four.
  o.samples = 0;
  o.debug = debug;
  o.title = "eggshade";
  return o;
}

// What the scene's image depends on: when only the panel changes (a hover, a section opened,
// typing), the frame shows the kept image again instead of drawing the scene.
struct ScenePicture {
  FramePlan plan;
  bool wireframe, normals, lightMarkers;
  int selected;
  std::optional<ProbeAnchor> probe;
  int shaderGeneration;
  bool operator==(const ScenePicture& o) const {
    return plan == o.plan && wireframe == o.wireframe && normals == o.normals &&
           lightMarkers == o.lightMarkers && selected == o.selected && probe == o.probe &&
           shaderGeneration == o.shaderGeneration;
  }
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
  bool operator==(const Picture& o) const {
    return state == o.state && plan == o.plan && window.width == o.window.width &&
           window.height == o.window.height && shaderGeneration == o.shaderGeneration && probe == o.probe &&
           shaderLog == o.shaderLog && fileMessage == o.fileMessage && difference == o.difference &&
           errorPoints == o.errorPoints;
  }
  bool operator!=(const Picture& o) const { return !(*this == o); }
};

// What of the scene's image can change while its regions and background stay: the egg (its
// bounding sphere, the normals' lines included), the light markers (a selected one's rim
// included) and the probe's arrows. Everything else is the background.
PixelRect changingPixels(const FramePlan& plan, const std::optional<ProbeAnchor>& probe) {
  PixelRect box;
  for (const ViewRegion& r : plan.regions) {
    box = unite(box, sphereBox(r, glm::dvec3(0), kEggBoundingRadius + Overlays::kNormalLength));
    for (const LitLight& lit : plan.lighting.lights)
      box = unite(box, sphereBox(r, lit.position, 1.4 * Overlays::kMarkerRadius));
    if (probe) box = unite(box, sphereBox(r, probe->position, Overlays::kProbeArrowLength));
  }
  return box;
}

// Whether two plans' images differ only where changingPixels says: the same regions, layout and
// background.
bool sameBackground(const FramePlan& a, const FramePlan& b) {
  if (a.width != b.width || a.height != b.height || a.background != b.background || a.layout != b.layout ||
      a.regions.size() != b.regions.size())
    return false;
  for (std::size_t k = 0; k < a.regions.size(); ++k)
    if (!(a.regions[k].scissor == b.regions[k].scissor) ||
        !(a.regions[k].viewport == b.regions[k].viewport) ||
        a.regions[k].difference != b.regions[k].difference)
      return false;
  return true;
}

// Members are destroyed in reverse order: the panel's backends and every GL object go before
// the window, which owns the context.
class Viewer {
 public:
  // `dialect`: the GLSL of the window's context (the browser's is GLSL ES 3.00).
  Viewer(const Invocation& inv, Scene scene, GlslDialect dialect = GlslDialect::Core330);
  int run();
  // run() in parts, for a loop the viewer does not own (the browser's: app/viewer_session.hpp).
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
  // The --screenshot write still under way when run() returns (invalid when there is none).
  std::future<void> takeCommandLineScreenshot() { return std::move(commandLineScreenshot_); }

 private:
  // The frame the state asks for at the window's current size.
  FramePlan plan() const;
  // Where the egg is framed: the window beside the panel (and beside the Probe window when it
  // stands at the right edge).
  void placeSceneArea(const Size& window);
  Picture picture(const FramePlan& plan) const;
  // Whether a frame drawn now would differ from the last one (or input is still settling).
  bool wantsFrame() const;
  void frame(bool fixedRun, bool lastFixedFrame, double seconds);
  // The scene (egg, probe, overlays) into the offscreen scene target, resolved where it can have
  // changed since the last scene drawn.
  void drawScene(const FramePlan& plan);
  // The multisampled target of the framebuffer's size the scene is drawn into.
  OffscreenTarget& sceneTarget(const Size& framebuffer);
  void saveScreenshot(const FrameTarget& target, const std::string& path, bool fromCommandLine);
  // EGGSHADE_LAYOUT_LOG=FILE: where the panel and the egg are, written when it changes.
  void writeLayout(const FramePlan& plan, const Size& window);
  // GL errors so far: in a debug run reported as they come; any makes the exit status 1.
  void checkGl(const char* where);
  // Between frames: a UI scale step asked for (Ctrl+= / Ctrl+- / Ctrl+0) rasterises the fonts again.
  void applyUiScaleRequest();
  // How long the loop may sleep while idle: the cursor's blink, the shader watch, the next toast
  // to go; nullopt: until the next event.
  std::optional<double> idleTimeout(bool typing) const;
  double now() const { return std::chrono::duration<double>(Clock::now() - started_).count(); }

  const Invocation& inv_;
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
  std::optional<ImGuiRenderer> imguiRenderer_;
  std::unique_ptr<OffscreenTarget> scene_;  // the scene's image, multisampled and resolved
  std::optional<ScenePicture> sceneDrawn_;  // what it shows
  PixelRect resolvedLast_;                  // what changingPixels was for it
  int sceneSamples_ = 0;
  bool panelOnlyFrames_ = false;  // EGGSHADE_BENCH_PANEL_ONLY=1
  FrameTimings timings_;
  std::optional<ViewerPanel> panel_;
  PanelStats stats_;
  ShaderWatcher shaders_;
  int shaderGeneration_ = 0;  // counts reloads: the programs changed, so the picture did
  ProbeTracker probe_;
  ErrorCurve errorCurve_;
  Picture lastDrawn_;
  int settle_ = kSettleFrames;
  std::string title_;
  std::string layoutLogPath_, lastLayout_;
  bool glFailed_ = false;
  std::string firstGlError_;
  long drawn_ = 0;              // frames drawn by step()
  Clock::time_point lastStep_;  // when step() last drew (or found the window minimised)
  std::optional<std::string> screenshotError_;
  std::future<void> commandLineScreenshot_;  // --screenshot: encoded and written off this thread
  Clock::time_point started_ = Clock::now();
};

Viewer::Viewer(const Invocation& inv, Scene scene, GlslDialect dialect)
    : inv_(inv),
      debug_(glDebugRequested()),
      window_(windowOptions(inv, debug_)),
      glVersion_(loadGlFunctions(&GlfwWindow::getProcAddress)),
      state_(std::move(scene), inv.common.scenePath.value_or("")),
      shaders_(inv.common.shaderDirectory) {
  if (const char* path = std::getenv("EGGSHADE_LAYOUT_LOG")) layoutLogPath_ = path;
  // bench/run.py times panel-only frames (a hover, a section opened) as `--frames K` with this
  // set: the scene is drawn once and then reused, as when only the panel changes.
  if (const char* v = std::getenv("EGGSHADE_BENCH_PANEL_ONLY")) panelOnlyFrames_ = std::string(v) == "1";
  if (inv.timings) timings_.enable(*inv.timings);
  if (!glVersion_) throw std::runtime_error("the window's context does not provide OpenGL 3.3 core");
  // --samples as render checks it (README "Command line"): more than the GL can do is an error.
  const int maxSamples = std::max(queryFramebufferLimits().maxSamples, 1);
  if (inv.common.samples && *inv.common.samples > maxSamples)
    throw std::runtime_error("--samples " + std::to_string(*inv.common.samples) +
                             " is more than this GL supports (at most " + std::to_string(maxSamples) + ")");
  messenger_.emplace(debug_);
  const ShaderLibrary library =
      (inv.common.shaderDirectory ? ShaderLibrary(*inv.common.shaderDirectory) : ShaderLibrary())
          .withDialect(dialect);
  renderer_.emplace(library, ShaderFallback::Embedded);  // the viewer goes on with a broken file
  overlays_.emplace(library);
  state_.view.terms = inv.common.termMask;
  state_.view.layout = inv.common.layout;
  state_.view.left = inv.common.left;
  state_.view.right = inv.common.right;
  state_.view.diffGain = inv.common.diffGain;
  parseLanguage(inv.language, state_.view.language);
  if (inv.lesson > 0) state_.startLesson(inv.lesson - 1);
  state_.setRecentFiles(config_.readRecentFiles());
  if (inv.common.scenePath) {  // opened: a recent file from now on, kept with its absolute path
    state_.addRecentFile(*inv.common.scenePath);
    config_.writeRecentFiles(state_.recentFiles());
  }
  imguiPlatform_.emplace(window_, config_.imguiIniPath(), config_.readUiScale());
  imguiRenderer_.emplace();
  panel_.emplace(imguiPlatform_->uiScale(), errorCurve_);
  panel_->setMonospaceFont(imguiPlatform_->monospaceFont());
  stats_.font = imguiPlatform_->fontDescription();
  if (shaders_.watching()) stats_.shaderDirectory = shaders_.directory();
  stats_.glRenderer = glRendererString();
  stats_.glVersion = glVersionString();
  // The scene target's samples: --samples as asked (checked above), the default where the GL can.
  sceneSamples_ = inv.common.samples.value_or(std::min(kDefaultSamples, maxSamples));
  stats_.samples = sceneSamples_ > 1 ? sceneSamples_ : 0;
  stats_.debugContext = isDebugContext();
}

void Viewer::applyUiScaleRequest() {
  const std::optional<ViewerState::UiScaleRequest> request = state_.takeUiScaleRequest();
  if (!request) return;
  const float from = request->reset ? 1.0f : imguiPlatform_->userScale();
  const float scale = request->steps == 0 ? from : steppedUiScale(from, request->steps);
  if (scale != imguiPlatform_->userScale()) {
    imguiPlatform_->setUserScale(scale);
    imguiRenderer_->reloadFonts();
    panel_->setUiScale(imguiPlatform_->uiScale());
    panel_->setMonospaceFont(imguiPlatform_->monospaceFont());
    config_.writeUiScale(scale);
  }
  state_.toasts.post("UI scale " + std::to_string(static_cast<int>(scale * 100 + 0.5f)) + " %");
  settle_ = kSettleFrames;  // ImGui lays the windows out again at the new size
}

std::optional<double> Viewer::idleTimeout(bool typing) const {
  std::optional<double> timeout;
  const auto sooner = [&](double seconds) { timeout = timeout ? std::min(*timeout, seconds) : seconds; };
  if (typing) sooner(kCursorBlinkSeconds);
  if (shaders_.watching()) sooner(ShaderWatcher::kPollSeconds);  // the directory is looked at while idle
  if (const std::optional<double> expiry = state_.toasts.nextExpiry())
    sooner(std::max(0.0, *expiry - now()) + 0.01);
  return timeout;
}

FramePlan Viewer::plan() const {
  const Size fb = window_.framebufferSize();
  const int width = std::max(1, fb.width), height = std::max(1, fb.height);
  return planFrame(state_.drawnScene(), state_.frameOptions(width, height), width, height);
}

void Viewer::placeSceneArea(const Size& window) {
  // A little air between the panel and the egg's frame. The Probe window is docked when it stands
  // in the right half (where it opens): the area ends before it. An area narrower than kMinWidth
  // would show too little of the egg: the Probe window then floats over the scene, and without
  // room even beside the panel the egg takes the whole window (the panel over it).
  constexpr double kGap = 8, kMinWidth = 200;
  double left = 0, right = window.width;
  if (const auto& panel = panel_->panelRect()) left = panel->x + panel->width + kGap;
  if (const auto& probe = panel_->probeWindowRect())
    if (probe->x > window.width / 2 && probe->x - kGap - left >= kMinWidth) right = probe->x - kGap;
  if (right - left < kMinWidth) left = 0, right = window.width;
  state_.setSceneArea(left, 0, right - left, window.height);
}

Picture Viewer::picture(const FramePlan& plan) const {
  return {state_.snapshot(),          plan,
          window_.windowSize(),       shaderGeneration_,
          probe_.signature(),         stats_.shaderLog,
          panel_->fileMessage(),      stats_.difference,
          errorCurve_.points().size()};
}

bool Viewer::wantsFrame() const {
  return window_.hasEvents() || settle_ > 0 || state_.view.animateLights || errorCurve_.running() ||
         picture(plan()) != lastDrawn_;
}

void Viewer::checkGl(const char* where) {
  messenger_->checkErrors(where);
  for (const std::string& e : messenger_->takeErrors()) {
    if (debug_) reportError("GL error: " + e);
    if (!glFailed_) firstGlError_ = e;
    glFailed_ = true;
  }
}

OffscreenTarget& Viewer::sceneTarget(const Size& fb) {
  if (!scene_ || scene_->width() != fb.width || scene_->height() != fb.height) {
    scene_.reset();  // its memory goes before the new one's is asked for
    scene_ = std::make_unique<OffscreenTarget>(fb.width, fb.height, sceneSamples_);
    sceneDrawn_.reset();
  }
  return *scene_;
}

void Viewer::drawScene(const FramePlan& plan) {
  OffscreenTarget& scene = *scene_;
  const FrameTarget target = scene.target();
  renderer_->draw(plan, meshes_, target);
  // A combination first drawn after a --shaders edit that did not compile: shown like a reload's log.
  if (std::string log = renderer_->takeFallbackLog(); !log.empty()) stats_.shaderLog = std::move(log);
  const Size win = window_.windowSize();
  probe_.update(state_, plan, meshes_, scene, win.width, win.height);
  if (auto error = probe_.takeLogError()) {  // said in the panel and on stderr; the viewer goes on
    reportWarning(*error);
    state_.setNotice(*error);
  }
  timings_.lap("scene");
  const ViewOptions& view = state_.view;
  if (view.wireframe) overlays_->drawWireframe(plan, target, meshes_);
  if (view.normals) overlays_->drawNormals(plan, target, meshes_);
  if (view.lightMarkers) overlays_->drawLightMarkers(plan, target, state_.selectedLight());
  if (probe_.display().active)
    overlays_->drawProbe(plan, target, glm::vec3(state_.probe()->position), probe_.arrows(plan));
  timings_.lap("overlays");
  // Only the pixels that can have changed are resolved: on a software rasteriser a whole
  // multisampled frame's resolve costs as much as drawing the egg.
  const PixelRect changing = changingPixels(plan, state_.probe());
  if (sceneDrawn_ && sameBackground(sceneDrawn_->plan, plan))
    scene.resolve(unite(changing, resolvedLast_));
  else
    scene.resolve();
  resolvedLast_ = changing;
  timings_.lap("resolve");
}

void Viewer::writeLayout(const FramePlan& plan, const Size& window) {
  if (layoutLogPath_.empty()) return;
  ScreenLayout layout = screenLayout(plan, window.width, window.height);
  layout.panel = panel_->panelRect();
  layout.probeWindow = panel_->probeWindowRect();
  layout.dialog = panel_->dialogRect();
  layout.widgets = panel_->widgets();
  for (const Toasts::Toast& t : state_.toasts.shown()) layout.toasts.push_back(t.text);
  layout.overflow = panel_->overflow();
  layout.uiScale = imguiPlatform_->userScale();
  // The scene area: what the regions' viewports cover together.
  int x0 = plan.width, y0 = plan.height, x1 = 0, y1 = 0;
  for (const ViewRegion& r : plan.regions) {
    x0 = std::min(x0, r.viewport.x), y0 = std::min(y0, r.viewport.y);
    x1 = std::max(x1, r.viewport.x + r.viewport.width), y1 = std::max(y1, r.viewport.y + r.viewport.height);
  }
  if (x1 > x0 && y1 > y0) {
    const double sx = double(window.width) / plan.width, sy = double(window.height) / plan.height;
    layout.sceneArea = ScreenRect{x0 * sx, y0 * sy, (x1 - x0) * sx, (y1 - y0) * sy};
  }
  layout.difference = stats_.difference;
  std::string json = layoutJson(layout);
  if (json == lastLayout_) return;
  try {
    writeFileAtomically(layoutLogPath_, json + "\n");
    lastLayout_ = std::move(json);
  } catch (const std::exception& e) {
    const std::string message = std::string("EGGSHADE_LAYOUT_LOG: ") + e.what() + "; the layout log is off";
    reportWarning(message);
    state_.setNotice(message);
    layoutLogPath_.clear();
  }
}

void Viewer::saveScreenshot(const FrameTarget& target, const std::string& path, bool fromCommandLine) {
  try {
    if (fromCommandLine) {
      // The last frame of --frames K: the PNG is encoded and written while the window and the GL
      // context are torn down (runView waits for it and reports its error).
      commandLineScreenshot_ = std::async(std::launch::async, [image = readFramebuffer(target), path] {
        writePng(path, image);  // atomic: a failed write leaves no file
      });
      return;
    }
    writePng(path, readFramebuffer(target));  // atomic: a failed write leaves no file
    const std::string saved = "screenshot saved: " + handOverUserFile(absolute(path));
    panel_->setScreenshotResult(saved, false);
    state_.toasts.post(saved, ToastKind::Success);
  } catch (const std::exception& e) {
    if (fromCommandLine) {
      screenshotError_ = e.what();
    } else {
      panel_->setScreenshotResult(e.what(), true);
      state_.toasts.post(e.what(), ToastKind::Error);
    }
  }
}

void Viewer::frame(bool fixedRun, bool lastFixedFrame, double seconds) {
  const auto start = Clock::now();
  timings_.begin();
  const Size fb = window_.framebufferSize(), win = window_.windowSize();
  imguiRenderer_->newFrame();
  imguiPlatform_->newFrame();
  // Decided now, after NewFrame: ImGui has seen this frame's presses and pointer position.
  const ImGuiIO& io = ImGui::GetIO();
  const bool mouseCaptured = io.WantCaptureMouse;
  state_.setWindowSize(win.width, win.height);
  const std::vector<InputEvent> events = window_.takeEvents();
  panel_->handleInput(state_, events);  // Esc and the keys go to the innermost popup first
  if (auto request = state_.takeProbeRequest()) probe_.pick(*request);
  state_.animate(seconds);
  if (!mouseCaptured &&
      (state_.overDivider(io.MousePos.x) || (state_.dragging() && state_.overDivider(state_.dividerX()))))
    ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
  panel_->build(state_, stats_, probe_.display());
  placeSceneArea(win);
  if (panel_->takeRecentChanged()) config_.writeRecentFiles(state_.recentFiles());
  // A finished change (not a drag still under way, not a widget still held) is one undo step.
  state_.commitChange(ImGui::IsAnyItemActive(), now());
  const FramePlan plan = this->plan();
  lastDrawn_ = picture(plan);  // what this frame shows; the probe's numbers below may add to it
  timings_.lap("input and panel");

  // The scene is drawn again only when what it shows changed (always in `--frames K`, which
  // measures the frame of an orbit); otherwise its kept image is shown again.
  sceneTarget(fb);
  const ScenePicture scene{plan,
                           state_.view.wireframe,
                           state_.view.normals,
                           state_.view.lightMarkers,
                           state_.selectedLight(),
                           state_.probe(),
                           shaderGeneration_};
  const bool drawn =
      (fixedRun && !panelOnlyFrames_) || !sceneDrawn_ || !(*sceneDrawn_ == scene) || probe_.pending();
  if (drawn) {
    drawScene(plan);
    stats_.difference = renderer_->differenceStats();
    sceneDrawn_ = scene;
    sceneDrawn_->probe = state_.probe();  // a pick in this frame is part of what was drawn
  }
  const FrameTarget window{0, fb.width, fb.height, 0};
  scene_->blitResolvedTo(window.framebuffer);
  timings_.lap("composite");
  drawSceneDecorations(plan, state_, win.width, win.height, imguiPlatform_->uiScale(), stats_.difference);
  imguiRenderer_->render(window);
  timings_.lap("panel (ImGui)");
  if (state_.takeScreenshotRequest()) saveScreenshot(window, screenshotName(), false);
  if (fixedRun && lastFixedFrame && inv_.screenshot) saveScreenshot(window, *inv_.screenshot, true);
  const std::string title = state_.windowTitle();
  if (title != title_) window_.setTitle(title_ = title);
  writeLayout(plan, win);
  checkGl("the viewer's frame");
  // The last frame of `--frames K` is not presented: the window closes right after it, so
  // nobody could see it. The screenshot has its pixels.
  if (!(fixedRun && lastFixedFrame)) {
    window_.swapBuffers();
    timings_.lap("swap");
  }
  timings_.end();
  stats_.frameMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  stats_.triangles = meshes_.get(plan.subdivisions).triangleCount();
  stats_.framebufferWidth = fb.width;
  stats_.framebufferHeight = fb.height;
  settle_ = !events.empty() ? kSettleFrames : std::max(0, settle_ - 1);
  // The error-against-N measurement: one image between frames, in the GL the frame used.
  errorCurve_.step(*renderer_);
}

void Viewer::prepare() {
  // Two frames of the panel that are never shown: ImGui sizes new windows during their first
  // frame, and even `--frames 1` must show the panel as a user sees it.
  for (int k = 0; k < 2; ++k) {
    imguiRenderer_->newFrame();
    imguiPlatform_->newFrame();
    panel_->build(state_, stats_, probe_.display());
    ImGui::EndFrame();
  }
  lastStep_ = Clock::now();
}

ViewerSession::Wait Viewer::nextWait() const {
  using Wait = ViewerSession::Wait;
  const Size fb = window_.framebufferSize();
  const bool minimised = fb.width <= 0 || fb.height <= 0;
  if (inv_.frames > 0 || (!minimised && wantsFrame())) return {Wait::Kind::None, 0};
  if (const std::optional<double> timeout = idleTimeout(ImGui::GetIO().WantTextInput))
    return {Wait::Kind::Timeout, *timeout};
  return {Wait::Kind::Event, 0};  // idle: no CPU until the next event
}

bool Viewer::step(bool drawAnyway) {
  const bool fixedRun = inv_.frames > 0;
  const bool typing = ImGui::GetIO().WantTextInput;
  applyUiScaleRequest();
  state_.toasts.update(now());  // one whose time is up is gone in the frame drawn now
  if (shaders_.changed()) {
    // On failure the renderer keeps its last good programs; the log stays in the panel until a
    // later edit compiles.
    stats_.shaderLog = renderer_->reloadShaders();
    ++shaderGeneration_;
  }
  if (window_.framebufferSize().width <= 0 || window_.framebufferSize().height <= 0) {
    // Minimised: nothing to draw into. Close requests still count.
    for (const InputEvent& e : window_.takeEvents())
      if (std::holds_alternative<CloseEvent>(e)) state_.requestClose();
    lastStep_ = Clock::now();
    return true;
  }
  // Woken to look at the shaders: nothing new.
  if (!drawAnyway && !fixedRun && !typing && !wantsFrame()) return true;
  const auto now = Clock::now();
  // After an idle wait the clock jumped; the animation continues from where it stopped.
  const double seconds = std::min(0.1, std::chrono::duration<double>(now - lastStep_).count());
  lastStep_ = now;
  frame(fixedRun, fixedRun && drawn_ + 1 == inv_.frames, seconds);
  ++drawn_;
  return !(fixedRun && drawn_ >= inv_.frames);
}

int Viewer::exitStatus() {
  // --timings FILE: written once the loop is over (nothing without the option).
  const Size fb = window_.framebufferSize();
  timings_.write({{"framebuffer", std::to_string(fb.width) + "x" + std::to_string(fb.height)},
                  {"samples", std::to_string(sceneSamples_)},
                  {"layout", toString(state_.view.layout)},
                  {"renderer", stats_.glRenderer}});
  if (screenshotError_) {
    reportError(*screenshotError_);
    return 1;
  }
  // A GL error during the session makes the exit status 1 in every run, said once at the end
  // (in a debug run each was also reported as it came).
  if (glFailed_) {
    reportError("GL error during the session: " + firstGlError_);
    return 1;
  }
  return 0;
}

int Viewer::run() {
  prepare();
  while (!state_.quitRequested()) {
    const ViewerSession::Wait wait = nextWait();
    if (wait.kind == ViewerSession::Wait::Kind::None)
      window_.pollEvents();
    else if (wait.kind == ViewerSession::Wait::Kind::Timeout)
      window_.waitEvents(wait.seconds);
    else
      window_.waitEvents();
    if (!step()) break;
  }
  return exitStatus();
}

}  // namespace

class ViewerSession::Impl {
 public:
  Impl(Invocation invocation, Scene scene, GlslDialect dialect)
      : inv(std::move(invocation)), viewer(inv, std::move(scene), dialect) {
    viewer.prepare();
  }
  const Invocation inv;  // the viewer keeps a reference
  Viewer viewer;
};

ViewerSession::ViewerSession(Invocation invocation, Scene scene, GlslDialect dialect)
    : impl_(std::make_unique<Impl>(std::move(invocation), std::move(scene), dialect)) {}
ViewerSession::~ViewerSession() = default;
ViewerSession::Wait ViewerSession::nextWait() const { return impl_->viewer.nextWait(); }
bool ViewerSession::hasEvents() const { return impl_->viewer.hasEvents(); }
bool ViewerSession::step(bool drawAnyway) {
  return impl_->viewer.step(drawAnyway) && !impl_->viewer.state().quitRequested();
}
ViewerState& ViewerSession::state() { return impl_->viewer.state(); }
Size ViewerSession::framebufferSize() const { return impl_->viewer.framebufferSize(); }
long ViewerSession::framesDrawn() const { return impl_->viewer.framesDrawn(); }
bool ViewerSession::glFailed() const { return impl_->viewer.glFailed(); }

int runView(const Invocation& inv) {
  try {
    if (inv.screenshot) refuseOutputOverInput(*inv.screenshot, inv.common);
    if (inv.timings) refuseOutputOverInput(*inv.timings, inv.common);
    Scene scene = inv.common.scenePath ? loadSceneFile(*inv.common.scenePath) : defaultScene();
    applyOverrides(inv.common, scene);
    std::future<void> screenshot;
    int status = 0;
    {
      Viewer viewer(inv, std::move(scene));
      status = viewer.run();
      screenshot = viewer.takeCommandLineScreenshot();
    }  // the window and the GL context go while the screenshot is written
    if (screenshot.valid()) {
      try {
        screenshot.get();
      } catch (const std::exception& e) {
        reportError(e.what());
        return 1;
      }
    }
    return status;
  } catch (const NoDisplayError& e) {
    reportError(std::string(e.what()) +
                "; the viewer needs a display: use `eggshade render --output OUT.png` to draw the scene "
                "without one");
    return 1;
  } catch (const std::exception& e) {
    reportError(e.what());
    return 1;
  }
}

}  // namespace eggshade
