// `eggshade view`: the window, the renderer, the overlays and the panel, and the event loop that
// draws a frame only when what it would show differs from what the last one showed.
// The frame itself is drawn in viewer_frame.cpp; the class is declared in viewer_loop.hpp.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "app/loop/viewer_loop.hpp"
#include "app/state/messages.hpp"
#include "core/file_input.hpp"
#include "core/font_check.hpp"

namespace eggshade {
namespace {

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

enum class PresentChoice { Auto, Regions, Swap };

// EGGSHADE_PRESENT (docs/viewer.md "The viewer's frame"): how the window shows its frames. Unset or
// `auto`: the changed regions on a software rasteriser, a swap elsewhere.
PresentChoice presentChoice(const char* value) {
  if (!value || std::string(value) == "auto") return PresentChoice::Auto;
  if (std::string(value) == "regions") return PresentChoice::Regions;
  if (std::string(value) == "swap") return PresentChoice::Swap;
  throw std::runtime_error("EGGSHADE_PRESENT: '" + terminalSafe(value) +
                           "' is not one of auto, regions, swap");
}

// A rasteriser on the CPU pays for every pixel it writes: there the window keeps its pixels and a
// frame redraws only what changed. A GPU keeps its swap chain (vsync, no tearing).
bool softwareRasteriser(const std::string& renderer) {
  for (const char* name : {"llvmpipe", "softpipe", "swrast", "SwiftShader"})
    if (renderer.find(name) != std::string::npos) return true;
  return false;
}

// DejaVu is under 1 MiB; a larger "font" is not one to rasterise at start.
constexpr std::size_t kMaxFontBytes = 32 * 1024 * 1024;

// The font at `path` through the bounded reader, if stb_truetype can read all of it safely
// (core/font_check.hpp); otherwise empty, one warning, and the built-in font is used.
std::string readCheckedFont(const std::string& path, std::string& problem) {
  std::string bytes;
  try {
    bytes = readRegularFile(path, kMaxFontBytes, "is larger than 32 MiB");
    if (const std::optional<std::string> damage = trueTypeFontProblem(bytes))
      problem = "is damaged: " + *damage;
  } catch (const FileInputError& e) {
    problem = e.what();
  }
  if (problem.empty()) return bytes;
  reportWarning(path + ": " + problem + "; the panel uses Dear ImGui's built-in font");
  return {};
}

// Whether the checked font can be rasterised as ImGui is about to (core/font_check.hpp); the
// warning says which size fails, since another UI scale may work.
std::optional<std::string> checkFontRaster(const std::string& path, const std::string& bytes,
                                           float pixelHeight, int oversampleH, int oversampleV,
                                           const ImWchar* ranges) {
  FontRaster raster{pixelHeight, oversampleH, oversampleV, {}};
  for (const ImWchar* range = ranges; range[0] != 0; range += 2)
    raster.codepoints.emplace_back(range[0], range[1]);
  std::optional<std::string> problem = trueTypeRasterProblem(bytes, raster);
  if (!problem) return std::nullopt;
  char size[32];
  std::snprintf(size, sizeof size, "%.0f px", double(pixelHeight));
  *problem = std::string("cannot be drawn at ") + size + ": " + *problem;
  reportWarning(path + " " + *problem + "; the panel uses Dear ImGui's built-in font at this size");
  return problem;
}

}  // namespace

Viewer::Viewer(const Invocation& inv, Scene scene, GlslDialect dialect, std::unique_ptr<FileActions> files)
    : inv_(inv),
      files_(files ? std::move(files) : std::make_unique<DiskFiles>()),
      debug_(glDebugRequested()),
      window_(windowOptions(inv, debug_)),
      glVersion_(loadGlFunctions(&GlfwWindow::getProcAddress)),
      state_(std::move(scene), inv.common.scenePath.value_or("")),
      shaders_(inv.common.shaderDirectory) {
  if (const char* path = std::getenv("EGGSHADE_LAYOUT_LOG")) layoutLogPath_ = path;
  // bench/run.py times panel-only frames (a hover, a section opened) as `--frames K` with this
  // set: the scene is drawn once and then reused, as when only the panel changes.
  // EGGSHADE_BENCH_INTERACTIVE=1: an orbit's interactive frames (docs/performance.md).
  if (const char* v = std::getenv("EGGSHADE_BENCH_PANEL_ONLY"); v && std::string(v) == "1")
    bench_ = ViewerSession::BenchFrames::PanelOnly;
  if (const char* v = std::getenv("EGGSHADE_BENCH_INTERACTIVE"); v && std::string(v) == "1")
    bench_ = ViewerSession::BenchFrames::Orbit;
  progressive_ = ProgressiveFrames(inv.progressive);
  const PresentChoice present = presentChoice(std::getenv("EGGSHADE_PRESENT"));
  // The window tests set this: each frame drawn only where it changed is compared with the
  // whole frame drawn offscreen (docs/viewer.md "The viewer's frame").
  if (const char* v = std::getenv("EGGSHADE_CHECK_DAMAGE")) damageCheck_.enabled = std::string(v) == "1";
  if (inv.timings) timings_.enable(*inv.timings);
  if (!glVersion_) throw std::runtime_error("the window's context does not provide OpenGL 3.3 core");
  // --samples as render checks it (docs/command-line.md): more than the GL can do is an error.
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
  state_.view.comparison = inv.common.comparison;
  parseLanguage(inv.language, state_.view.language);
  setLanguage(state_.view.language);
  if (inv.lesson > 0) state_.startLesson(inv.lesson - 1);
  if (inv.present) state_.setPresenting(true);  // the window goes fullscreen before the first frame
  state_.setRecentFiles(config_.readRecentFiles());
  if (inv.common.scenePath) {  // opened: a recent file from now on, kept with its absolute path
    state_.addRecentFile(*inv.common.scenePath);
    state_.setRecentFiles(config_.rememberRecentFile(state_.recentFiles().front(), state_.recentFiles()));
  }
  imguiPlatform_.emplace(window_, config_.readUiScale(), &readCheckedFont, &checkFontRaster);
  const std::string layout = config_.readImGuiLayout(ViewerPanel::kSavedWindows);
  ImGui::LoadIniSettingsFromMemory(layout.data(), layout.size());
  // A steady text cursor: a blinking one needs a frame twice a second while a field has the
  // keyboard (the file browser's name field does whenever it is open), and idle must cost nothing.
  ImGui::GetIO().ConfigInputTextCursorBlink = false;
  imguiRenderer_.emplace();
  panel_.emplace(imguiPlatform_->uiScale(), errorCurve_, *files_, animationExport_);
  panel_->setMonospaceFont(imguiPlatform_->monospaceFont());
  stats_.font = imguiPlatform_->fontDescription();
  if (shaders_.watching()) stats_.shaderDirectory = shaders_.directory();
  stats_.glRenderer = glRendererString();
  // The page's WebGL says "WebKit WebGL": which GPU (or SwiftShader) draws, when the browser says.
  if (const std::string unmasked = window_.unmaskedRenderer(); !unmasked.empty())
    stats_.glRenderer += " (" + unmasked + ")";
  stats_.glVersion = glVersionString();
  presentRegions_ = window_.canPresentRegions() &&
                    (present == PresentChoice::Regions ||
                     (present == PresentChoice::Auto && softwareRasteriser(stats_.glRenderer)));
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
    useUiScale(scale);
    keepUiScale(scale);
  }
  state_.toasts.post(std::string(tr("UI scale")) + " " +
                     std::to_string(static_cast<int>(scale * 100 + 0.5f)) + " %");
  settle_ = kSettleFrames;  // ImGui lays the windows out again at the new size
}

