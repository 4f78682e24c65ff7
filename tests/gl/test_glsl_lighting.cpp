// The lighting equation is written twice, in shaders/lighting.glsl and src/core/lighting.cpp;
// this test feeds both the same LightingInputs, runs the GLSL one on the GPU at random points and
// compares it with the C++ one.
// No rasterisation is involved (one point per sample into a float target), so the only
// difference is float versus double arithmetic: allowed 2e-5 relative plus 1e-5 absolute.
#include <random>

#include "core/camera.hpp"
#include "core/egg.hpp"
#include "core/lighting.hpp"
#include "support/gl_test.hpp"
#include "support/glsl_lighting.hpp"

namespace eggshade::testing {
namespace {

Scene randomScene(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1), angle(-180, 180), elevation(-90, 90);
  Scene s = defaultScene();
  s.specularModel = unit(rng) < 0.5 ? SpecularModel::Blinn : SpecularModel::Phong;
  s.material = {{unit(rng), unit(rng), unit(rng)},
                {unit(rng), unit(rng), unit(rng)},
                {unit(rng), unit(rng), unit(rng)},
                {0.1 * unit(rng), 0, 0.1 * unit(rng)},
                128 * unit(rng)};
  s.globalAmbient = {0.3 * unit(rng), 0.3 * unit(rng), 0.3 * unit(rng)};
  s.lights.clear();
  const int count = static_cast<int>(unit(rng) * 9);  // 0…8
  for (int i = 0; i < count; ++i) {
    Light l = defaultLight(i);
    l.enabled = unit(rng) < 0.85;
    l.diffuse = {unit(rng), unit(rng), unit(rng)};
    l.specular = {unit(rng), unit(rng), unit(rng)};
    l.ambient = {0.2 * unit(rng), 0.2 * unit(rng), 0.2 * unit(rng)};
    l.azimuth = angle(rng);
    l.elevation = elevation(rng);
    l.distance = 6 + 30 * unit(rng);
    l.attenuation = {unit(rng), 0.1 * unit(rng), 0.01 * unit(rng)};
    if (l.attenuation.constant < 0.05) l.attenuation.constant = 0.05;
    s.lights.push_back(l);
  }
  return s;
}

class GlslLighting : public GlTest {};

void compare(GlslLightingEvaluator& glsl, const Scene& scene, const std::vector<SurfaceSample>& samples,
             const glm::dvec3& eye, int termMask, const char* what) {
  const LightingInputs inputs = lightingInputs(scene, termMask);
  const std::vector<glm::vec3> gpu = glsl.evaluate(inputs, samples, eye);
  int failures = 0;
  for (std::size_t k = 0; k < samples.size() && failures < 5; ++k) {
    const LightingBreakdown b = evaluateLighting(inputs, samples[k].position, samples[k].normal, eye);
    // The C++ twin's total is the selected terms: summed here once more from its parts.
    Colour expected(0);
    for (const LightContribution& c : b.lights) {
      if (termMask & kAmbientTerm) expected += c.ambient;
      if (termMask & kDiffuseTerm) expected += c.diffuse;
      if (termMask & kSpecularTerm) expected += c.specular;
    }
    if (termMask & kAmbientTerm) expected += b.emission + b.globalAmbient;
    for (int c = 0; c < 3; ++c) {
      if (std::abs(b.total[c] - expected[c]) > 1e-12 * (1 + std::abs(expected[c]))) {
        ADD_FAILURE() << what << ": sample " << k << " channel " << c << ": C++ total " << b.total[c]
                      << " vs its terms " << expected[c];
        ++failures;
      }
      const double tolerance = 1e-5 + 2e-5 * std::abs(expected[c]);
      if (std::abs(gpu[k][c] - expected[c]) > tolerance) {
        ADD_FAILURE() << what << ": sample " << k << " channel " << c << ": GLSL " << gpu[k][c] << " vs C++ "
                      << expected[c];
        ++failures;
      }
    }
  }
}

TEST_F(GlslLighting, AgreesWithTheCppEquationOnRandomScenesAndPoints) {
  GlslLightingEvaluator glsl;
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int sceneIndex = 0; sceneIndex < 20; ++sceneIndex) {
    Scene scene = randomScene(rng);
    if (sceneIndex == 0) scene.material.shininess = 0;  // GL's x^0 = 1, which GLSL's pow leaves undefined
    const glm::dvec3 eye = sphericalPosition(360 * unit(rng), 178 * unit(rng) - 89, 5 + 100 * unit(rng));
    std::vector<SurfaceSample> samples;
    for (int k = 0; k < 1000; ++k) {
      const double u = unit(rng), v = unit(rng);
      // Float inputs for both sides, so the comparison sees only the arithmetic.
      const glm::vec3 p(eggPosition(u, v)), n(eggNormal(u, v));
      samples.push_back({p, n});
    }
    const std::string name = "scene " + std::to_string(sceneIndex);
    compare(glsl, scene, samples, eye, kAllTerms, name.c_str());
    compare(glsl, scene, samples, eye, kAmbientTerm, (name + " ambient").c_str());
    compare(glsl, scene, samples, eye, kDiffuseTerm, (name + " diffuse").c_str());
    compare(glsl, scene, samples, eye, kSpecularTerm, (name + " specular").c_str());
  }
}

// The check can fail: a scene the GPU did not get (a changed shininess) must be caught.
TEST_F(GlslLighting, DetectsADifferentShininess) {
  GlslLightingEvaluator glsl;
  Scene scene = defaultScene();
  const std::vector<SurfaceSample> samples = {
      {glm::vec3(eggPosition(0.7, 0.45)), glm::vec3(eggNormal(0.7, 0.45))}};
  const glm::dvec3 eye(0, 2, 25);
  const glm::vec3 gpu = glsl.evaluate(lightingInputs(scene), samples, eye)[0];
  scene.material.shininess = 21;
  const LightingBreakdown b =
      evaluateLighting(lightingInputs(scene), samples[0].position, samples[0].normal, eye);
  EXPECT_GT(std::abs(gpu.x - b.total.x) + std::abs(gpu.z - b.total.z), 1e-4);
}

}  // namespace
}  // namespace eggshade::testing
