// "Error against N" (docs/viewer.md, comparison): for the current scene, Gouraud's, Phong's and
// the analytic shading's mean difference from the reference (Phong at N = 1024) for N = 4 to 256, over the
// pixels where both eggs are (the shading's error, not the outline's), measured one image at a
// time between the viewer's frames, so that the window never freezes.
#pragma once

#include <functional>
#include <vector>

#include "app/state/error_measurement.hpp"
#include "core/difference.hpp"
#include "core/egg.hpp"
#include "core/frame_plan.hpp"
#include "core/image.hpp"
#include "core/scene.hpp"

namespace eggshade {

class ErrorCurve final : public ErrorMeasurement {
 public:
  // The subdivisions measured (app/error_measurement.hpp), and the size of the images compared
  // (the egg fills them).
  static constexpr const auto& kSubdivisions = kErrorCurveSubdivisions;
  static constexpr int kWidth = 320, kHeight = 320, kSamples = 4;
  using Point = ErrorCurvePoint;

  // Draws `plan` into an image of kWidth × kHeight with kSamples and reads it back: the loop's
  // renderer does it, so that the measurement itself needs no GL (and the panel can hold it).
  using DrawImage = std::function<Image(const FramePlan& plan, EggMeshCache& meshes)>;

  void start(const Scene& scene, int terms, int solo) override;
  bool running() const override { return running_; }
  // Draws and compares one image with `drawImage` (its GL context current); call between frames.
  void step(const DrawImage& drawImage);
  double progress() const override;
  const std::vector<Point>& points() const override { return points_; }
  bool measured(const Scene& scene, int terms, int solo) const override;
  bool empty() const { return points_.empty() && !running_; }

 private:
  Image draw(const DrawImage& drawImage, Shading shading, int subdivisions, SurfaceView surface);
  // Step 0 draws the reference and its outline; each N takes four: Gouraud, Phong, analytic, its
  // outline.
  static constexpr std::size_t kStepsPerSubdivisions = 4;
  static std::size_t totalSteps();

  Scene scene_;
  int terms_ = kAllTerms, solo_ = -1;
  bool running_ = false;
  std::size_t step_ = 0;
  EggMeshCache meshes_;
  Image reference_, mask_, gouraud_, phong_, analytic_;
  std::vector<Point> points_;
};

}  // namespace eggshade