std::optional<double> Viewer::idleTimeout() const {
  std::optional<double> timeout;
  const auto sooner = [&](double seconds) { timeout = timeout ? std::min(*timeout, seconds) : seconds; };
  if (shaders_.watching()) sooner(ShaderWatcher::kPollSeconds);  // the directory is looked at while idle
  if (sceneDrawn_)  // a reduced image is refined once the input has rested
    if (const std::optional<double> refine = progressive_.secondsToRefine(now(), drawnQuality_))
      sooner(*refine + 0.005);
  if (const std::optional<double> expiry = state_.toasts.nextExpiry())
    sooner(std::max(0.0, *expiry - now()) + 0.01);
  return timeout;
}

FramePlan Viewer::plan() const {
  const Size fb = window_.framebufferSize();
  const int width = std::max(1, fb.width), height = std::max(1, fb.height);
  return planFrame(state_.drawnScene(), state_.frameOptions(width, height), width, height);
}

void Viewer::placeSceneArea(const Size& window, const ImVec2& pointer) {
  // A little air between the panel and the egg's frame. The Probe window is docked when it stands
  // in the right half (where it opens): the area ends before it. An area narrower than kMinWidth
  // would show too little of the egg: the Probe window then floats over the scene, and without
  // room even beside the panel the egg takes the whole window (the panel over it).
  constexpr double kGap = 8, kMinWidth = 200;
  double left = 0, right = window.width, bottom = window.height;
  if (const auto& panel = panel_->panelRect()) {
    if (state_.panelMode() == ViewerState::PanelMode::Sheet)
      bottom = std::max(1.0, panel->y - kGap);  // a phone's sheet: the eggs above it
    else
      left = panel->x + panel->width + kGap;
  }
  if (const auto& probe = panel_->probeWindowRect())
    if (probe->x > window.width / 2 && probe->x - kGap - left >= kMinWidth) right = probe->x - kGap;
  if (right - left < kMinWidth) left = 0, right = window.width;
  // The Probe window opens (or closes) under a click on the egg: docking it then would move the
  // egg from under the pointer. While the pointer is over the scene area the area keeps its right
  // edge, the window floating over it; it docks once the pointer has left (for the panel, say).
  if (sceneEdges_ && sceneEdges_->left == left && sceneEdges_->windowWidth == window.width &&
      pointer.x >= left && pointer.x < sceneEdges_->right && pointer.y >= 0 && pointer.y < window.height)
    right = sceneEdges_->right;
  sceneEdges_ = SceneEdges{left, right, window.width};
  // Presenting, the lesson step's caption has a band of its own under the egg.
  const double caption = stepCaptionHeight(state_, right - left, imguiPlatform_->uiScale());
  state_.setSceneArea(left, 0, right - left, std::max(1.0, bottom - caption));
}

