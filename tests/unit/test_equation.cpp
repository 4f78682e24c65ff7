// The user's equation before any compiler (core/equation.hpp): what it declares, what is refused
// and why, at which line; and the scene file's "equation", its round trip and its mistakes.
#include <gtest/gtest.h>

#include "core/equation.hpp"
#include "core/scene_json.hpp"

namespace eggshade {
namespace {

std::string firstProblem(const std::string& source) {
  const EquationCheck check = checkEquation(source);
  return check.problems.empty() ? "" : describe(check.problems.front());
}

TEST(EquationCheck, ASliderCommentDeclaresAParameter) {
  const EquationCheck check = checkEquation(
      "// a comment: uniform float not_this; // slider 0 1 0\n"
      "uniform float roughness; // slider 0 1 0.5\n"
      "/* uniform float nor_this;\n   uniform float this_either; */\n"
      "  uniform   float gain ;  //  slider -2 2e1 1\n");
  ASSERT_TRUE(check.problems.empty()) << describe(check.problems.front());
  ASSERT_EQ(check.parameters.size(), 2u);
  EXPECT_EQ(check.parameters[0].name, "roughness");
  EXPECT_EQ(check.parameters[0].line, 2);
  EXPECT_EQ(check.parameters[0].initial, 0.5);
  EXPECT_EQ(check.parameters[1].name, "gain");
  EXPECT_EQ(check.parameters[1].min, -2);
  EXPECT_EQ(check.parameters[1].max, 20);
  EXPECT_EQ(check.parameters[1].line, 5);
}

TEST(EquationCheck, EachMistakeIsNamedAtItsLine) {
  EXPECT_EQ(firstProblem("\nuniform float k;\n"),
            "line 2: `k` needs a slider comment: `uniform float NAME; // slider MIN MAX INITIAL`");
  EXPECT_EQ(firstProblem("uniform vec3 k; // slider 0 1 0\n").substr(0, 36),
            "line 1: a parameter is declared alon");
  EXPECT_EQ(firstProblem("uniform float k; // slider 1 0 0.5\n"),
            "line 1: `k`: the slider needs MIN < MAX and INITIAL between them");
  EXPECT_EQ(firstProblem("uniform float k; // slider 0 1 2\n"),
            "line 1: `k`: the slider needs MIN < MAX and INITIAL between them");
  EXPECT_EQ(firstProblem("uniform float k; // slider 0 inf 0\n"),
            "line 1: `k`: MIN, MAX and INITIAL are finite numbers within ±1e6");
  EXPECT_EQ(firstProblem("uniform float u_eye; // slider 0 1 0\n"),
            "line 1: `u_eye`: names starting with u_ or gl_ are eggshade's and GL's own");
  EXPECT_EQ(firstProblem("uniform float a; // slider 0 1 0\nuniform float a; // slider 0 1 0\n"),
            "line 2: `a` is declared twice (line 1)");
  EXPECT_EQ(firstProblem("  #include \"egg.glsl\"\n").substr(0, 36), "line 1: #include is not allowed here");
  EXPECT_EQ(firstProblem("#version 330 core\n").substr(0, 36), "line 1: #version is not allowed here");
  EXPECT_EQ(firstProblem("#extension GL_foo : enable\n").substr(0, 38),
            "line 1: #extension is not allowed here");
  EXPECT_EQ(firstProblem(std::string("a\0b", 3)), "the equation holds a NUL byte");
  EXPECT_EQ(firstProblem(std::string(kMaxEquationBytes + 1, ' ')),
            "the equation has 16385 bytes, at most 16384");
  std::string many;
  for (std::size_t k = 0; k <= kMaxEquationParameters; ++k)
    many += "uniform float p" + std::to_string(k) + "; // slider 0 1 0\n";
  EXPECT_EQ(firstProblem(many), "line 17: at most 16 parameters");
  // #if and #define are the equation's to use (the shipped one tests SPECULAR_MODEL).
  EXPECT_EQ(firstProblem("#define K 2.0\n#if SPECULAR_MODEL == 0\n#endif\n"), "");
}

TEST(EquationCheck, ANewTextKeepsTheValuesOfTheParametersItStillDeclaresInRange) {
  UserEquation e;
  e.source = "uniform float a; // slider 0 1 0\nuniform float b; // slider 0 1 0\n";
  e.values = {{"a", 0.25}, {"b", 0.75}};
  const UserEquation next =
      withSource(e, "uniform float a; // slider 0 1 0\nuniform float c; // slider 0 0.5 0\n");
  EXPECT_EQ(next.values, (std::map<std::string, double>{{"a", 0.25}}));
  const UserEquation narrowed = withSource(e, "uniform float b; // slider 0 0.5 0\n");
  EXPECT_TRUE(narrowed.values.empty()) << "0.75 is outside the new range";
}

TEST(EquationSceneFile, SavedWithTheSceneAndLoadedBackEqual) {
  Scene scene = defaultScene();
  EXPECT_EQ(sceneToJson(scene).find("equation"), std::string::npos) << "no equation, no key";
  scene.equation.source =
      "uniform float k; // slider 0 1 0.5\n// \"quotes\" and a tab\t and é\nLightTerms lightTerms(...);\n";
  scene.equation.values["k"] = 0.125;
  EXPECT_EQ(parseScene(sceneToJson(scene), "t.json"), scene);
}

TEST(EquationSceneFile, AMistakeNamesTheFieldAndTheRange) {
  const auto error = [](const std::string& equation) {
    try {
      parseScene("{\"equation\": " + equation + "}", "s.json");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(error("{}"), "s.json: equation.source: missing (the GLSL text of the equation's lightTerms())");
  EXPECT_EQ(error("{\"source\": \"uniform float k;\"}"),
            "s.json: equation.source: line 1: `k` needs a slider comment: `uniform float NAME; // slider MIN "
            "MAX INITIAL`");
  EXPECT_EQ(error("{\"source\": \"uniform float k; // slider 0 1 0\", \"parameters\": {\"k\": 2}}"),
            "s.json: equation.parameters.k: must be a number 0.0 to 1.0 (its slider, line 1) (got 2)");
  EXPECT_EQ(error("{\"source\": \"\", \"parameters\": {\"q\": 0}}"),
            "s.json: equation.parameters.q: the equation declares no such parameter (declared: none)");
  EXPECT_EQ(error("{\"source\": 3}").substr(0, 35), "s.json: equation.source: must be a ");
  EXPECT_EQ(error("{\"source\": \"\", \"extra\": 1}").substr(0, 37), "s.json: equation.extra: unknown key (");
}

}  // namespace
}  // namespace eggshade
