// Damage: rectangles merged as they come, so that the list stays short and never overlaps.
#include "core/damage.hpp"

#include <algorithm>

namespace eggshade {
namespace {

// Whether two rectangles overlap or lie within `gap` pixels of each other.
bool near(const PixelRect& a, const PixelRect& b, int gap) {
  return a.x - gap < b.x + b.width && b.x - gap < a.x + a.width && a.y - gap < b.y + b.height &&
         b.y - gap < a.y + a.height;
}

}  // namespace

void Damage::add(const PixelRect& rect) {
  PixelRect r = intersect(rect, PixelRect{0, 0, width_, height_});
  if (all_ || r.empty()) return;
  // A merged rectangle may now reach others: merge until none is near.
  for (bool merged = true; merged;) {
    merged = false;
    for (auto it = rects_.begin(); it != rects_.end(); ++it)
      if (near(*it, r, kMergeDistance)) {
        r = unite(r, *it);
        rects_.erase(it);
        merged = true;
        break;
      }
  }
  rects_.push_back(r);
  if (static_cast<int>(rects_.size()) > kMaxRects) {
    PixelRect box;
    for (const PixelRect& k : rects_) box = unite(box, k);
    rects_.assign(1, box);
  }
}

std::vector<PixelRect> Damage::rects() const {
  if (all_) return {PixelRect{0, 0, width_, height_}};
  return rects_;
}

long long Damage::area() const {
  long long sum = 0;
  for (const PixelRect& r : rects()) sum += static_cast<long long>(r.width) * r.height;
  return sum;
}

}  // namespace eggshade