Picture Viewer::picture(const FramePlan& plan) const {
  return {state_.snapshot(),           plan,
          window_.windowSize(),        shaderGeneration_,
          probe_.signature(),          stats_.shaderLog,
          panel_->fileMessage(),       stats_.difference,
          errorCurve_.points().size(), slice_.display().generation};
}

bool Viewer::wantsFrame() const {
  return window_.hasEvents() || settle_ > 0 || imguiPointer_.pending() || awaitingFrameCost() ||
         state_.animating() || errorCurve_.running() || animationExport_.running() || probe_.hasLogError() ||
         picture(plan()) != lastDrawn_ ||
         (sceneDrawn_ && progressive_.refineDue(frameInput(false, nullptr), drawnQuality_)) ||
         (drawnQuality_.full() && slice_.stale(state_, plan(), probe_.display(), shaderGeneration_));
}

void Viewer::checkGl(const char* where) {
  messenger_->checkErrors(where);
  for (const std::string& e : messenger_->takeErrors()) {
    if (debug_) reportError("GL error: " + e);
    if (!glFailed_) firstGlError_ = e;
    glFailed_ = true;
  }
}

void Viewer::prepare() {
  // Two frames of the panel that are never shown: ImGui sizes new windows during their first
  // frame, and even `--frames 1` must show the panel as a user sees it.
  for (int k = 0; k < 2; ++k) {
    imguiRenderer_->newFrame();
    imguiPlatform_->newFrame();
    panel_->build(state_, stats_, probe_.display(), slice_.display());
    ImGui::EndFrame();
  }
  lastStep_ = Clock::now();
}

ViewerSession::Wait Viewer::nextWait() const {
  using Wait = ViewerSession::Wait;
  const Size fb = window_.framebufferSize();
  const bool minimised = fb.width <= 0 || fb.height <= 0;
  if (inv_.frames > 0 || (!minimised && wantsFrame())) return {Wait::Kind::None, 0};
  if (const std::optional<double> timeout = idleTimeout()) return {Wait::Kind::Timeout, *timeout};
  return {Wait::Kind::Event, 0};  // idle: no CPU until the next event
}

