// A rectangle of pixels: the one value the layers above core share for "where on a target"
// (a region's scissor, a damaged box, the window's presented rectangles). Plain data.
#pragma once

namespace eggshade {

// A rectangle of a target in pixels, from its top-left corner (as images and windows count).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool contains(int px, int py) const { return px >= x && px < x + width && py >= y && py < y + height; }
  bool empty() const { return width <= 0 || height <= 0; }
  bool operator==(const PixelRect&) const = default;
};

// The pixels both hold (empty when they do not meet).
PixelRect intersect(const PixelRect& a, const PixelRect& b);
// The smallest rectangle holding both (an empty one adds nothing).
PixelRect unite(const PixelRect& a, const PixelRect& b);

}  // namespace eggshade
