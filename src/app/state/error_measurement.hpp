// What the panel's "error against N" asks of the measurement, without its GL: start it, read the
// curve so far. app/error_curve.hpp measures on the GPU between the viewer's frames; the panel
// holds only this interface (it draws no GL object).
#pragma once

#include <iterator>
#include <vector>

#include "core/difference.hpp"
#include "core/scene.hpp"

namespace eggshade {

// The subdivisions measured, from the coarsest to the finest (the plot's axis and its help).
inline constexpr int kErrorCurveSubdivisions[] = {4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256};
inline constexpr int kErrorCurveFirst = kErrorCurveSubdivisions[0];
inline constexpr int kErrorCurveLast = kErrorCurveSubdivisions[std::size(kErrorCurveSubdivisions) - 1];

struct ErrorCurvePoint {
  int subdivisions;
  DifferenceStats gouraud, phong, analytic;  // against the reference
};

class ErrorMeasurement {
 public:
  virtual ~ErrorMeasurement() = default;
  // Starts measuring `scene` with the view's terms and solo (a measurement under way is dropped).
  virtual void start(const Scene& scene, int terms, int solo) = 0;
  virtual bool running() const = 0;
  // 0 to 1.
  virtual double progress() const = 0;
  virtual const std::vector<ErrorCurvePoint>& points() const = 0;
  // Whether `scene` (with terms and solo) is what was measured: the curve belongs to that scene.
  virtual bool measured(const Scene& scene, int terms, int solo) const = 0;
};

}  // namespace eggshade
