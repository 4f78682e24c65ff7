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
  Image draw(Renderer& r, const Scene& scene) {
    OffscreenTarget target(160, 120, 1);
    r.render(scene, target.target());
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
  const std::string term = "diffuseSum += att * max(nDotL, 0.0)";
  ASSERT_NE(brighter.find(term), std::string::npos);
  brighter.replace(brighter.find(term), term.size(), "diffuseSum += 2.0 * att * max(nDotL, 0.0)");
  std::ofstream(lighting, std::ios::trunc) << brighter;
  EXPECT_EQ(fromDisk.reloadShaders(), "");
  EXPECT_GT(compareImages(draw(fromDisk, scene), good, 16).shareOver, 0.01)
      << "the edited shader was not used";
  std::ofstream(lighting, std::ios::trunc) << original;
  EXPECT_EQ(fromDisk.reloadShaders(), "");
  EXPECT_EQ(compareImages(draw(fromDisk, scene), good, 0).maxDifference, 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace eggshade::testing
