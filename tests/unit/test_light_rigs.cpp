// The light rigs (app/state/light_rigs): valid scenes, the report's first, the others white.
#include <gtest/gtest.h>

#include <cstddef>

#include "app/state/light_rigs.hpp"
#include "core/scene.hpp"
#include "core/scene_json.hpp"

namespace eggshade {
namespace {

TEST(LightRigs, AreValidScenesAndStartWithTheReports) {
  ASSERT_EQ(lightRigs().size(), 4u);
  EXPECT_EQ(lightRigs()[0].lights, defaultScene().lights);
  for (const LightRig& rig : lightRigs()) {
    Scene s = defaultScene();
    s.lights = rig.lights;
    // Every value within the scene file's rules: the rig saves and loads back the same.
    EXPECT_EQ(parseScene(sceneToJson(s), rig.name), s) << rig.name;
    EXPECT_EQ(matchingRig(rig.lights), &rig);
  }
  for (std::size_t k = 1; k < lightRigs().size(); ++k)
    for (const Light& l : lightRigs()[k].lights)
      EXPECT_TRUE(l.diffuse.x == l.diffuse.y && l.diffuse.y == l.diffuse.z)
          << lightRigs()[k].name << ": white";
}

}  // namespace
}  // namespace eggshade
