// Scene files: defaults, overrides, round trips, and one precise message per kind of mistake.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "core/scene_json.hpp"
#include "core/scene_rules.hpp"

namespace eggshade {
namespace {

TEST(SceneJson, EmptyObjectIsTheDefaultScene) { EXPECT_EQ(parseScene("{}", "t.json"), defaultScene()); }

TEST(SceneJson, DefaultsAreTheContractsValues) {
  const Scene s = defaultScene();
  EXPECT_EQ(s.shading, Shading::Phong);
  EXPECT_EQ(s.specularModel, SpecularModel::Blinn);
  EXPECT_FALSE(s.srgb);
  EXPECT_EQ(s.subdivisions, 20);
  EXPECT_EQ(s.material.shininess, 20);
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].diffuse, Colour(1, 0, 0));
  EXPECT_EQ(s.lights[1].diffuse, Colour(0, 0, 1));
  EXPECT_EQ(s.lights[0].azimuth, -45);
  EXPECT_EQ(s.lights[1].azimuth, 45);
  EXPECT_EQ(s.lights[0].attenuation.linear, 0.05);
  EXPECT_EQ(s.lights[0].attenuation.quadratic, 0.001);
  EXPECT_EQ(s.camera.distance, 25);
  EXPECT_EQ(s.camera.elevation, 15);
  EXPECT_EQ(s.background, Colour(0.08, 0.08, 0.1));
}

TEST(SceneJson, TheContractsExampleParsesToTheDefaults) {
  const char* example = R"({
    "format": "eggshade-scene", "version": 1,
    "shading": "phong", "specular": "blinn", "srgb": false,
    "egg": { "subdivisions": 20 },
    "material": { "ambient": [1,1,1], "diffuse": [1,1,1], "specular": [1,1,1],
                  "emission": [0,0,0], "shininess": 20 },
    "ambient": [0.2, 0.2, 0.2],
    "lights": [
      { "enabled": true, "ambient": [0.1,0.1,0.1], "diffuse": [1,0,0], "specular": [1,1,1],
        "azimuth": -45, "elevation": 30, "distance": 10,
        "attenuation": { "constant": 1.0, "linear": 0.05, "quadratic": 0.001 } },
      { "enabled": true, "ambient": [0.1,0.1,0.1], "diffuse": [0,0,1], "specular": [1,1,1],
        "azimuth": 45, "elevation": 30, "distance": 10,
        "attenuation": { "constant": 1.0, "linear": 0.05, "quadratic": 0.001 } }
    ],
    "camera": { "azimuth": 0, "elevation": 15, "distance": 25, "fov": 45 },
    "background": [0.08, 0.08, 0.1]
  })";
  EXPECT_EQ(parseScene(example, "contract.json"), defaultScene());
}

TEST(SceneJson, MissingLightFieldsTakeDefaultLightIModTwo) {
  const Scene s = parseScene(R"({"lights": [{"azimuth": 10}, {}, {"enabled": false}]})", "t.json");
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].azimuth, 10);
  EXPECT_EQ(s.lights[0].diffuse, Colour(1, 0, 0));
  EXPECT_EQ(s.lights[1].diffuse, Colour(0, 0, 1));
  EXPECT_EQ(s.lights[2].diffuse, Colour(1, 0, 0));  // light 2 takes default light 0
  EXPECT_EQ(s.lights[2].azimuth, -45);
  EXPECT_FALSE(s.lights[2].enabled);
  EXPECT_TRUE(parseScene(R"({"lights": []})", "t.json").lights.empty());
}

TEST(SceneJson, RoundTripIsExact) {
  Scene s = defaultScene();
  s.shading = Shading::Flat;
  s.specularModel = SpecularModel::Phong;
  s.srgb = true;
  s.subdivisions = 2048;
  s.material.diffuse = {0.1, 1.0 / 3.0, 2.5};
  s.material.shininess = 0.1 + 0.2;  // not a short decimal
  s.lights.push_back(defaultLight(2));
  s.lights.back().azimuth = -1234.5678e-3;
  s.lights.back().attenuation = {0, 0, 1e-7};
  s.camera = {359.99, -89, 200, 10};
  s.background = {0, 0, 0};
  const std::string text = sceneToJson(s);
  const Scene back = parseScene(text, "round.json");
  EXPECT_EQ(back, s);
  EXPECT_EQ(sceneToJson(back), text);
  Scene none = defaultScene();
  none.lights.clear();
  EXPECT_EQ(parseScene(sceneToJson(none), "none.json"), none);
}

