// The rules' shared texts and checks.
#include "core/scene_rules.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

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
std::string formatNumber(double x) { return nlohmann::json(x + 0.0).dump(); }

// From formatNumber rather than std::to_chars, which Emscripten's libc++ (the browser build's)
// lacks for floating point: the same digits in both builds.
std::string formatValue(double x) {
  std::string text = formatNumber(x);
  if (text.size() > 2 && text.compare(text.size() - 2, 2, ".0") == 0) text.resize(text.size() - 2);
  return text;
}

}  // namespace eggshade
