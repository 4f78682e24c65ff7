// Image test 1: eggshade's Gouraud program against Mesa's fixed-function pipeline (glLight,
// glMaterial, GL_LIGHT_MODEL_LOCAL_VIEWER) drawing the same mesh: a reference nobody here wrote.
//
// Tolerance, and why: both evaluate the same equation per vertex in single precision and
// interpolate the clamped colour with the same rasteriser, so inside the egg they may differ
// only by float rounding in pow/normalize (a step or two of 8 bits). Silhouette pixels are left
// out (2-pixel erosion of both coverages) because the two pipelines transform vertices with
// differently rounded matrices (one premultiplied, one not), which moves edge pixels.
// Allowed: mean difference <= 0.1 steps, at most 0.01% of pixels differing by more than 16 and
// none by more than 4. Measured on llvmpipe (Mesa 22.3): max 1, mean <= 0.0002, none over 16.
#include "support/gl_test.hpp"

namespace eggshade::testing {
namespace {

constexpr int kWidth = 640, kHeight = 400;
constexpr Tolerance kParity{0.1, 16, 0.0001};
constexpr int kParityMaxDifference = 4;

struct ParityCase {
  const char* name;
  Scene scene;
};

Scene gouraud(Scene s) {
  s.shading = Shading::Gouraud;
  return s;
}

std::vector<ParityCase> parityCases() {
  std::vector<ParityCase> cases;
  cases.push_back({"default_n64", gouraud(defaultScene())});

  Scene shiny = gouraud(defaultScene());
  shiny.subdivisions = 32;
  shiny.material.shininess = 80;
  shiny.lights = {defaultLight(0)};
  shiny.lights[0].diffuse = {0.9, 0.9, 0.8};
  shiny.lights[0].azimuth = 20;
  shiny.lights[0].elevation = 10;
  shiny.lights[0].distance = 12;
  cases.push_back({"shiny_single_light_n32", shiny});

  // Brass (McReynolds & Blythe's table) with emission, three lights one of which is off,
  // seen from the side and below.
  Scene brass = gouraud(defaultScene());
  brass.subdivisions = 16;
  brass.material = {{0.329412, 0.223529, 0.027451},
                    {0.780392, 0.568627, 0.113725},
                    {0.992157, 0.941176, 0.807843},
                    {0.05, 0.02, 0.0},
                    27.8974};
  brass.lights.push_back(defaultLight(2));
  brass.lights[2].diffuse = {0.2, 1.0, 0.3};
  brass.lights[2].azimuth = 160;
  brass.lights[2].elevation = -40;
  brass.lights[2].distance = 7;
  brass.lights[2].attenuation = {0.5, 0.1, 0.01};
  brass.lights[1].enabled = false;
  brass.camera = {120, -30, 20, 50};
  cases.push_back({"brass_three_lights_n16", brass});

  // Eight lights around the egg, strong quadratic attenuation, a bright global ambient.
  Scene eight = gouraud(defaultScene());
  eight.subdivisions = 48;
  eight.globalAmbient = {0.05, 0.1, 0.05};
  eight.lights.clear();
  for (int i = 0; i < kMaxLights; ++i) {
    Light l = defaultLight(i);
    l.diffuse = {0.3 + 0.1 * i, 0.8 - 0.1 * i, 0.5};
    l.specular = {0.5, 0.5, 0.5};
    l.azimuth = 45.0 * i;
    l.elevation = (i % 3 - 1) * 35.0;
    l.distance = 8 + i;
    l.attenuation = {1, 0, 0.02};
    eight.lights.push_back(l);
  }
  cases.push_back({"eight_lights_n48", eight});

  // Shininess 128, the fixed-function maximum, with coloured specular light. (Shininess 0 is
  // not compared here: Mesa's fixed-function path does not give x^0 = 1 there, so it is tested
  // against the C++ equation instead, in test_glsl_lighting.cpp.)
  Scene sharp = gouraud(defaultScene());
  sharp.material.shininess = 128;
  sharp.subdivisions = 128;
  sharp.lights[0].specular = {1, 0.5, 0};
  sharp.camera.elevation = 40;
  cases.push_back({"shininess_128_n128", sharp});
  return cases;
}

void PrintTo(const ParityCase& c, std::ostream* os) { *os << c.name; }

class FixedFunctionParity : public GlTest, public ::testing::WithParamInterface<ParityCase> {};

TEST_P(FixedFunctionParity, GouraudMatchesMesaFixedFunction) {
  const Scene& scene = GetParam().scene;
  const Image ours = render(scene, kWidth, kHeight);
  const Image reference = renderFixedFunction(scene, kWidth, kHeight);
  const Image mask =
      intersect(coverage(scene, kWidth, kHeight, 2), coverage(scene, kWidth, kHeight, 2, true));
  const ImageDifference d =
      expectSimilar(std::string("parity_") + GetParam().name, ours, reference, mask, kParity);
  EXPECT_GT(d.comparedPixels, 15000u) << "the egg should cover a good part of the image";
  EXPECT_LE(d.maxDifference, kParityMaxDifference)
      << writeFailureImages(std::string("parity_max_") + GetParam().name, ours, reference);
}

INSTANTIATE_TEST_SUITE_P(Scenes, FixedFunctionParity, ::testing::ValuesIn(parityCases()),
                         [](const auto& param) { return std::string(param.param.name); });

// The test can fail: a deliberately wrong attenuation (linear term doubled) must be caught.
TEST_F(FixedFunctionParity, DetectsAWrongAttenuation) {
  Scene scene = gouraud(defaultScene());
  Scene wrong = scene;
  for (Light& l : wrong.lights) l.attenuation.linear *= 2;
  const Image ours = render(wrong, kWidth, kHeight);
  const Image reference = renderFixedFunction(scene, kWidth, kHeight);
  const Image mask = coverage(scene, kWidth, kHeight, 2);
  const ImageDifference d = compareImages(ours, reference, kParity.threshold, &mask);
  EXPECT_GT(d.meanDifference, 5 * kParity.maxMean);
}

}  // namespace
}  // namespace eggshade::testing
