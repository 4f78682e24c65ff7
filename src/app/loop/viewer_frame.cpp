// A frame of `eggshade view` (app/loop/viewer_loop.hpp): the scene drawn into its multisampled
// offscreen target only when what it shows changed, resolved where it can have changed, copied to
// the window, the decorations and the panel drawn over it.
#include <imgui.h>

#include <cmath>
#include <stdexcept>

#include "app/loop/viewer_loop.hpp"
#include "app/state/messages.hpp"

namespace eggshade {
namespace {

// Whether a frame in parts may resolve its boxes straight into the window. WebGL 2 (OpenGL ES
// 3.0) blits from a multisampled framebuffer only into one of the same format, and the page's
// canvas is RGB8 where the scene's target is RGBA8: there the boxes are resolved into the
// target's resolved colour and copied from it (composite()).
// In the page a frame in parts still resolves the whole image: Chromium's WebGL (ANGLE) resolves
// a blit of the whole multisampled image in one pass (1.8 ms at 1280×800 on SwiftShader) and any
// smaller rectangle with a shader, ten times slower per pixel and rounded differently (±1 a
// channel), so resolved boxes would neither be cheaper than the whole beyond a tenth of it nor
// equal to the whole frame's pixels (docs/performance.md "Progressive frames").
#ifdef __EMSCRIPTEN__
constexpr bool kResolveIntoWindow = false;
constexpr bool kResolveWhole = true;
#else
constexpr bool kResolveIntoWindow = true;
constexpr bool kResolveWhole = false;
#endif

}  // namespace

std::vector<PixelRect> Viewer::changingPixels(const FramePlan& plan, const std::optional<ProbeAnchor>& probe,
                                              double markerPixels) {
  std::vector<PixelRect> boxes;
  const auto add = [&](const PixelRect& box) {
    if (!box.empty()) boxes.push_back(box);
  };
  for (const ViewRegion& r : plan.regions) {
    add(eggBox(r, Overlays::kNormalLength));
    for (const LitLight& lit : plan.lighting.lights)
      if (const double radius = markerWorldRadius(r, lit.position, markerPixels); radius > 0)
        add(sphereBox(r, lit.position, Overlays::kMarkerRimScale * radius));
    if (probe) add(sphereBox(r, probe->position, Overlays::kProbeArrowLength));
  }
  return boxes;
}

bool Viewer::sameBackground(const FramePlan& a, const FramePlan& b) {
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

double Viewer::markerPixels() const {
  const Size fb = window_.framebufferSize(), win = window_.windowSize();
  return kMarkerRadiusPoints * (win.width > 0 ? double(fb.width) / win.width : 1.0);
}

glm::dvec2 Viewer::planPixel(const FramePlan& plan, double x, double y) const {
  const Size win = window_.windowSize();
  return {win.width > 0 ? x * plan.width / win.width : x, win.height > 0 ? y * plan.height / win.height : y};
}

int Viewer::markerUnder(double x, double y) const {
  if (!state_.view.lightMarkers || !sceneDrawn_) return -1;
  const FramePlan& plan = sceneDrawn_->plan;  // the picture the user sees
  const glm::dvec2 at = planPixel(plan, x, y);
  return markerAt(plan, at.x, at.y, kMarkerGrabRadii * markerPixels());
}

std::optional<glm::dvec2> Viewer::grabbedLightAngles(int light, double x, double y) const {
  if (!sceneDrawn_ || light < 0 || light >= int(state_.scene.lights.size())) return std::nullopt;
  // Through the camera of the picture the user sees (a light drag leaves the camera alone).
  const FramePlan& plan = sceneDrawn_->plan;
  const glm::dvec2 at = planPixel(plan, x, y);
  const ViewRegion* region = plan.regionAt(int(std::floor(at.x)), int(std::floor(at.y)));
  if (!region) region = &plan.regions.front();
  return lightAnglesUnder(*region, at.x, at.y, lightPosition(state_.scene.lights[std::size_t(light)]));
}

void Viewer::updateHoveredMarker(bool mouseCaptured, const ImVec2& pointer) {
  // The light being dragged stays lit; otherwise the marker under the pointer, if the panel
  // does not have it.
  if (const int dragged = state_.draggedLight(); dragged >= 0)
    hoveredMarker_ = dragged;
  else
    hoveredMarker_ = mouseCaptured || state_.dragging() ? -1 : markerUnder(pointer.x, pointer.y);
}

std::optional<ImVec2> Viewer::benchPointer() const {
  // EGGSHADE_BENCH_PANEL_ONLY=1: the pointer moves between two of the panel's boxes each frame,
  // so every frame has a hover to draw, and the scene's image is reused.
  if (bench_ != ViewerSession::BenchFrames::PanelOnly) return std::nullopt;
  const auto& widgets = panel_->widgets();
  const auto box = widgets.find(drawn_ % 2 ? "light rig" : "value:egg.subdivisions");
  if (box == widgets.end()) return std::nullopt;
  const ScreenRect& r = box->second;
  return ImVec2(static_cast<float>(r.x + r.width / 2), static_cast<float>(r.y + r.height / 2));
}

OffscreenTarget& Viewer::sceneTarget(const Size& fb) {
  if (!scene_ || scene_->width() != fb.width || scene_->height() != fb.height) {
    scene_.reset();  // its memory goes before the new one's is asked for
    scene_ = std::make_unique<OffscreenTarget>(fb.width, fb.height, sceneSamples_);
    sceneDrawn_.reset();
  }
  return *scene_;
}

void Viewer::drawOverlays(const FramePlan& plan, const FrameTarget& target, double markerPixels) {
  const ViewOptions& view = state_.view;
  if (view.wireframe) overlays_->drawWireframe(plan, target, meshes_);
  if (view.normals) overlays_->drawNormals(plan, target, meshes_);
  if (view.lightMarkers)
    overlays_->drawLightMarkers(plan, target, state_.selectedLight(), hoveredMarker_, markerPixels);
  if (probe_.display().active)
    overlays_->drawProbe(plan, target, glm::vec3(state_.probe()->position), probe_.arrows(plan));
}

void Viewer::drawScene(const FramePlan& plan, Damage& damage) {
  OffscreenTarget& scene = *scene_;
  keptReduced_ = false;
  const FrameTarget target = scene.target();
  const auto drawStart = Clock::now();
  renderer_->draw(plan, meshes_, target);
  if (!plan.equation.empty()) {
    Renderer::finish();  // what the user's equation costs, not only its submission: the watchdog's
    watchEquation(plan, std::chrono::duration<double>(Clock::now() - drawStart).count());
  }
  // A combination first drawn after a --shaders edit that did not compile: shown like a reload's log.
  if (std::string log = renderer_->takeFallbackLog(); !log.empty()) stats_.shaderLog = std::move(log);
  probe_.update(state_, plan, meshes_, scene);
  timings_.lap("scene");
  drawOverlays(plan, target, markerPixels());
  timings_.lap("overlays");
  // Only the pixels that can have changed are resolved: on a software rasteriser a whole
  // multisampled frame's resolve costs as much as drawing the egg.
  std::vector<PixelRect> changing = changingPixels(plan, state_.probe(), markerPixels());
  // After a reduced image (a progressive frame) all of the resolved colour is drawn again.
  if (sceneDrawn_ && drawnQuality_.full() && sameBackground(sceneDrawn_->plan, plan)) {
    // Where things are now and where they were: the old places show the background again.
    Damage changed(plan.width, plan.height);
    for (const PixelRect& r : changing) changed.add(r);
    for (const PixelRect& r : resolvedLast_) changed.add(r);
    // A frame drawn in parts takes these straight into the window (composite() copies the
    // other rectangles from the resolved colour).
    const bool straight = kResolveIntoWindow && presentRegions_ && !damage.all();
    for (const PixelRect& r : changed.rects()) {
      if (straight) {
        scene.resolveInto(0, r);
        resolvedIntoWindow_.push_back(r);
      } else if (!kResolveWhole) {
        scene.resolve(r);
      }
      damage.add(r);
    }
    if (kResolveWhole) scene.resolve();
  } else {
    scene.resolve();
    damage.addAll();
  }
  resolvedLast_ = std::move(changing);
  timings_.lap("resolve");
}

void Viewer::showKept(unsigned framebuffer, const PixelRect* rect) {
  if (!keptReduced_) {
    if (rect)
      scene_->blitResolvedTo(framebuffer, *rect);
    else
      scene_->blitResolvedTo(framebuffer);
    return;
  }
  // A progressive frame's image, scaled straight into the window: one pass, not a copy of a copy.
  const std::vector<PixelRect> rects{rect ? *rect : PixelRect{}};
  reduced_->blitScaledTo(framebuffer, scene_->width(), scene_->height(), rect ? &rects : nullptr);
}

void Viewer::composite(const Damage& damage) {
  const Size fb = window_.framebufferSize();
  const FrameTarget window{0, fb.width, fb.height, 0};
  if (damage.all()) {
    showKept(window.framebuffer, nullptr);
    timings_.lap("composite");
    imguiRenderer_->draw(window);
  } else {
    // The rectangles do not overlap: each is the kept scene again and the panel's triangles
    // scissored to it, which is what a whole frame would have there.
    const std::vector<PixelRect> rects = damage.rects();
    for (const PixelRect& r : rects)
      if (std::none_of(resolvedIntoWindow_.begin(), resolvedIntoWindow_.end(),
                       [&](const PixelRect& in) { return intersect(in, r) == r; }))
        showKept(window.framebuffer, &r);
    timings_.lap("composite");
    for (const PixelRect& r : rects)
      if (panelDamage_.touches(r)) imguiRenderer_->draw(window, &r);
  }
  timings_.lap("panel (ImGui)");
  resolvedIntoWindow_.clear();
}

void Viewer::checkDamage(const Damage& damage) {
  if (!damageCheck_.enabled || damage.all() || damageCheck_.failure) return;
  // The window as this frame left it, then the same frame drawn whole over it (in the same
  // framebuffer: another target's format may round a blend differently).
  const Size fb = window_.framebufferSize();
  const FrameTarget window{0, fb.width, fb.height, 0};
  const Image shown = readFramebuffer(window);
  showKept(window.framebuffer, nullptr);
  imguiRenderer_->draw(window);
  const Image whole = readFramebuffer(window);
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) {
      const std::size_t k = 4 * (static_cast<std::size_t>(y) * fb.width + x);
      for (int c = 0; c < 3; ++c)
        if (whole.rgba[k + c] != shown.rgba[k + c]) {
          damageCheck_.failure = "frame " + std::to_string(drawn_ + 1) + ": the window's pixel (" +
                                 std::to_string(x) + ", " + std::to_string(y) +
                                 ") differs from the whole frame's";
          reportError(*damageCheck_.failure);
          return;
        }
    }
}

void Viewer::present(const Damage& damage, bool newSize) {
  // Regions are copied in the size this frame was drawn at, which the driver's back buffer has
  // only while the window keeps it: a frame at a new size, or one during which the window's size
  // changed again, is swapped instead (the driver then takes the size again).
  const Size now = window_.framebufferSize();
  const bool sizeKept = now.width == windowDrawn_.width && now.height == windowDrawn_.height;
  swappedLast_ = !presentRegions_ || newSize || !sizeKept;
  if (swappedLast_) {
    window_.swapBuffers();
  } else if (showAll_) {
    window_.presentRegions({PixelRect{0, 0, now.width, now.height}}, now.height);
  } else if (!damage.empty()) {
    window_.presentRegions(damage.rects(), now.height);
  }
  showAll_ = false;
  timings_.lap("swap");
}

void Viewer::frame(bool fixedRun, bool lastFixedFrame, double seconds) {
  const auto start = Clock::now();
  measurePreviousFrame(start);
  timings_.begin();
  const Size fb = window_.framebufferSize(), win = window_.windowSize();
  // The input first: a press or a release waiting in it is shown to ImGui where it happened, not
  // where the pointer has moved since (docs/robustness.md: who owns a press).
  const std::vector<InputEvent> events = window_.takeEvents();
  imguiRenderer_->newFrame();
  const std::optional<ImVec2> atButtons = imguiPointer_.next(events);
  imguiPlatform_->newFrame(benchPointer() ? benchPointer() : atButtons);
  // Decided now, after NewFrame: ImGui has seen this frame's presses and pointer position.
  const ImGuiIO& io = ImGui::GetIO();
  const bool mouseCaptured = io.WantCaptureMouse;
  state_.setScreenScale(imguiPlatform_->screenScale());
  state_.setWindowSize(win.width, win.height);
  state_.setFramebufferSize(fb.width, fb.height);
  // A probe log that could not be written (by the last frame's probe): said in the panel and on
  // stderr; the viewer goes on.
  if (auto error = probe_.takeLogError()) {
    reportWarning(*error);
    state_.setNotice(*error);
  }
  // Esc and the keys go to the innermost popup first; a press on a light's marker (in the last
  // frame's picture) grabs that light.
  state_.setMarkerPlacer([this](int light, double x, double y) { return grabbedLightAngles(light, x, y); });
  panel_->handleInput(state_, events, [&](double x, double y) { return markerUnder(x, y); });
  updateHoveredMarker(mouseCaptured, io.MousePos);
  const std::optional<ProbeRequest> probeRequest = state_.takeProbeRequest();
  state_.animate(seconds);
  // A benchmark's orbit (bench/run.py, make bench-web): the camera a degree further each frame.
  if (bench_ == ViewerSession::BenchFrames::Orbit || bench_ == ViewerSession::BenchFrames::OrbitFull)
    state_.scene.camera.azimuth = std::fmod(state_.scene.camera.azimuth + 1.0, 360.0);
  if (!mouseCaptured &&
      (state_.overDivider(io.MousePos.x) || (state_.dragging() && state_.overDivider(state_.dividerX()))))
    ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
  else if (!mouseCaptured && hoveredMarker_ >= 0)
    ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);  // a marker can be grabbed
  panel_->build(state_, stats_, probe_.display(), slice_.display());
  serviceEquation();  // a compile the panel asked for, before the frame is planned
  placeSceneArea(win, io.MousePos);
  // Opened or saved: that file first in the list on disk, merged with another viewer's additions.
  if (panel_->takeRecentChanged() && !state_.recentFiles().empty())
    state_.setRecentFiles(config_.rememberRecentFile(state_.recentFiles().front(), state_.recentFiles()));
  // A finished change (not a drag still under way, not a widget still held) is one undo step.
  state_.commitChange(ImGui::IsAnyItemActive(), now());
  const FramePlan plan = this->plan();
  // A probe click picks its point in the plan now, before the picture is recorded: this frame
  // draws it. (The Probe window's numbers are read from the scene drawn below: the next frame
  // shows them, as their signature is part of the picture.)
  if (probeRequest) probe_.pick(state_, *probeRequest, plan, meshes_, win.width, win.height);
  lastDrawn_ = picture(plan);
  timings_.lap("input and panel");

