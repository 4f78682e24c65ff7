// What of a window's image a frame changes: a few rectangles, or all of it. The viewer redraws
// and presents only these where the window keeps its pixels between frames (docs/viewer.md
// "The viewer's frame").
#pragma once

#include <vector>

#include "core/frame_plan.hpp"

namespace eggshade {

class Damage {
 public:
  // More rectangles than this are drawn as their bounding box: each one costs a pass of the
  // panel's triangles, however small it is.
  static constexpr int kMaxRects = 8;
  // Rectangles this close are merged: two passes over neighbours cost more than one over both.
  static constexpr int kMergeDistance = 32;

  explicit Damage(int width = 0, int height = 0) : width_(width), height_(height) {}
  // Adds `rect`, clipped to the window; merged with any it overlaps or nearly touches.
  void add(const PixelRect& rect);
  void addAll() { all_ = true; }
  bool all() const { return all_; }
  bool empty() const { return !all_ && rects_.empty(); }
  // The rectangles to redraw: none overlap; the whole window when all() is set.
  std::vector<PixelRect> rects() const;
  // The pixels they cover (for the timings and the tests).
  long long area() const;

 private:
  int width_, height_;
  bool all_ = false;
  std::vector<PixelRect> rects_;
};

}  // namespace eggshade
