// The toasts (app/state/toasts): they come, stay their time (errors longer), merge repeats and
// are bounded.
#include <gtest/gtest.h>

#include <string>

#include "app/state/toasts.hpp"

namespace eggshade {
namespace {

TEST(Toasts, ComeAndGoInTime) {
  Toasts t;
  t.post("saved a.json", ToastKind::Success);
  EXPECT_EQ(t.shown().size(), 1u);
  EXPECT_FALSE(t.nextExpiry());  // its time starts at the next update
  t.update(100);
  EXPECT_DOUBLE_EQ(*t.nextExpiry(), 100 + Toasts::kInfoSeconds);
  t.post("cannot read b.json", ToastKind::Error);
  t.update(101);
  EXPECT_FALSE(t.update(102));
  EXPECT_TRUE(t.update(100 + Toasts::kInfoSeconds));  // the first one goes
  ASSERT_EQ(t.shown().size(), 1u);
  EXPECT_EQ(t.shown()[0].kind, ToastKind::Error);  // errors stay longer
  t.post("cannot read b.json", ToastKind::Error);  // the same again: once, with a new time
  t.update(105);
  EXPECT_EQ(t.shown().size(), 1u);
  EXPECT_DOUBLE_EQ(*t.nextExpiry(), 105 + Toasts::kErrorSeconds);
  for (int k = 0; k < 10; ++k) t.post("n" + std::to_string(k));
  EXPECT_EQ(t.shown().size(), Toasts::kMaxShown);
  EXPECT_EQ(t.shown().back().text, "n9");
}

}  // namespace
}  // namespace eggshade
