// The user's own equation (docs/equation.md) on llvmpipe: the shipped text as one's own draws
// exactly what the shipped equation does, in every shading; a compiler error comes back at its
// line and the programs that drew before stay; a declared parameter reaches the shader.
#include "core/equation.hpp"
#include "gl/offscreen_target.hpp"
#include "support/gl_test.hpp"

namespace eggshade::testing {
namespace {

class Equation : public GlTest {
 protected:
  Image draw(Renderer& r, const Scene& scene, const FrameOptions& options = {}) {
    OffscreenTarget target(200, 150, 1);
    const FramePlan plan = planFrame(scene, options, 200, 150);
    r.draw(plan, meshes(), target.target());
    return target.read();
  }
  static std::string shipped() { return ShaderLibrary().text("equation.glsl"); }
};

// A wrapped diffuse term with a slider: `wrap` 0 is Lambert's diffuse alone.
const char* const kWrapped =
    "uniform float wrap; // slider 0 1 0.5\n"
    "LightTerms lightTerms(vec3 N, vec3 L, vec3 V, Light light, Material material) {\n"
    "    LightTerms terms;\n"
    "    terms.ambient = light.ambient * material.ambient;\n"
    "    terms.diffuse = max((dot(N, L) + wrap) / (1.0 + wrap), 0.0) * light.diffuse * material.diffuse;\n"
    "    terms.specular = vec3(0.0);\n"
    "    return terms;\n"
    "}\n";

TEST_F(Equation, TheShippedTextAsYourOwnDrawsExactlyTheShippedImageInEveryShading) {
  Renderer renderer;
  Scene own = defaultScene();
  own.equation.source = shipped();
  ASSERT_TRUE(renderer.compileEquation(own.equation.source, lightingInputs(own)).empty());
  for (Shading shading : {Shading::Gouraud, Shading::Phong, Shading::Flat, Shading::Analytic}) {
    Scene scene = defaultScene();
    scene.shading = own.shading = shading;
    const Image mine = draw(renderer, own), theirs = draw(renderer, scene);
    EXPECT_EQ(compareImages(mine, theirs, 0).maxDifference, 0) << toString(shading);
  }
  // The comparison's custom side against Phong: identical halves, so a difference of zero.
  FrameOptions side;
  side.comparison.layout = Layout::Difference;
  side.comparison.left = SideShading::Phong;
  side.comparison.right = SideShading::Custom;
  draw(renderer, own, side);
  ASSERT_TRUE(renderer.differenceStats().has_value());
  EXPECT_GT(renderer.differenceStats()->eggPixels, 1000u);
  EXPECT_EQ(renderer.differenceStats()->max, 0);
}

TEST_F(Equation, ACompileErrorIsAtItsLineAndTheLastGoodEquationKeepsDrawing) {
  Renderer renderer;
  Scene scene = defaultScene();
  scene.equation.source = kWrapped;
  ASSERT_TRUE(renderer.compileEquation(scene.equation.source, lightingInputs(scene)).empty());
  const Image good = draw(renderer, scene);
  // Line 5 loses a parenthesis.
  std::string broken = kWrapped;
  broken.replace(broken.find("(dot(N, L)"), 1, "");
  const std::vector<EquationProblem> problems = renderer.compileEquation(broken, lightingInputs(scene));
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems.front().line, 5) << describe(problems.front());
  EXPECT_EQ(compareImages(draw(renderer, scene), good, 0).maxDifference, 0)
      << "the last good equation was lost";
  // A lightTerms() that is not there is an error of the call in lighting.glsl, not of a line of
  // the equation (line 0), and it says what is missing.
  const std::vector<EquationProblem> missing =
      renderer.compileEquation("vec3 shade() { return vec3(1.0); }\n", lightingInputs(scene));
  ASSERT_FALSE(missing.empty());
  EXPECT_EQ(missing.front().line, 0) << missing.front().message;
  EXPECT_NE(missing.front().message.find("lightTerms"), std::string::npos) << missing.front().message;
}

TEST_F(Equation, ADeclaredParameterChangesTheImage) {
  Renderer renderer;
  Scene scene = defaultScene();
  scene.equation.source = kWrapped;
  ASSERT_TRUE(renderer.compileEquation(scene.equation.source, lightingInputs(scene)).empty());
  scene.equation.values["wrap"] = 0.0;
  const Image lambert = draw(renderer, scene);
  scene.equation.values["wrap"] = 1.0;
  const Image wrapped = draw(renderer, scene);
  // Wrapped light reaches past the terminator: much of the egg is brighter.
  EXPECT_GT(compareImages(lambert, wrapped, 8).shareOver, 0.05);
  // Without a stored value the declared initial value (0.5) is drawn.
  scene.equation.values.clear();
  const Image initial = draw(renderer, scene);
  scene.equation.values["wrap"] = 0.5;
  EXPECT_EQ(compareImages(initial, draw(renderer, scene), 0).maxDifference, 0);
}

TEST_F(Equation, AScenesEquationThatDoesNotCompileDrawsTheShippedOneInTheViewer) {
  Renderer viewer{ShaderLibrary(), ShaderFallback::Embedded};
  Scene scene = defaultScene();
  scene.equation.source = "LightTerms lightTerms(vec3 N) { oops }\n";
  const Image drawn = draw(viewer, scene);
  EXPECT_FALSE(viewer.takeFallbackLog().empty());
  EXPECT_EQ(compareImages(drawn, render(defaultScene(), 200, 150), 0).maxDifference, 0);
  // render (ShaderFallback::Fail) refuses instead of drawing another equation than asked.
  Renderer strict;
  EXPECT_THROW(draw(strict, scene), std::runtime_error);
}

}  // namespace
}  // namespace eggshade::testing