  // The scene is drawn again only when what it shows changed (always in `--frames K`, which
  // measures the frame of an orbit); otherwise its kept image is shown again.
  sceneTarget(fb);
  const ScenePicture scene{plan,
                           state_.view.wireframe,
                           state_.view.normals,
                           state_.view.lightMarkers,
                           state_.selectedLight(),
                           hoveredMarker_,
                           state_.probe(),
                           state_.view.lobeLight,
                           shaderGeneration_};
  const bool changed = (fixedRun && bench_ != ViewerSession::BenchFrames::PanelOnly) || !sceneDrawn_ ||
                       !(*sceneDrawn_ == scene) || probe_.pending();
  // At full quality, or reduced while the input streams and a full frame costs too much; a kept
  // reduced image is refined once the input rests (docs/performance.md "Progressive frames").
  std::optional<FrameQuality> quality = progressive_.choose(
      frameInput(changed, &events), sceneDrawn_ ? std::optional(drawnQuality_) : std::nullopt);
  if (quality && probe_.pending()) quality = FrameQuality{};  // the probe reads the full image
  const bool drawn = quality.has_value();
  // What of the window this frame changes: all of it when it is swapped, at a new size, at the
  // first frame and after any swap (a swapped back buffer's pixels are undefined).
  Damage damage(fb.width, fb.height);
  const bool newSize = windowDrawn_.width != fb.width || windowDrawn_.height != fb.height;
  if (!presentRegions_ || newSize || swappedLast_) damage.addAll();
  // Mesa's X11 drivers take the window's new size at a swap (a sub-buffer copy keeps the old
  // one): one swap of the last frame before this one is drawn at the new size.
  if (presentRegions_ && newSize && windowDrawn_.width > 0) window_.swapBuffers();
  windowDrawn_ = fb;
  for (const InputEvent& e : events)
    if (std::holds_alternative<RefreshEvent>(e)) showAll_ = true;
  if (drawn) {
    if (quality->full()) {
      drawScene(plan, damage);
      stats_.difference = renderer_->differenceStats();  // from full images only
    } else {
      drawReducedScene(*quality, plan, damage);
    }
    sceneDrawn_ = scene;
  }
  tagFrame(quality);
  if (drawn) drawnQuality_ = *quality;
  const std::vector<CanvasText> canvasTexts =
      drawSceneDecorations(plan, state_, win.width, win.height, imguiPlatform_->uiScale(), stats_.difference);
  if (state_.view.slice)
    drawSliceLine(slice_.display(), win.width, win.height, fb.width, fb.height, imguiPlatform_->uiScale());
  ImDrawData& panel = imguiRenderer_->endFrame();
  if (presentRegions_) panelDamage_.compare(panel, damage);
  composite(damage);
  const auto checkStart = Clock::now();
  checkDamage(damage);
  // The check's reads are the tests', not the frame's: left out of the cost progressive frames go by.
  const double checkMs = std::chrono::duration<double, std::milli>(Clock::now() - checkStart).count();
  const FrameTarget window{0, fb.width, fb.height, 0};
  if (state_.takeScreenshotRequest()) saveScreenshot(window, "", false);
  if (fixedRun && lastFixedFrame && inv_.screenshot) saveScreenshot(window, *inv_.screenshot, true);
  const std::string title = state_.windowTitle();
  if (title != title_) window_.setTitle(title_ = title);
  writeLayout(plan, win, canvasTexts);
  keepImGuiLayout(false);
  checkGl("the viewer's frame");
  // The last frame of `--frames K` is not presented: the window closes right after it, so
  // nobody could see it. The screenshot has its pixels.
  if (!(fixedRun && lastFixedFrame)) present(damage, newSize);
  timings_.end();
  stats_.frameMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  stats_.triangles = meshes_.get(plan.subdivisions).triangleCount();
  stats_.framebufferWidth = fb.width;
  stats_.framebufferHeight = fb.height;
  settle_ = !events.empty() ? kSettleFrames : std::max(0, settle_ - 1);
  measureFrame(start, drawn ? quality : std::nullopt, checkMs);
  // The error-against-N measurement: one image between frames, in the GL the frame used. Its
  // target lives while a measurement runs: the images' memory is not kept between measurements.
  errorCurve_.step([this](const FramePlan& curvePlan, EggMeshCache& curveMeshes) {
    if (!errorCurveTarget_)
      errorCurveTarget_.emplace(ErrorCurve::kWidth, ErrorCurve::kHeight, ErrorCurve::kSamples);
    renderer_->draw(curvePlan, curveMeshes, errorCurveTarget_->target());
    return errorCurveTarget_->read();
  });
  if (!errorCurve_.running()) errorCurveTarget_.reset();
  stepAnimationExport();  // File > Export animation: a few of its frames (viewer_export.cpp)
  // The slice of what this frame showed, in its GL: the next frame's panel draws it. That frame
  // is drawn whole: after the slice's offscreen draws and reads, Mesa's GLX window (llvmpipe
  // under Xvfb) was seen not to keep the last frame's pixels in its back buffer, which drawing
  // only the changed rectangles relies on (the panel was lost; EGGSHADE_CHECK_DAMAGE caught it).
  if (drawnQuality_.full() &&
      slice_.update(state_, plan, meshes_, *renderer_, sceneSamples_, probe_.display(), shaderGeneration_))
    swappedLast_ = true;
}

}  // namespace eggshade
