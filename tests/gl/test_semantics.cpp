// Image test 3: what each control means, checked on rendered pixels. Pixel expectations come
// from ray casting the analytic egg and the C++ equation; at N = 256 the mesh is within a step
// of the analytic surface, so the allowed difference is 2 steps of 8 bits.
#include <cstring>
#include <optional>

#include "core/camera.hpp"
#include "core/lighting.hpp"
#include "core/raycast.hpp"
#include "support/gl_test.hpp"

namespace eggshade::testing {
namespace {

constexpr int kWidth = 400, kHeight = 300;
constexpr int kPixelTolerance = 2;

std::optional<glm::ivec3> expectedPixel(const Scene& scene, int x, int y) {
  const ViewProjection vp = viewProjection(scene.camera, kWidth, kHeight);
  const auto hit = intersectEgg(pixelRay(vp, kWidth, kHeight, x, y));
  if (!hit) return std::nullopt;
  const LightingInputs inputs = lightingInputs(scene);
  const Colour c = outputColour(inputs, evaluateLighting(inputs, hit->position, hit->normal, vp.eye).total);
  return glm::ivec3(glm::round(c * 255.0));
}

glm::ivec3 pixelAt(const Image& image, int x, int y) {
  return {channel(image, x, y, 0), channel(image, x, y, 1), channel(image, x, y, 2)};
}

::testing::AssertionResult near(const glm::ivec3& actual, const glm::ivec3& expected, int tolerance) {
  const glm::ivec3 d = glm::abs(actual - expected);
  if (d.x <= tolerance && d.y <= tolerance && d.z <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "pixel (" << actual.x << "," << actual.y << "," << actual.z << ") expected (" << expected.x << ","
         << expected.y << "," << expected.z << ") within " << tolerance;
}

Scene phongScene() {
  Scene s = defaultScene();
  s.subdivisions = 256;
  return s;
}

class Semantics : public GlTest {};

TEST_F(Semantics, RenderedPixelsMatchTheCppEquationOnTheAnalyticSurface) {
  for (SpecularModel model : {SpecularModel::Blinn, SpecularModel::Phong})
    for (bool srgb : {false, true}) {
      Scene scene = phongScene();
      scene.specularModel = model;
      scene.srgb = srgb;
      const Image image = render(scene, kWidth, kHeight);
      int checked = 0;
      for (int y = 5; y < kHeight; y += 9)
        for (int x = 5; x < kWidth; x += 9) {
          const auto expected = expectedPixel(scene, x, y);
          // Skip the outline, where a pixel centre may fall on one surface and not the other.
          if (!expected || !expectedPixel(scene, x - 2, y) || !expectedPixel(scene, x + 2, y) ||
              !expectedPixel(scene, x, y - 2) || !expectedPixel(scene, x, y + 2))
            continue;
          EXPECT_TRUE(near(pixelAt(image, x, y), *expected, kPixelTolerance))
              << "at (" << x << "," << y << ") " << toString(model) << (srgb ? " srgb" : "");
          ++checked;
        }
      EXPECT_GT(checked, 100);
    }
}

TEST_F(Semantics, LightsOffLeavesOnlyEmissionAndGlobalAmbient) {
  Scene scene = phongScene();
  for (Light& l : scene.lights) l.enabled = false;
  scene.material.emission = {0.05, 0.0, 0.1};
  scene.globalAmbient = {0.2, 0.3, 0.4};
  scene.material.ambient = {1, 0.5, 0.25};
  const glm::ivec3 expected = glm::ivec3(
      glm::round(255.0 * (scene.material.emission + scene.globalAmbient * scene.material.ambient)));
  const Image image = render(scene, kWidth, kHeight);
  const Image mask = coverage(scene, kWidth, kHeight, 1);
  std::size_t inside = 0, wrong = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (mask.pixel(x, y)[0]) {
        ++inside;
        wrong += !near(pixelAt(image, x, y), expected, 1);
      }
  EXPECT_GT(inside, 5000u);
  EXPECT_EQ(wrong, 0u) << "every egg pixel should be the flat ambient colour";
  // With the lights on again the same pixels are not flat: the test can tell.
  const Image lit = render(phongScene(), kWidth, kHeight);
  EXPECT_FALSE(near(pixelAt(lit, kWidth / 2, kHeight / 2), expected, 1));
}

TEST_F(Semantics, AttenuationFollowsOneOverConstantLinearQuadratic) {
  // One white light straight in front (azimuth 0, elevation 0); the centre pixel looks at the
  // egg's front, lit head-on. As the light moves away the brightness must follow att(d).
  Scene scene = phongScene();
  scene.camera.elevation = 0;
  scene.globalAmbient = {0, 0, 0};
  scene.material.specular = {0, 0, 0};
  scene.lights = {defaultLight(0)};
  Light& light = scene.lights[0];
  light.diffuse = {1, 1, 1};
  light.ambient = {0, 0, 0};
  light.azimuth = 0;
  light.elevation = 0;
  light.attenuation = {1.0, 0.05, 0.002};  // att < 1 at every distance: never saturated
  const int x = kWidth / 2, y = kHeight / 2;
  int previous = 256;
  for (double d : {6.0, 8.0, 12.0, 18.0, 25.0, 40.0, 60.0}) {
    light.distance = d;
    const Image image = render(scene, kWidth, kHeight);
    const glm::ivec3 actual = pixelAt(image, x, y);
    const auto expected = expectedPixel(scene, x, y);
    ASSERT_TRUE(expected.has_value());
    EXPECT_TRUE(near(actual, *expected, kPixelTolerance)) << "light distance " << d;
    // Independently of the C++ equation: N·L is 1 here, so the value is att(d − front) · 255.
    const auto hit =
        intersectEgg(pixelRay(viewProjection(scene.camera, kWidth, kHeight), kWidth, kHeight, x, y));
    const double att = light.attenuation.factor(d - hit->position.z);
    EXPECT_NEAR(actual.x, std::min(1.0, att) * 255, kPixelTolerance + 1) << "light distance " << d;
    EXPECT_LT(actual.x, previous) << "brightness must fall as the light moves away";
    previous = actual.x;
  }
}

TEST_F(Semantics, EachLightsColourReachesOnlyItsSide) {
  Scene scene = phongScene();
  scene.camera.elevation = 0;
  scene.material.specular = {0, 0, 0};
  for (Light& l : scene.lights) l.ambient = {0, 0, 0};
  scene.lights[0].azimuth = -90;  // red from the left (−x)
  scene.lights[1].azimuth = 90;   // blue from the right
  scene.lights[0].elevation = scene.lights[1].elevation = 0;
  const Image image = render(scene, kWidth, kHeight);
  const int ambient = static_cast<int>(std::round(0.2 * 255));
  // Scan the middle row: left of centre, red rises above ambient and blue stays ambient.
  int leftRed = 0, rightBlue = 0;
  for (int x = 0; x < kWidth; ++x) {
    const glm::ivec3 p = pixelAt(image, x, kHeight / 2);
    if (!expectedPixel(scene, x, kHeight / 2)) continue;
    if (x < kWidth / 2 - 10) {
      EXPECT_LE(p.z, ambient + 1) << "blue light reached the left side at x=" << x;
      leftRed = std::max(leftRed, p.x);
    } else if (x > kWidth / 2 + 10) {
      EXPECT_LE(p.x, ambient + 1) << "red light reached the right side at x=" << x;
      rightBlue = std::max(rightBlue, p.z);
    }
  }
  EXPECT_GT(leftRed, 150);
  EXPECT_GT(rightBlue, 150);
}

TEST_F(Semantics, BlinnAndPhongSpecularDiffer) {
  Scene scene = phongScene();
  scene.specularModel = SpecularModel::Blinn;
  const Image blinn = render(scene, kWidth, kHeight);
  scene.specularModel = SpecularModel::Phong;
  const Image phong = render(scene, kWidth, kHeight);
  const Image mask = coverage(scene, kWidth, kHeight, 1);
  const ImageDifference d = compareImages(blinn, phong, 16, &mask);
  std::printf("[blinn vs phong] max %d, mean %.3f, over 16: %.2f%%\n", d.maxDifference, d.meanDifference,
              100 * d.shareOver);
  // For the same shininess the reflection-vector highlight is tighter (R·V falls twice as fast
  // as N·H near the peak), so many highlight pixels differ strongly.
  EXPECT_GT(d.maxDifference, 60);
  EXPECT_GT(d.shareOver, 0.02);
}

TEST_F(Semantics, CameraAzimuth180ShowsTheBack) {
  Scene scene = phongScene();
  scene.camera.azimuth = 180;
  scene.camera.elevation = 0;
  const Image image = render(scene, kWidth, kHeight);
  // Seen from −z, world −x (the red light's side) is on the right of the image: the grazing
  // light near the outline is red on the right and blue on the left, mirrored from the front.
  int rightRed = -255, leftBlue = -255;
  for (int x = 0; x < kWidth; ++x) {
    if (!expectedPixel(scene, x, kHeight / 2)) continue;
    const glm::ivec3 p = pixelAt(image, x, kHeight / 2);
    if (x > kWidth / 2)
      rightRed = std::max(rightRed, p.x - p.z);
    else
      leftBlue = std::max(leftBlue, p.z - p.x);
  }
  EXPECT_GT(rightRed, 15);
  EXPECT_GT(leftBlue, 15);
  // The middle of the back faces away from both lights (they are at z > 0): only the ambient
  // terms remain there, far darker than the front's middle.
  const auto expected = expectedPixel(scene, kWidth / 2, kHeight / 2);
  ASSERT_TRUE(expected.has_value());
  const glm::ivec3 back = pixelAt(image, kWidth / 2, kHeight / 2);
  EXPECT_TRUE(near(back, *expected, kPixelTolerance));
  scene.camera.azimuth = 0;
  const glm::ivec3 front = pixelAt(render(scene, kWidth, kHeight), kWidth / 2, kHeight / 2);
  EXPECT_GT(front.x + front.z, back.x + back.z + 120);  // measured: 335 against 160
}

TEST_F(Semantics, BackgroundColourIsHonoured) {
  Scene scene = phongScene();
  scene.background = {0.25, 0.5, 0.75};
  const Image image = render(scene, kWidth, kHeight);
  for (const auto& [x, y] :
       {std::pair{0, 0}, {kWidth - 1, 0}, {0, kHeight - 1}, {kWidth - 1, kHeight - 1}, {10, kHeight / 2}})
    EXPECT_TRUE(near(pixelAt(image, x, y), {64, 128, 191}, 1)) << "at " << x << "," << y;
  EXPECT_EQ(channel(image, 0, 0, 3), 255);
}

TEST_F(Semantics, FlatShadingIsFacetedAndPhongIsSmooth) {
  Scene scene = phongScene();
  scene.subdivisions = 8;
  scene.shading = Shading::Flat;
  const Image flat = render(scene, kWidth, kHeight);
  scene.shading = Shading::Phong;
  const Image smooth = render(scene, kWidth, kHeight);
  // Count horizontal neighbours inside the egg that are equal: facets make long flat runs.
  const Image mask = coverage(scene, kWidth, kHeight, 2);
  auto equalNeighbours = [&](const Image& image) {
    std::size_t equal = 0, total = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x + 1 < kWidth; ++x)
        if (mask.pixel(x, y)[0] && mask.pixel(x + 1, y)[0]) {
          ++total;
          equal += std::memcmp(image.pixel(x, y), image.pixel(x + 1, y), 3) == 0;
        }
    return double(equal) / total;
  };
  const double flatShare = equalNeighbours(flat), smoothShare = equalNeighbours(smooth);
  std::printf("[flat vs phong] equal neighbours: flat %.2f, phong %.2f\n", flatShare, smoothShare);
  EXPECT_GT(flatShare, smoothShare + 0.1);
}

}  // namespace
}  // namespace eggshade::testing
