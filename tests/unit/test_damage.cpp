// Damage: the rectangles a frame redraws stay few, clipped, and never overlap.
#include <gtest/gtest.h>

#include "core/damage.hpp"

namespace eggshade {
namespace {

bool overlap(const PixelRect& a, const PixelRect& b) { return !intersect(a, b).empty(); }

TEST(Damage, StartsEmptyAndAllCoversTheWindow) {
  Damage d(640, 480);
  EXPECT_TRUE(d.empty());
  EXPECT_TRUE(d.rects().empty());
  d.addAll();
  ASSERT_EQ(d.rects().size(), 1u);
  EXPECT_EQ(d.rects()[0], (PixelRect{0, 0, 640, 480}));
  d.add({10, 10, 5, 5});  // nothing to add to all of it
  EXPECT_EQ(d.area(), 640LL * 480);
}

TEST(Damage, ClipsToTheWindowAndDropsWhatIsOutside) {
  Damage d(100, 100);
  d.add({-20, 90, 50, 50});
  d.add({200, 200, 10, 10});
  ASSERT_EQ(d.rects().size(), 1u);
  EXPECT_EQ(d.rects()[0], (PixelRect{0, 90, 30, 10}));
}

TEST(Damage, FarRectanglesStayApartNearOnesMerge) {
  Damage d(1000, 1000);
  d.add({0, 0, 10, 10});
  d.add({500, 500, 10, 10});
  EXPECT_EQ(d.rects().size(), 2u);
  d.add({10 + Damage::kMergeDistance - 1, 0, 10, 10});  // within the distance of the first
  ASSERT_EQ(d.rects().size(), 2u);
  EXPECT_EQ(d.area(), 100LL + (10 + Damage::kMergeDistance - 1 + 10) * 10);
}

TEST(Damage, AMergedRectangleTakesInTheOnesItNowReaches) {
  Damage d(1000, 1000);
  d.add({0, 0, 10, 10});
  d.add({100, 0, 10, 10});
  d.add({0, 0, 110, 10});  // spans both
  ASSERT_EQ(d.rects().size(), 1u);
  EXPECT_EQ(d.rects()[0], (PixelRect{0, 0, 110, 10}));
}

TEST(Damage, ManyRectanglesBecomeTheirBox) {
  Damage d(1000, 1000);
  for (int k = 0; k <= Damage::kMaxRects; ++k) d.add({k * 100, k * 90, 5, 5});
  ASSERT_EQ(d.rects().size(), 1u);
  EXPECT_EQ(d.rects()[0], (PixelRect{0, 0, Damage::kMaxRects * 100 + 5, Damage::kMaxRects * 90 + 5}));
}

TEST(Damage, RectanglesNeverOverlap) {
  Damage d(800, 600);
  unsigned seed = 7;
  const auto next = [&](int bound) {
    return static_cast<int>((seed = seed * 1103515245u + 12345u) >> 16) % bound;
  };
  for (int k = 0; k < 200; ++k) {
    d.add({next(800), next(600), 1 + next(60), 1 + next(60)});
    const std::vector<PixelRect> rects = d.rects();
    ASSERT_LE(rects.size(), static_cast<std::size_t>(Damage::kMaxRects));
    for (std::size_t i = 0; i < rects.size(); ++i)
      for (std::size_t j = i + 1; j < rects.size(); ++j) ASSERT_FALSE(overlap(rects[i], rects[j]));
  }
}

TEST(Damage, IntersectOfDisjointIsEmpty) {
  EXPECT_TRUE(intersect({0, 0, 10, 10}, {10, 0, 10, 10}).empty());
  EXPECT_EQ(intersect({0, 0, 10, 10}, {5, 5, 10, 10}), (PixelRect{5, 5, 5, 5}));
}

}  // namespace
}  // namespace eggshade
