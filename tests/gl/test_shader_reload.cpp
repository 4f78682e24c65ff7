// Shader reload from disk (--shaders DIR): a file that fails to compile keeps the last good
// programs and returns the compiler's log; fixing the file recovers.
#include <filesystem>
#include <fstream>

#include "gl/offscreen_target.hpp"
#include "support/gl_test.hpp"

namespace eggshade::testing {
namespace {

namespace fs = std::filesystem;

class ShaderReload : public GlTest {
 protected:
  Image draw(Renderer& r, const Scene& scene, int terms = kAllTerms) {
    OffscreenTarget target(160, 120, 1);
    FrameOptions options;
    options.comparison.terms = terms;
    const FramePlan plan = planFrame(scene, options, 160, 120);
    r.draw(plan, meshes(), target.target());
    return target.read();
  }
};

TEST_F(ShaderReload, BrokenFileKeepsTheLastGoodProgramAndFixingItRecovers) {
  const fs::path dir = fs::path(::testing::TempDir()) / "eggshade-shader-reload";
  fs::remove_all(dir);
  fs::copy(EGGSHADE_SHADER_DIR, dir);
  Renderer fromDisk{ShaderLibrary(dir.string())};
  const Scene scene = defaultScene();
  const Image good = draw(fromDisk, scene);
  EXPECT_EQ(compareImages(good, render(scene, 160, 120), 0).maxDifference, 0) << "disk and embedded differ";

  // Break the shared lighting file: every program fails, the old ones stay.
  const fs::path lighting = dir / "lighting.glsl";
  std::string original;
  {
    std::ifstream in(lighting);
    original.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(lighting, std::ios::app) << "\nthis does not compile;\n";
  const std::string log = fromDisk.reloadShaders();
  EXPECT_NE(log.find("GLSL compile error"), std::string::npos) << log;
  EXPECT_NE(log.find("lighting.glsl"), std::string::npos) << log;
  EXPECT_EQ(compareImages(draw(fromDisk, scene), good, 0).maxDifference, 0)
      << "the last good program was lost";

  // A real edit (the diffuse term doubled) takes effect on reload; restoring the file recovers.
  std::string brighter = original;
  const std::string term = "diffuseSum += att * terms.diffuse";
  ASSERT_NE(brighter.find(term), std::string::npos);
  brighter.replace(brighter.find(term), term.size(), "diffuseSum += 2.0 * att * terms.diffuse");
  std::ofstream(lighting, std::ios::trunc) << brighter;
  EXPECT_EQ(fromDisk.reloadShaders(), "");
  EXPECT_GT(compareImages(draw(fromDisk, scene), good, 16).shareOver, 0.01)
      << "the edited shader was not used";
  std::ofstream(lighting, std::ios::trunc) << original;
  EXPECT_EQ(fromDisk.reloadShaders(), "");
  EXPECT_EQ(compareImages(draw(fromDisk, scene), good, 0).maxDifference, 0);
  fs::remove_all(dir);
}

// Programs are built per LightingVariant when first needed. A file that compiles for the default
// combination but not for one needed later: the viewer's renderer draws that combination from
// the embedded sources and hands the log over once; the command line's renderer fails.
TEST_F(ShaderReload, AVariantThatFailsFromDiskFallsBackOnlyWhereAskedTo) {
  const fs::path dir = fs::path(::testing::TempDir()) / "eggshade-shader-variant";
  fs::remove_all(dir);
  fs::copy(EGGSHADE_SHADER_DIR, dir);
  std::string lighting;
  {
    std::ifstream in(dir / "lighting.glsl");
    lighting.assign(std::istreambuf_iterator<char>(in), {});
  }
  // Broken only when compiled for one light: the default scene (two lights) checks out.
  std::ofstream(dir / "lighting.glsl", std::ios::trunc)
      << lighting << "\n#if LIGHT_COUNT == 1\nbroken;\n#endif\n";
  Scene oneLight = defaultScene();
  oneLight.lights[1].enabled = false;

  Renderer viewerLike{ShaderLibrary(dir.string()), ShaderFallback::Embedded};
  draw(viewerLike, defaultScene());
  EXPECT_EQ(viewerLike.takeFallbackLog(), "");
  const Image fallback = draw(viewerLike, oneLight);
  const std::string log = viewerLike.takeFallbackLog();
  EXPECT_NE(log.find("lighting.glsl"), std::string::npos) << log;
  EXPECT_NE(log.find("1 light"), std::string::npos) << "the log names the combination: " << log;
  EXPECT_NE(log.find("embedded"), std::string::npos) << log;
  EXPECT_EQ(viewerLike.takeFallbackLog(), "") << "the log is handed over once";
  EXPECT_EQ(compareImages(fallback, render(oneLight, 160, 120), 0).maxDifference, 0)
      << "the fallback is not the embedded program";

  Renderer commandLike{ShaderLibrary(dir.string())};
  draw(commandLike, defaultScene());
  EXPECT_THROW(draw(commandLike, oneLight), std::runtime_error) << "render --shaders drew other shaders";
  fs::remove_all(dir);
}

// After a reload that failed, a combination drawn for the first time is compiled from the last
// sources that compiled, not from the broken file; a reload rebuilds what is on screen.
TEST_F(ShaderReload, NewCombinationsAfterAFailedReloadUseTheLastGoodSources) {
  const fs::path dir = fs::path(::testing::TempDir()) / "eggshade-shader-snapshot";
  fs::remove_all(dir);
  fs::copy(EGGSHADE_SHADER_DIR, dir);
  Renderer renderer{ShaderLibrary(dir.string()), ShaderFallback::Embedded};
  draw(renderer, defaultScene());
  std::ofstream(dir / "lighting.glsl", std::ios::app) << "\nthis does not compile;\n";
  EXPECT_NE(renderer.reloadShaders(), "");
  Scene oneLight = defaultScene();
  oneLight.lights[1].enabled = false;
  EXPECT_EQ(compareImages(draw(renderer, oneLight), render(oneLight, 160, 120), 0).maxDifference, 0);
  EXPECT_EQ(renderer.takeFallbackLog(), "") << "compiled from the broken file, not the last good one";
  fs::remove_all(dir);
}

TEST_F(ShaderReload, ProgramsAreBuiltPerVariantAndDrawWhatTheirSceneAsks) {
  // Switching the light count, the specular model, the terms and sRGB back and forth through one
  // renderer gives each combination's own image every time (a cache keyed wrongly would not).
  Renderer renderer;
  std::vector<Scene> scenes(5, defaultScene());
  scenes[1].lights[0].enabled = false;
  scenes[2].specularModel = SpecularModel::Phong;
  scenes[3].srgb = true;
  scenes[4].material.shininess = 0.0;
  std::vector<Image> first;
  for (const Scene& s : scenes) first.push_back(draw(renderer, s));
  for (std::size_t a = 0; a < scenes.size(); ++a)
    for (std::size_t b = a + 1; b < scenes.size(); ++b)
      EXPECT_GT(compareImages(first[a], first[b], 2).shareOver, 0.001)
          << a << " vs " << b << " look the same";
  for (std::size_t k = scenes.size(); k-- > 0;)
    EXPECT_EQ(compareImages(draw(renderer, scenes[k]), first[k], 0).maxDifference, 0) << k;
  EXPECT_GT(compareImages(draw(renderer, scenes[0], kSpecularTerm), first[0], 16).shareOver, 0.01)
      << "terms ignored";
}

}  // namespace
}  // namespace eggshade::testing
