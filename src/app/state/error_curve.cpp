// One image per step: the reference, then Gouraud, Phong and analytic at each N, compared as the
// difference view compares.
#include "app/state/error_curve.hpp"

#include <algorithm>
#include <iterator>

namespace eggshade {

void ErrorCurve::start(const Scene& scene, int terms, int solo) {
  scene_ = scene;
  terms_ = terms, solo_ = solo;
  running_ = true;
  step_ = 0;
  points_.clear();
}

bool ErrorCurve::measured(const Scene& scene, int terms, int solo) const {
  return (running_ || !points_.empty()) && scene == scene_ && terms == terms_ && solo == solo_;
}

std::size_t ErrorCurve::totalSteps() { return 1 + kStepsPerSubdivisions * std::size(kSubdivisions); }

double ErrorCurve::progress() const { return running_ ? double(step_) / totalSteps() : 1.0; }

Image ErrorCurve::draw(const DrawImage& drawImage, Shading shading, int subdivisions, SurfaceView surface) {
  Scene s = scene_;
  s.shading = shading;
  s.subdivisions = subdivisions;
  if (surface == SurfaceView::Coverage) s.background = Colour(0);
  FrameOptions options;
  options.comparison.terms = terms_;
  options.solo = solo_;
  options.surface = surface;
  return drawImage(planFrame(s, options, kWidth, kHeight), meshes_);
}

void ErrorCurve::step(const DrawImage& drawImage) {
  if (!running_) return;
  if (step_ == 0) {
    reference_ = draw(drawImage, Shading::Phong, kReferenceSubdivisions, SurfaceView::Lit);
    mask_ = draw(drawImage, Shading::Phong, kReferenceSubdivisions, SurfaceView::Coverage);
  } else {
    const std::size_t k = (step_ - 1) / kStepsPerSubdivisions;
    const int n = kSubdivisions[k];
    switch ((step_ - 1) % kStepsPerSubdivisions) {
      case 0: gouraud_ = draw(drawImage, Shading::Gouraud, n, SurfaceView::Lit); break;
      case 1: phong_ = draw(drawImage, Shading::Phong, n, SurfaceView::Lit); break;
      case 2: analytic_ = draw(drawImage, Shading::Analytic, n, SurfaceView::Lit); break;
      default: {
        // The shading's error, not the outline's: only the pixels where both the coarse egg and
        // the reference are (a coarse outline lies inside the true one).
        Image both = draw(drawImage, Shading::Phong, n, SurfaceView::Coverage);
        for (std::size_t i = 0; i < both.rgba.size(); ++i)
          both.rgba[i] = std::min(both.rgba[i], mask_.rgba[i]);
        Point p{n, {}, {}, {}};
        differenceHeatMap(reference_, gouraud_, both, 1, p.gouraud);
        differenceHeatMap(reference_, phong_, both, 1, p.phong);
        differenceHeatMap(reference_, analytic_, both, 1, p.analytic);
        points_.push_back(p);
      }
    }
  }
  if (++step_ >= totalSteps()) running_ = false;  // the loop then drops its target
}

}  // namespace eggshade