TEST(SceneJson, EveryShadingIsReadAndWrittenByItsKey) {
  for (const ShadingName& n : kShadingNames) {
    Scene s = defaultScene();
    s.shading = n.shading;
    const std::string text = sceneToJson(s);
    EXPECT_NE(text.find(std::string("\"shading\": \"") + n.key + "\""), std::string::npos) << text;
    EXPECT_EQ(parseScene(text, "round.json"), s) << n.key;
  }
  EXPECT_EQ(parseScene(R"({"shading": "analytic"})", "a.json").shading, Shading::Analytic);
}

TEST(SceneJson, SaveAndLoadAFile) {
  const std::string path = testing::TempDir() + "/eggshade_save_test.json";
  Scene s = defaultScene();
  s.camera.azimuth = 33;
  saveSceneFile(path, s);
  EXPECT_EQ(loadSceneFile(path), s);
  std::filesystem::remove(path);
}

struct BadCase {
  const char* text;
  const char* field;    // the JSON path the message must name
  const char* allowed;  // a fragment of the message that says what is allowed
};

// Names the case in test listings (CTest shows the parameter).
void PrintTo(const BadCase& c, std::ostream* os) {
  std::string name = c.text;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  *os << name.substr(0, 60);
}

class BadScene : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScene, IsRejectedWithFieldAndAllowedRange) {
  const BadCase& c = GetParam();
  try {
    parseScene(c.text, "bad.json");
    FAIL() << "accepted: " << c.text;
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.field(), c.field) << what;
    EXPECT_NE(what.find(c.allowed), std::string::npos) << what;
    EXPECT_EQ(what.rfind("bad.json: ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadScene,
    ::testing::Values(
        BadCase{R"({"shading": "toon"})", "shading", "\"gouraud\", \"phong\", \"flat\", \"analytic\""},
        BadCase{R"({"shading": 1})", "shading", "\"gouraud\""},
        BadCase{R"({"specular": "cook"})", "specular", "\"blinn\", \"phong\""},
        BadCase{R"({"srgb": 1})", "srgb", "true or false"},
        BadCase{R"({"egg": {"subdivisions": 7}})", "egg.subdivisions", "even integer 4-2048"},
        BadCase{R"({"egg": {"subdivisions": 2}})", "egg.subdivisions", "even integer 4-2048"},
        BadCase{R"({"egg": {"subdivisions": 4096}})", "egg.subdivisions", "even integer 4-2048"},
        BadCase{R"({"egg": {"subdivisions": 64.5}})", "egg.subdivisions", "even integer 4-2048"},
        BadCase{R"({"egg": {"subdivisions": "64"}})", "egg.subdivisions", "even integer 4-2048"},
        BadCase{R"({"material": {"shininess": 129}})", "material.shininess", "0-128"},
        BadCase{R"({"material": {"shininess": -1}})", "material.shininess", "0-128"},
        BadCase{R"({"material": {"diffuse": [1, 1]}})", "material.diffuse", "three finite numbers >= 0"},
        BadCase{R"({"material": {"diffuse": [1, -0.5, 1]}})", "material.diffuse[1]", ">= 0"},
        BadCase{
            R"({"material": {"diffuse": [1, true, 1]}})", "material.diffuse[1]",
            "a finite number >= 0 and at most 1e6 (more overflows the renderer's 32-bit floats) (got true)"},
        // The ranges that keep every accepted value finite in the renderer's floats.
        BadCase{R"({"material": {"diffuse": [1e308, 1, 1]}})", "material.diffuse[0]", "at most 1e6"},
        BadCase{R"({"ambient": [0, 0, 1000001]})", "ambient[2]", "at most 1e6"},
        BadCase{R"({"lights": [{"distance": 1e308}]})", "lights[0].distance", "at most 1e6"},
        BadCase{R"({"lights": [{"attenuation": {"constant": 1e7}}]})", "lights[0].attenuation.constant",
                "at most 1e6"},
        BadCase{R"({"lights": [{"attenuation": {"constant": 0, "linear": 5e-324, "quadratic": 0}}]})",
                "lights[0].attenuation", "nor all below 1e-12"},
        BadCase{R"({"material": {"glossy": 1}})", "material.glossy", "allowed here: ambient"},
        BadCase{R"({"ambient": "grey"})", "ambient", "three finite numbers"},
        BadCase{R"({"lights": {}})", "lights", "array of 0 to 8 lights"},
        BadCase{R"({"lights": [{},{},{},{},{},{},{},{},{}]})", "lights", "0 to 8 lights (got 9 lights)"},
        BadCase{R"({"lights": [{}, {"distance": 0}]})", "lights[1].distance", "> 0"},
        BadCase{R"({"lights": [{"elevation": 91}]})", "lights[0].elevation", "-90 to 90"},
        BadCase{R"({"lights": [{"enabled": "yes"}]})", "lights[0].enabled", "true or false"},
        BadCase{R"({"lights": [{}, {"attenuation": {"linear": -1}}]})", "lights[1].attenuation.linear",
                ">= 0"},
        BadCase{R"({"lights": [{"attenuation": {"constant": 0, "linear": 0, "quadratic": 0}}]})",
                "lights[0].attenuation", "not all be zero"},
        BadCase{R"({"lights": [{"attenuation": {"cubic": 1}}]})", "lights[0].attenuation.cubic",
                "allowed here"},
        BadCase{R"({"lights": [7]})", "lights[0]", "an object"},
        BadCase{R"({"camera": {"elevation": 90}})", "camera.elevation", "-89 to 89"},
        BadCase{R"({"camera": {"distance": 0.5}})", "camera.distance", "1-200"},
        BadCase{R"({"camera": {"distance": 201}})", "camera.distance", "1-200"},
        BadCase{R"({"camera": {"fov": 5}})", "camera.fov", "10-120"},
        BadCase{R"({"camera": {"azimuth": 1e999}})", "line 1, column 24", "finite doubles"},
        // Located where the number is, not where its digits first appear (here in a string).
        BadCase{"{\"shading\": \"1e400\",\n \"ambient\": [1e400, 0, 0]}", "line 2, column 14",
                "finite doubles"},
        BadCase{R"({"ambient": [0.2, 0.2, 1e-400]})", "line 1, column 24", "at least about 4.9e-324"},
        BadCase{
            R"({"ambient": [0.2, -0.0000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001, 0]})",
            "line 1, column 19", "which would silently become 0"},
        BadCase{R"({"background": [0, 0, NaN]})", "line 1, column 23", "invalid JSON"},
        BadCase{R"({"format": "other"})", "format", "\"eggshade-scene\""},
        BadCase{R"({"version": 2})", "version", "must be 1"},
        BadCase{R"({"colour": [1, 1, 1]})", "colour", "allowed here: format"},
        BadCase{R"({"shading": "phong", "shading": "flat"})", "shading", "appears twice"},
        BadCase{R"({"camera": {"fov": 40, "fov": 50}})", "camera.fov", "appears twice"},
        BadCase{R"({"lights": [{}, {"distance": 5, "distance": 6}]})", "lights[1].distance", "appears twice"},
        BadCase{R"({"lights": [[1, 2], {"a": {"b": 1, "b": 2}}]})", "lights[1].a.b", "appears twice"},
        BadCase{R"([1, 2, 3])", "(top level)", "must be an object"},
        BadCase{R"({} trailing)", "line 1, column 6", "invalid JSON"},
        BadCase{R"({"shading": "phong",})", "line 1, column 21", "invalid JSON"},
        BadCase{"", "line 1, column 1", "invalid JSON"},
        BadCase{"{\"shading\": \"ph\xffong\"}", "line 1, column 16", "invalid JSON"},
        BadCase{R"({"a": [[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]})", "(top level)",
                "nested more than 16"}));

TEST(SceneJson, NumbersAtTheEdgesOfDoubleAreReadExactly) {
  EXPECT_EQ(parseScene(R"({"camera": {"azimuth": 5e-324}})", "t.json").camera.azimuth, 5e-324);  // subnormal
  EXPECT_EQ(parseScene(R"({"camera": {"azimuth": -0.0e-999}})", "t.json").camera.azimuth, 0.0);  // a zero
  EXPECT_EQ(parseScene(R"({"camera": {"azimuth": 1.7976931348623157e308}})", "t.json").camera.azimuth,
            1.7976931348623157e308);
}

// formatNumber writes what nlohmann's dump() wrote before it used the formatter alone: the scene
// files' and the messages' numbers stay byte for byte the same.
TEST(SceneJson, NumbersAreWrittenAsTheJsonLibraryWritesThem) {
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -13.0,
                                20.0,
                                0.1,
                                0.3,
                                1e-3,
                                1e-4,
                                1e-5,
                                123456789012345.0,
                                1234567890123456.0,
                                1e15,
                                1e16,
                                1e21,
                                1e-300,
                                5e-324,
                                2.5,
                                1e6,
                                0.05,
                                0.001,
                                27.9,
                                1.0 / 3,
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::min()};
  std::mt19937_64 random(23);
  for (int k = 0; k < 20000; ++k) {
    double x = 0;
    const std::uint64_t bits = random();
    std::memcpy(&x, &bits, sizeof x);  // every exponent, every mantissa
    if (std::isfinite(x)) values.push_back(x);
    values.push_back(std::ldexp(double(random() % 100000), -int(random() % 40)));  // short decimals
  }
  for (const double x : values) ASSERT_EQ(formatNumber(x), nlohmann::json(x + 0.0).dump()) << x;
  EXPECT_EQ(formatNumber(-0.0), "0.0");
  EXPECT_EQ(formatValue(20.0), "20");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity()), "null");
}

