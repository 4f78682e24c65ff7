// ImGuiPointer: Dear ImGui is shown the pointer at a frame's button events, and a release that
// came with its press in one frame is shown in the next frame where it happened.
#include <gtest/gtest.h>

#include "platform/imgui_pointer.hpp"

namespace eggshade {
namespace {

InputEvent press(double x, double y) { return MouseButtonEvent{MouseButton::Left, true, x, y, {}}; }
InputEvent release(double x, double y) { return MouseButtonEvent{MouseButton::Left, false, x, y, {}}; }
InputEvent move(double x, double y) { return CursorEvent{x, y}; }

void expectAt(const std::optional<ImVec2>& shown, float x, float y) {
  ASSERT_TRUE(shown.has_value());
  EXPECT_EQ(shown->x, x);
  EXPECT_EQ(shown->y, y);
}

TEST(ImGuiPointer, WithoutButtonsImGuiReadsThePointerItself) {
  ImGuiPointer pointer;
  EXPECT_FALSE(pointer.next({move(10, 10), move(20, 20)}).has_value());
  EXPECT_FALSE(pointer.next({}).has_value());
  EXPECT_FALSE(pointer.pending());
}

TEST(ImGuiPointer, APressIsShownWhereItHappened) {
  ImGuiPointer pointer;
  expectAt(pointer.next({move(10, 10), press(10, 10), move(300, 200)}), 10, 10);
  EXPECT_FALSE(pointer.pending());
}

// The file browser's row clicked, the pointer on to Save before the frame starts: the release is
// shown on the row.
TEST(ImGuiPointer, AReleaseIsShownWhereItHappenedNotWhereThePointerWent) {
  ImGuiPointer pointer;
  expectAt(pointer.next({press(50, 60)}), 50, 60);
  expectAt(pointer.next({release(51, 60), move(400, 500), move(729, 571)}), 51, 60);
  EXPECT_FALSE(pointer.next({}).has_value());  // then the pointer where it is
}

TEST(ImGuiPointer, APressAndItsReleaseInOneFrameShowTheReleaseInTheNext) {
  ImGuiPointer pointer;
  expectAt(pointer.next({press(50, 60), release(52, 61), move(729, 571)}), 50, 60);
  EXPECT_TRUE(pointer.pending());
  expectAt(pointer.next({}), 52, 61);
  EXPECT_FALSE(pointer.pending());
  EXPECT_FALSE(pointer.next({}).has_value());
}

TEST(ImGuiPointer, TheCarriedReleaseComesBeforeTheNextFramesEvents) {
  ImGuiPointer pointer;
  pointer.next({press(50, 60), release(50, 60)});
  expectAt(pointer.next({move(700, 500), press(700, 500)}), 50, 60);
}

}  // namespace
}  // namespace eggshade
