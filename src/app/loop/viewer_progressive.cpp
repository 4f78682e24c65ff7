// Progressive frames in the viewer (docs/performance.md "Progressive frames"): while the input
// streams, the scene drawn at a reduced quality into a small one-sample target and scaled over the
// scene's image; the choice of quality is core/progressive's, from the frames' measured cost.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/loop/viewer_loop.hpp"

namespace eggshade {

FrameInput Viewer::frameInput(bool sceneChanged, const std::vector<InputEvent>* events) const {
  FrameInput input;
  input.now = now();
  input.sceneChanged = sceneChanged;
  input.dragging = state_.dragging() || bench_ == ViewerSession::BenchFrames::Orbit;
  input.animating = state_.animating();
  input.itemActive = ImGui::GetCurrentContext() && ImGui::IsAnyItemActive();
  if (events)
    input.scrolled = std::any_of(events->begin(), events->end(),
                                 [](const InputEvent& e) { return std::holds_alternative<ScrollEvent>(e); });
  return input;
}

void Viewer::drawReducedScene(const FrameQuality& quality, const FramePlan& fullPlan, Damage& damage) {
  const int width = scene_->width(), height = scene_->height();
  const int w = scaledPixels(width, quality.scale), h = scaledPixels(height, quality.scale);
  if (!reduced_ || reduced_->width() != w || reduced_->height() != h) {
    reduced_.reset();  // its memory goes before the new one's is asked for
    reduced_ = std::make_unique<OffscreenTarget>(w, h, 1);
  }
  // The same scene and layout planned for the smaller target, at the quality's mesh.
  FramePlan plan = planFrame(state_.drawnScene(), state_.frameOptions(w, h), w, h);
  capSubdivisions(plan, quality);
  const FrameTarget target = reduced_->target();
  renderer_->draw(plan, meshes_, target);
  timings_.lap("scene");
  drawOverlays(plan, target, markerPixels() * w / width);
  timings_.lap("overlays");
  // What the scaled image can change, as in a full frame: where the egg, the markers and the probe
  // are and were (everything when the background changed), grown by the bilinear filter's reach
  // (two reduced pixels). Only there is it shown (the kept image is now the reduced one: keptImage).
  const int margin = static_cast<int>(std::ceil(2.0 * width / w));
  const std::vector<PixelRect> changing = changingPixels(fullPlan, state_.probe(), markerPixels());
  Damage changed(width, height);
  if (sceneDrawn_ && sameBackground(sceneDrawn_->plan, fullPlan)) {
    const std::vector<PixelRect>& before = resolvedLast_;
    for (const std::vector<PixelRect>* boxes : {&changing, &before})
      for (const PixelRect& r : *boxes)
        changed.add(PixelRect{r.x - margin, r.y - margin, r.width + 2 * margin, r.height + 2 * margin});
  } else {
    changed.addAll();
  }
  keptReduced_ = true;
  for (const PixelRect& r : changed.rects()) damage.add(r);
  resolvedLast_ = changing;  // where the next frame finds them (a full one resolves all: drawScene)
  timings_.lap("resolve");
}

void Viewer::recordCost(const FrameQuality& quality, double ms) {
  progressive_.measured(quality, lastFrame_.costMs = ms);
  lastFrame_.level = progressive_.ladder().level();
}

void Viewer::measureFrame(Clock::time_point start, const std::optional<FrameQuality>& drawnAt,
                          double checkMs) {
  const bool measured = drawnAt && drawn_ > 0;  // the first frame compiles the programs: not a measure
#ifdef __EMSCRIPTEN__
  // WebGL returns before the browser's GPU process has drawn the frame: its cost is the time
  // until a fence set after it is passed, which the next frames ask without waiting (a pixel read
  // back would wait too, but it stalls the pipeline every frame and Chromium warns about it). One
  // frame measured at a time; the next is measured once it is.
  if (measured && !frameFence_.pending()) {
    frameFence_.set();
    awaitingCost_ = drawnAt;
    awaitedFrameStart_ = start;
    awaitedCheckMs_ = checkMs;
  }
#else
  static_cast<void>(start);
  if (measured) recordCost(*drawnAt, stats_.frameMs - checkMs);  // llvmpipe has drawn it by the present
#endif
}

bool Viewer::awaitingFrameCost() const {
#ifdef __EMSCRIPTEN__
  return frameFence_.pending();
#else
  return false;
#endif
}

void Viewer::measurePreviousFrame(Clock::time_point start) {
#ifdef __EMSCRIPTEN__
  if (!frameFence_.pending() || !frameFence_.passed()) return;
  frameFence_.clear();
  const double ms = std::chrono::duration<double, std::milli>(start - awaitedFrameStart_).count();
  recordCost(*awaitingCost_, ms - awaitedCheckMs_);
#else
  static_cast<void>(start);
#endif
}

void Viewer::tagFrame(const std::optional<FrameQuality>& quality) {
  const FrameQuality shown = quality ? *quality : drawnQuality_;
  lastFrame_.sceneFull = shown.full();
  lastFrame_.regions = presentRegions_;
  lastFrame_.sceneScale = shown.scale;
  lastFrame_.kind = !quality               ? "panel-only"
                    : !quality->full()     ? "interactive"
                    : drawnQuality_.full() ? "full"
                                           : "refined";
  if (!timings_.enabled()) return;
  std::string detail;
  if (quality && !quality->full()) {
    char text[96];
    std::snprintf(text, sizeof text, "scale %.3f, %d sample(s), N at most %d", quality->scale,
                  quality->multisampled ? sceneSamples_ : 1, quality->subdivisionCap);
    detail = text;
  }
  timings_.tag(lastFrame_.kind, detail);
}

}  // namespace eggshade
