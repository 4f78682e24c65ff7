// The rules' shared texts and checks.
#include "core/scene_rules.hpp"

#include <charconv>
#include <nlohmann/json.hpp>

namespace eggshade {

bool isValidAttenuation(const Attenuation& a) {
  const NumberRule& rule = rules::kAttenuationCoefficient;
  return rule.allows(a.constant) && rule.allows(a.linear) && rule.allows(a.quadratic) &&
         !(a.constant == 0 && a.linear == 0 && a.quadratic == 0);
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

// x + 0.0 turns −0 into +0 (IEEE: −0 + +0 = +0): a file never says "-0.0" (README "Scene files").
std::string formatNumber(double x) { return nlohmann::json(x + 0.0).dump(); }

std::string formatValue(double x) {
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof text, x + 0.0);  // no "-0"
  return error == std::errc() ? std::string(text, end) : formatNumber(x);
}

}  // namespace eggshade
