// Which parts of the lighting equation are drawn (`--terms`, the panel's terms, key T): the bits,
// their names, and the order T cycles through them. Defined here once for every layer.
#pragma once

#include <optional>
#include <string_view>

namespace eggshade {

// Bits of a term mask: ambient includes the emission and the global ambient term, so the three
// bits add up to the whole equation.
enum TermBits : int { kAmbientTerm = 1, kDiffuseTerm = 2, kSpecularTerm = 4, kAllTerms = 7 };

struct TermChoice {
  const char* name;  // as on the command line, in probe JSON and in the panel
  int mask;
};
// The choices a user has, in the order the panel lists them and T cycles through them.
inline constexpr TermChoice kTermChoices[] = {
    {"all", kAllTerms}, {"ambient", kAmbientTerm}, {"diffuse", kDiffuseTerm}, {"specular", kSpecularTerm}};

// "all", "ambient", "diffuse", "specular", or "custom" for a mask that is none of those.
const char* termsName(int mask);
// The mask of a choice's name; empty when the name is not one of kTermChoices.
std::optional<int> parseTerms(std::string_view name);
// The choice after `mask` in kTermChoices (all → ambient → diffuse → specular → all); a custom
// mask goes to all.
int nextTerms(int mask);

}  // namespace eggshade
