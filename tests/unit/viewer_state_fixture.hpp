// The viewer's state under test without a window: a 1000x700 window's state over the default
// scene, and the pointer's and keys' events the platform would hand it (one fixture class for
// every file of its suite: GoogleTest requires it, so none of this is in an unnamed namespace).
#pragma once

#include <gtest/gtest.h>

#include "app/state/viewer_state.hpp"

namespace eggshade {
inline MouseButtonEvent press(MouseButton b, double x, double y) { return {b, true, x, y, {}}; }
inline MouseButtonEvent release(MouseButton b, double x, double y) { return {b, false, x, y, {}}; }
inline KeyEvent character(char c) {
  KeyEvent e;
  e.key = Key::Character;
  e.character = c;
  return e;
}

inline KeyEvent shifted(char c) {
  KeyEvent e = character(c);
  e.mods.shift = true;
  return e;
}
inline MouseButtonEvent ctrlPress(double x, double y) {
  MouseButtonEvent e = press(MouseButton::Left, x, y);
  e.mods.ctrl = true;
  return e;
}

class ViewerStateTest : public ::testing::Test {
 protected:
  ViewerStateTest() : state(defaultScene()) {
    state.setWindowSize(1000, 700);
    start = state.snapshot();
  }
  // What the loop compares: a changed snapshot is a new picture to draw.
  bool pictureChanged() const { return state.snapshot() != start; }
  void dragBy(MouseButton b, double dx, double dy, bool captured = false) {
    state.handle(press(b, 500, 300), captured, false);
    state.handle(CursorEvent{500 + dx / 2, 300 + dy / 2}, captured, false);
    state.handle(CursorEvent{500 + dx, 300 + dy}, captured, false);
    state.handle(release(b, 500 + dx, 300 + dy), captured, false);
  }
  ViewerState state;
  ViewerState::Snapshot start;
};

}  // namespace eggshade
