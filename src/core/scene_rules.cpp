// The rules' shared texts and checks.
#include "core/scene_rules.hpp"

#include <algorithm>
#include <array>
#include <cmath>
// nlohmann's number formatter alone, not the JSON library: std::to_chars for a double, which
// would do, is missing from Emscripten 3.1.6's libc++ (the page's build), and this is the text
// the scene files have always had (Grisu2's digits, ".0" on whole numbers, printf's exponents).
#include <nlohmann/detail/conversions/to_chars.hpp>

namespace eggshade {

bool isValidAttenuation(const Attenuation& a) {
  const NumberRule& rule = rules::kAttenuationCoefficient;
  return rule.allows(a.constant) && rule.allows(a.linear) && rule.allows(a.quadratic) &&
         std::max({a.constant, a.linear, a.quadratic}) >= rules::kAttenuationLargestMin;
}

namespace {
template <typename Names>
std::string oneOf(const Names& names) {
  std::string text = "one of ";
  for (const auto& n : names) text += (text.size() > 7 ? ", \"" : "\"") + std::string(n.key) + "\"";
  return text;
}
}  // namespace

std::string shadingsAllowed() { return oneOf(kShadingNames); }
std::string specularModelsAllowed() { return oneOf(kSpecularModelNames); }

std::string mustBe(const std::string& allowed, const std::string& got) {
  return "must be " + allowed + " (got " + got + ")";
}

// x + 0.0 turns −0 into +0 (IEEE: −0 + +0 = +0): a file never says "-0.0" (docs/scene-files.md).
// Infinities and NaN, which no rule allows, read "null", as a JSON writer would put them.
std::string formatNumber(double x) {
  if (!std::isfinite(x)) return "null";
  std::array<char, 64> text{};
  char* const begin = text.data();
  return std::string(begin, nlohmann::detail::to_chars(begin, begin + text.size(), x + 0.0));
}

// From formatNumber, so that both builds write the same digits.
std::string formatValue(double x) {
  std::string text = formatNumber(x);
  if (text.size() > 2 && text.compare(text.size() - 2, 2, ".0") == 0) text.resize(text.size() - 2);
  return text;
}

}  // namespace eggshade
