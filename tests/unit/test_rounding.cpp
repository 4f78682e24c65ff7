// Numbers as the files write them: rounded to the decimals their sliders show, and never -0 in a
// scene file or an OBJ file (core/scene_rules, core/obj_export).
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "core/egg.hpp"
#include "core/obj_export.hpp"
#include "core/scene_json.hpp"
#include "core/scene_rules.hpp"

namespace eggshade {
namespace {

TEST(Rounding, NearestDecimalAndNoNegativeZero) {
  EXPECT_EQ(roundToDecimals(-13.000000000000114, 1), -13.0);
  EXPECT_EQ(roundToDecimals(0.1234, 3), 0.123);
  EXPECT_EQ(formatNumber(roundToDecimals(0.30000000000000004, 1)), "0.3");
  EXPECT_FALSE(std::signbit(roundToDecimals(-0.04, 1)));
  EXPECT_EQ(formatNumber(-0.0), "0.0");
  EXPECT_EQ(formatValue(-0.0), "0");
  Scene s = defaultScene();
  s.camera.azimuth = -0.0;
  s.lights[0].ambient = Colour(-0.0, 0, 0);
  EXPECT_EQ(sceneToJson(s).find("-0"), std::string::npos);
}

TEST(Rounding, ObjFilesHaveNoNegativeZero) {
  const std::string obj = meshToObj(buildEggMesh(8));
  EXPECT_FALSE(std::regex_search(obj, std::regex("(^|\\s)-0(\\s|$)"))) << "an OBJ component is written as -0";
  EXPECT_NE(obj.find(" 0 "), std::string::npos);  // the zeros are there, without a sign
}

}  // namespace
}  // namespace eggshade