bool Viewer::step(bool drawAnyway) {
  const bool fixedRun = inv_.frames > 0;
  applyPresentation();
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
  if (!drawAnyway && !fixedRun && !wantsFrame()) return true;
  const auto now = Clock::now();
  // After an idle wait the clock jumped; the animation continues from where it stopped.
  const double seconds = std::min(0.1, std::chrono::duration<double>(now - lastStep_).count());
  lastStep_ = now;
  frame(fixedRun, fixedRun && drawn_ + 1 == inv_.frames, seconds);
  ++drawn_;
  return !(fixedRun && drawn_ >= inv_.frames);
}

void Viewer::keepImGuiLayout(bool now) {
  ImGuiIO& io = ImGui::GetIO();
  if (!now && !io.WantSaveIniSettings) return;
  io.WantSaveIniSettings = false;
  config_.writeImGuiLayout(ImGui::SaveIniSettingsToMemory(), ViewerPanel::kSavedWindows);
}

std::map<std::string, std::string> Viewer::timingFacts() const {
  const Size fb = window_.framebufferSize();
  return {{"framebuffer", std::to_string(fb.width) + "x" + std::to_string(fb.height)},
          {"samples", std::to_string(sceneSamples_)},
          {"layout", toString(state_.view.comparison.layout)},
          {"present", presentRegions_ ? "regions" : "swap"},
          {"renderer", stats_.glRenderer}};
}

int Viewer::exitStatus() {
  keepImGuiLayout(true);  // a window moved in the last seconds (ImGui waits io.IniSavingRate)
  // --timings FILE: written once the loop is over (nothing without the option).
  timings_.write(timingFacts());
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
  if (damageCheck_.failure) {
    reportError("EGGSHADE_CHECK_DAMAGE: " + *damageCheck_.failure);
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

class ViewerSession::Impl {
 public:
  Impl(Invocation invocation, Scene scene, GlslDialect dialect, std::unique_ptr<FileActions> files)
      : inv(std::move(invocation)), glsl(dialect), viewer(inv, std::move(scene), dialect, std::move(files)) {
    viewer.prepare();
  }
  const Invocation inv;    // the viewer keeps a reference
  const GlslDialect glsl;  // the window's, for restart()
  Viewer viewer;
};

ViewerSession::ViewerSession(Invocation invocation, Scene scene, GlslDialect dialect,
                             std::unique_ptr<FileActions> files)
    : impl_(std::make_unique<Impl>(std::move(invocation), std::move(scene), dialect, std::move(files))) {}
ViewerSession::~ViewerSession() = default;
void ViewerSession::restart(std::unique_ptr<FileActions> files) {
  Invocation inv = impl_->inv;
  // The whole state carries over (scene, view, undo history, the scene's file, a lesson in
  // progress): only GL objects were lost. Its marker placer points into the old viewer; the new
  // one sets its own before the next frame's input.
  ViewerState kept = std::move(impl_->viewer.state());
  kept.setMarkerPlacer(nullptr);
  Scene scene = kept.scene;
  const GlslDialect dialect = impl_->glsl;
  impl_.reset();  // the old window and GL objects first: the canvas has one context
  impl_ = std::make_unique<Impl>(std::move(inv), std::move(scene), dialect, std::move(files));
  impl_->viewer.state() = std::move(kept);
}
ViewerSession::Wait ViewerSession::nextWait() const { return impl_->viewer.nextWait(); }
bool ViewerSession::hasEvents() const { return impl_->viewer.hasEvents(); }
bool ViewerSession::step(bool drawAnyway) {
  return impl_->viewer.step(drawAnyway) && !impl_->viewer.state().quitRequested();
}
ViewerState& ViewerSession::state() { return impl_->viewer.state(); }
Size ViewerSession::framebufferSize() const { return impl_->viewer.framebufferSize(); }
long ViewerSession::framesDrawn() const { return impl_->viewer.framesDrawn(); }
bool ViewerSession::glFailed() const { return impl_->viewer.glFailed(); }
void ViewerSession::setBenchFrames(BenchFrames frames) { impl_->viewer.setBenchFrames(frames); }
ViewerSession::FrameReport ViewerSession::lastFrame() const { return impl_->viewer.lastFrame(); }
void ViewerSession::startPhaseTimings() { impl_->viewer.startPhaseTimings(); }
std::string ViewerSession::phaseTimings() { return impl_->viewer.phaseTimings(); }

}  // namespace eggshade
