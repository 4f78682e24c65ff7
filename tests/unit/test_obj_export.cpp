// OBJ output (core/obj_export): never a -0 component.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "core/egg.hpp"
#include "core/obj_export.hpp"

namespace eggshade {
namespace {

TEST(Rounding, ObjFilesHaveNoNegativeZero) {
  const std::string obj = meshToObj(buildEggMesh(8));
  EXPECT_FALSE(std::regex_search(obj, std::regex("(^|\\s)-0(\\s|$)"))) << "an OBJ component is written as -0";
  EXPECT_NE(obj.find(" 0 "), std::string::npos);  // the zeros are there, without a sign
}

}  // namespace
}  // namespace eggshade
