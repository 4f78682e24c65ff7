// The names every layer uses for terms, shadings and specular models, from their one table, and
// the rules' texts.
#include <gtest/gtest.h>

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
  EXPECT_EQ(shadingsAllowed(), "one of \"gouraud\", \"phong\", \"flat\"");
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

}  // namespace
}  // namespace eggshade
