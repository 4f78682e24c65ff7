// One GL environment per test program: created on first use, destroyed (GL objects first, then
// the contexts) when the program's tests end.
#include "gl_test.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>

#include "gl/loader.hpp"
#include "gl/offscreen_target.hpp"

namespace eggshade::testing {
namespace {

struct Environment : ::testing::Environment {
  std::unique_ptr<HeadlessContext> context;
  std::optional<GlDebugMessenger> messenger;
  std::optional<Renderer> renderer;
  EggMeshCache meshes;
  std::unique_ptr<FixedFunctionOracle> oracle;

  void SetUp() override {
    context = std::make_unique<HeadlessContext>(HeadlessOptions{true, false});
    ASSERT_NE(loadGlFunctions(&HeadlessContext::getProcAddress), 0) << "no GL 3.3 core";
    ASSERT_TRUE(isDebugContext()) << "the tests need a KHR_debug context";
    messenger.emplace(false);
    ASSERT_TRUE(messenger->available());
    renderer.emplace();
    std::printf("GL renderer: %s (%s, %s)\n", glRendererString().c_str(), glVersionString().c_str(),
                toString(context->platform()));
  }
  void TearDown() override {
    context->makeCurrent();
    renderer.reset();
    messenger.reset();
    oracle.reset();  // its own context
    context.reset();
  }
};

Environment* environment = static_cast<Environment*>(::testing::AddGlobalTestEnvironment(new Environment));

std::string failureDirectory() {
  const char* dir = std::getenv("EGGSHADE_TEST_FAILURES");
  std::string path = dir ? dir : (std::filesystem::current_path() / "test-failures").string();
  std::filesystem::create_directories(path);
  return path;
}

}  // namespace

void GlTest::SetUp() {
  ASSERT_TRUE(environment->context) << "no GL context";
  environment->context->makeCurrent();
  environment->messenger->takeErrors();
}

void GlTest::TearDown() {
  environment->context->makeCurrent();
  environment->messenger->checkErrors("end of test");
  for (const std::string& e : environment->messenger->takeErrors()) ADD_FAILURE() << "GL error: " << e;
}

Renderer& GlTest::renderer() { return *environment->renderer; }

EggMeshCache& GlTest::meshes() { return environment->meshes; }

Image GlTest::render(const Scene& scene, int width, int height, int termMask) {
  FrameOptions options;
  options.comparison.terms = termMask;
  return render(planFrame(scene, options, width, height));
}

Image GlTest::render(const FramePlan& plan) {
  environment->context->makeCurrent();
  OffscreenTarget target(plan.width, plan.height, 1);
  environment->renderer->draw(plan, environment->meshes, target.target());
  Image image = target.read();
  environment->messenger->checkErrors("render");
  return image;
}

Image GlTest::renderFixedFunction(const Scene& scene, int width, int height) {
  if (!environment->oracle) environment->oracle = std::make_unique<FixedFunctionOracle>();
  const EggMesh mesh = buildEggMesh(scene.subdivisions);
  Image image = environment->oracle->render(scene, mesh, width, height, scene.background);
  environment->context->makeCurrent();
  return image;
}

Image GlTest::coverage(const Scene& scene, int width, int height, int margin, bool fixedFunction) {
  Scene black = scene, white = scene;
  black.background = {0, 0, 0};
  white.background = {1, 1, 1};
  const Image a = fixedFunction ? renderFixedFunction(black, width, height) : render(black, width, height);
  const Image b = fixedFunction ? renderFixedFunction(white, width, height) : render(white, width, height);
  Image mask(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const bool covered = std::memcmp(a.pixel(x, y), b.pixel(x, y), 3) == 0;
      mask.pixel(x, y)[0] = covered ? 255 : 0;
      mask.pixel(x, y)[3] = 255;
    }
  // Erode: a pixel stays only when every pixel within `margin` (Chebyshev) is covered.
  Image eroded = mask;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      bool keep = mask.pixel(x, y)[0] != 0;
      for (int dy = -margin; dy <= margin && keep; ++dy)
        for (int dx = -margin; dx <= margin && keep; ++dx) {
          const int xx = x + dx, yy = y + dy;
          keep = xx >= 0 && yy >= 0 && xx < width && yy < height && mask.pixel(xx, yy)[0] != 0;
        }
      eroded.pixel(x, y)[0] = keep ? 255 : 0;
    }
  return eroded;
}

Image intersect(const Image& a, const Image& b) {
  Image out = a;
  for (std::size_t k = 0; k < out.rgba.size(); k += 4) out.rgba[k] = (a.rgba[k] && b.rgba[k]) ? 255 : 0;
  return out;
}

std::string writeFailureImages(const std::string& name, const Image& actual, const Image& expected) {
  const std::string base = failureDirectory() + "/" + name;
  writePng(base + "-actual.png", actual);
  writePng(base + "-expected.png", expected);
  writePng(base + "-diff.png", differenceImage(actual, expected, 8));
  return "images: " + base + "-actual.png, " + base + "-expected.png, " + base + "-diff.png (diff x8)";
}

ImageDifference expectSimilar(const std::string& name, const Image& actual, const Image& expected,
                              const Image& mask, const Tolerance& t) {
  const ImageDifference d = compareImages(actual, expected, t.threshold, &mask);
  std::printf(
      "[%s] compared %zu pixels: max %d, mean %.4f, share over %d: %.5f%% (allowed: mean <= %.3f, "
      "share <= %.3f%%)\n",
      name.c_str(), d.comparedPixels, d.maxDifference, d.meanDifference, t.threshold, 100 * d.shareOver,
      t.maxMean, 100 * t.maxShareOver);
  const bool ok = d.comparedPixels > 0 && d.meanDifference <= t.maxMean && d.shareOver <= t.maxShareOver;
  if (!ok)
    ADD_FAILURE() << name << ": images differ beyond the tolerance; "
                  << writeFailureImages(name, actual, expected);
  return d;
}

}  // namespace eggshade::testing
