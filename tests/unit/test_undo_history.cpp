// The undo history's names for a change (app/state/undo_history): what the Edit menu says.
#include <gtest/gtest.h>

#include "app/state/undo_history.hpp"
#include "core/scene.hpp"

namespace eggshade {
namespace {

TEST(UndoHistory, NamesTheChange) {
  Scene a = defaultScene(), b = a;
  b.lights[1].diffuse = Colour(0, 1, 0);
  EXPECT_EQ(describeChange(a, b), "light 2");
  b.camera.fov = 30;
  EXPECT_EQ(describeChange(a, b), "scene");
  Scene c = a;
  c.lights.pop_back();
  EXPECT_EQ(describeChange(a, c), "lights");
  c = a;
  c.subdivisions = 8;
  EXPECT_EQ(describeChange(a, c), "subdivisions");
}

}  // namespace
}  // namespace eggshade
