// The names every layer uses for terms, shadings and specular models, from their one table, and
// the rules' texts.
#include <gtest/gtest.h>

#include "core/egg.hpp"
#include "core/scene.hpp"
#include "core/scene_rules.hpp"
#include "core/terms.hpp"

namespace eggshade {
namespace {

TEST(Terms, NamesParseBackAndTCyclesThroughAllFour) {
  for (const TermChoice& choice : kTermChoices) {
    EXPECT_STREQ(termsName(choice.mask), choice.name);
    EXPECT_EQ(parseTerms(choice.name), choice.mask);
  }
  EXPECT_STREQ(termsName(kAmbientTerm | kDiffuseTerm), "custom");
  EXPECT_FALSE(parseTerms("everything"));
  int mask = kAllTerms;
  const int expected[] = {kAmbientTerm, kDiffuseTerm, kSpecularTerm, kAllTerms};
  for (int next : expected) EXPECT_EQ(mask = nextTerms(mask), next);
  EXPECT_EQ(nextTerms(3), kAllTerms);
  EXPECT_EQ(kAmbientTerm | kDiffuseTerm | kSpecularTerm, kAllTerms);
}

TEST(Names, ShadingsAndSpecularModelsRoundTrip) {
  for (const ShadingName& n : kShadingNames) {
    Shading parsed = Shading::Phong;
    ASSERT_TRUE(parseShading(n.key, parsed));
    EXPECT_EQ(parsed, n.shading);
    EXPECT_STREQ(toString(n.shading), n.key);
    EXPECT_STREQ(displayName(n.shading), n.name);
  }
  for (const SpecularModelName& n : kSpecularModelNames) {
    SpecularModel parsed = SpecularModel::Blinn;
    ASSERT_TRUE(parseSpecularModel(n.key, parsed));
    EXPECT_EQ(parsed, n.model);
  }
  Shading s = Shading::Phong;
  EXPECT_FALSE(parseShading("Phong", s)) << "keys are lower case";
  EXPECT_EQ(shadingsAllowed(), "one of \"gouraud\", \"phong\", \"flat\", \"analytic\"");
  EXPECT_EQ(specularModelsAllowed(), "one of \"blinn\", \"phong\"");
}

TEST(SceneRules, BoundsAndTheirWords) {
  EXPECT_TRUE(rules::kShininess.allows(0));
  EXPECT_TRUE(rules::kShininess.allows(128));
  EXPECT_FALSE(rules::kShininess.allows(128.5));
  EXPECT_FALSE(rules::kLightDistance.allows(0)) << "> 0";
  EXPECT_TRUE(rules::kLightDistance.allows(1e-9));
  EXPECT_FALSE(rules::kAngle.allows(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(rules::kColourComponent.allows(std::nan("")));
  EXPECT_TRUE(isValidAttenuation({0, 0, 0.5}));
  EXPECT_FALSE(isValidAttenuation({0, 0, 0}));
  EXPECT_FALSE(isValidAttenuation({-1, 1, 0}));
  EXPECT_EQ(mustBe(rules::kFov.allowed, "200"), "must be a number of degrees 10-120 (got 200)");
}

// The rules' words are written by hand (they are constexpr text); each names the bounds its
// rule holds, so a bound changed in one place alone fails here.
TEST(SceneRules, TheWordsNameTheBoundsTheRulesHold) {
  const auto range = [](double min, double max) { return formatValue(min) + "-" + formatValue(max); };
  const auto says = [](const char* allowed, const std::string& words) {
    return std::string(allowed).find(words) != std::string::npos;
  };
  EXPECT_TRUE(says(rules::kShininess.allowed, range(rules::kShininess.min, rules::kShininess.max)));
  EXPECT_TRUE(
      says(rules::kCameraDistance.allowed, range(rules::kCameraDistance.min, rules::kCameraDistance.max)));
  EXPECT_TRUE(says(rules::kFov.allowed, range(rules::kFov.min, rules::kFov.max)));
  EXPECT_TRUE(says(rules::kLightElevation.allowed, formatValue(rules::kLightElevation.min) + " to " +
                                                       formatValue(rules::kLightElevation.max)));
  EXPECT_TRUE(says(rules::kCameraElevation.allowed, formatValue(rules::kCameraElevation.min) + " to " +
                                                        formatValue(rules::kCameraElevation.max)));
  EXPECT_TRUE(says(rules::kSubdivisionsAllowed, range(kMinSubdivisions, kMaxSubdivisions)));
  EXPECT_TRUE(says(rules::kLightsAllowed, "0 to " + std::to_string(kMaxLights) + " lights"));
  // 1e6 as its words write it, and each rule of the colours and distances bounded by it.
  EXPECT_EQ(rules::kColourMax, 1e6);
  for (const NumberRule& rule :
       {rules::kColourComponent, rules::kLightDistance, rules::kAttenuationCoefficient}) {
    EXPECT_EQ(rule.max, rules::kColourMax);
    EXPECT_TRUE(says(rule.allowed, "at most 1e6")) << rule.allowed;
  }
  EXPECT_TRUE(says(rules::kColourAllowed, "at most 1e6"));
  EXPECT_TRUE(says(rules::kAttenuationNotAllZero, "1e-12"));
  EXPECT_EQ(rules::kAttenuationLargestMin, 1e-12);
}

}  // namespace
}  // namespace eggshade
