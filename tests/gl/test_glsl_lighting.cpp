// The lighting equation is written twice, in shaders/lighting.glsl and src/core/lighting.cpp;
// this test feeds both the same LightingInputs, runs the GLSL one on the GPU at random points and
// compares it with the C++ one.
// No rasterisation is involved (one point per sample into a float target), so the only
// difference is float versus double arithmetic: allowed 2e-5 relative plus 1e-5 absolute.
#include <cfloat>
#include <cmath>
#include <glm/trigonometric.hpp>
#include <random>

#include "core/camera.hpp"
#include "core/egg.hpp"
#include "core/lighting.hpp"
#include "core/scene_rules.hpp"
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

// The ranges' edges (docs/robustness.md): colours at 1e6, the weakest and the strongest
// attenuation a scene accepts, lights 1e6 away, and a light on the surface itself (at the bottom
// pole, which is a sample). Every result is finite on both sides, and the two agree. The lights
// lie on the axes at distances floats hold exactly, so that both sides light from the same
// positions and the comparison sees only the arithmetic, as in the test above.
TEST_F(GlslLighting, TheRangesEdgesStayFiniteAndAgree) {
  GlslLightingEvaluator glsl;
  std::mt19937 rng(20261215);
  std::uniform_real_distribution<double> unit(0, 1);
  const double big = rules::kColourComponent.max, far = rules::kLightDistance.max,
               weak = rules::kAttenuationLargestMin, strong = rules::kAttenuationCoefficient.max;
  struct Place {
    double azimuth, elevation, distance;
    Attenuation attenuation;
  };
  const Place places[] = {{0, 0, far, {strong, strong, strong}},
                          {90, 0, far, {0, 0, weak}},
                          {180, 0, 8, {0, weak, 0}},
                          {-90, 0, 12, {0, 0, weak}},
                          {0, 90, far, {0, weak, 0}},
                          {0, -90, 5, {0, 0, weak}},  // at the pole
                          {90, 90, 6.5, {weak, 0, 0}},
                          {180, -90, 20, {0, 0, weak}}};
  for (int sceneIndex = 0; sceneIndex < 6; ++sceneIndex) {
    Scene s = defaultScene();
    s.specularModel = sceneIndex % 2 ? SpecularModel::Phong : SpecularModel::Blinn;
    s.material = {{big, 1, big}, {big, big, 0.5}, {1, big, big}, {big, 0, 0}, sceneIndex < 2 ? 0.0 : 128.0};
    s.globalAmbient = {big, 0, 1};
    s.lights.clear();
    for (int i = 0; i < 8; ++i) {
      Light l = defaultLight(i);
      l.ambient = {big, big, 0};
      l.diffuse = {big, 0.001, big};
      l.specular = {big, big, big};
      l.azimuth = places[i].azimuth;
      l.elevation = places[i].elevation;
      l.distance = places[i].distance;
      l.attenuation = places[i].attenuation;
      s.lights.push_back(l);
    }
    std::vector<SurfaceSample> samples = {{glm::vec3(eggPosition(0, 0)), glm::vec3(eggNormal(0, 0))}};
    for (int k = 0; k < 500; ++k) {
      const double u = unit(rng), v = unit(rng);
      samples.push_back({glm::vec3(eggPosition(u, v)), glm::vec3(eggNormal(u, v))});
    }
    const glm::dvec3 eye = sphericalPosition(360 * unit(rng), 178 * unit(rng) - 89, 5 + 100 * unit(rng));
    const LightingInputs inputs = lightingInputs(s);
    const std::vector<glm::vec3> gpu = glsl.evaluate(inputs, samples, eye);
    int failures = 0;
    for (std::size_t k = 0; k < samples.size() && failures < 5; ++k) {
      const LightingBreakdown b = evaluateLighting(inputs, samples[k].position, samples[k].normal, eye);
      for (int c = 0; c < 3; ++c) {
        const bool finite = std::isfinite(gpu[k][c]) && std::isfinite(b.total[c]);
        // The test above's float-versus-double allowance, plus what pow adds: base (N·H or R·V)
        // comes out of about eight float roundings (two normalisations, a sum, a dot product),
        // so up to 8 ulps, and pow(base, s) multiplies a relative error by s. Beside colours of
        // 1e6 the specular term is no longer small enough to hide it (up to 7e-5
        // relative at s = 128, seen; this allows 1.4e-4).
        const double relative = 2e-5 + 8 * s.material.shininess * FLT_EPSILON;
        const double tolerance = 1e-5 + relative * std::abs(b.total[c]);
        if (!finite || std::abs(gpu[k][c] - b.total[c]) > tolerance) {
          ADD_FAILURE() << "scene " << sceneIndex << " sample " << k << " channel " << c << ": GLSL "
                        << gpu[k][c] << " vs C++ " << b.total[c];
          ++failures;
        }
      }
    }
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