TEST(SceneJson, TheEdgesOfTheRangesAreAccepted) {
  const Scene s = parseScene(R"({"material": {"diffuse": [1e6, 0, 1e6], "emission": [1e6, 1e6, 1e6]},
      "lights": [{"distance": 1e6, "attenuation": {"constant": 0, "linear": 0, "quadratic": 1e-12}},
                 {"distance": 5e-324, "attenuation": {"constant": 1e6, "linear": 1e6, "quadratic": 1e6}}]})",
                             "t.json");
  EXPECT_EQ(s.material.diffuse, Colour(1e6, 0, 1e6));
  EXPECT_EQ(s.lights[0].distance, 1e6);
  EXPECT_EQ(s.lights[0].attenuation.quadratic, 1e-12);
  EXPECT_EQ(s.lights[1].distance, 5e-324);
}

TEST(SceneJson, NothingAfterANulByteIsIgnored) {
  // nlohmann's lexer takes a NUL for the end of the input; the scene reader must not.
  const std::string text("{\"shading\": \"flat\"}\0{\"shading\": [", 32);
  try {
    parseScene(text, "nul.json");
    FAIL() << "accepted a scene with a NUL byte";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.field(), "line 1, column 20");
    EXPECT_NE(std::string(e.what()).find("NUL byte"), std::string::npos) << e.what();
  }
}

TEST(SceneJson, VeryDeepNestingIsRejectedWithoutExhaustingTheStack) {
  const std::string deep = "{\"a\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  try {
    parseScene(deep, "deep.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("nested more than"), std::string::npos) << e.what();
  }
}

TEST(SceneFile, MissingFileIsReportedWithItsName) {
  try {
    loadSceneFile("/nonexistent/scene.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/scene.json: (file): cannot be read", 0), 0u)
        << e.what();
  }
}

TEST(SceneFile, DirectoryIsRejected) { EXPECT_THROW(loadSceneFile(testing::TempDir()), SceneError); }

TEST(SceneFile, OversizedFileIsRejectedBeforeParsing) {
  const std::string path = testing::TempDir() + "/eggshade_big.json";
  {
    std::ofstream out(path);
    out << "{" << std::string(kMaxSceneFileBytes + 10, ' ') << "}";
  }
  try {
    loadSceneFile(path);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than 1 MiB"), std::string::npos);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace eggshade
