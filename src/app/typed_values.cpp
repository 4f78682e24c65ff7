// Typed values checked against the scene's rules, refused with the scene file's message.
#include "app/typed_values.hpp"

#include <utility>

#include "core/egg.hpp"

namespace eggshade {

namespace {

// "FIELD: must be ALLOWED (got TYPED); kept PREVIOUS".
std::string refused(const std::string& field, const std::string& allowed, const std::string& typed,
                    const std::string& kept) {
  return field + ": " + mustBe(allowed, typed) + "; kept " + kept;
}

std::string colourText(const Colour& c) {
  return "[" + formatValue(c.x) + ", " + formatValue(c.y) + ", " + formatValue(c.z) + "]";
}

}  // namespace

std::optional<std::string> acceptEdit(const std::string& field, const NumberRule& rule, double& value,
                                      double previous) {
  if (rule.allows(value)) return std::nullopt;
  const double typed = value;
  value = previous;
  return refused(field, rule.allowed, formatValue(typed), formatValue(previous));
}

std::optional<std::string> acceptColourEdit(const std::string& field, Colour& colour,
                                            const Colour& previous) {
  for (int k = 0; k < 3; ++k)
    if (!rules::kColourComponent.allows(colour[k])) {
      const Colour typed = colour;
      colour = previous;
      return refused(field, rules::kColourAllowed, colourText(typed), colourText(previous));
    }
  return std::nullopt;
}

std::optional<std::string> acceptSubdivisionsEdit(int& n, int previous) {
  if (isValidSubdivisions(n)) return std::nullopt;
  const int typed = n;
  n = previous;
  return refused("egg.subdivisions", rules::kSubdivisionsAllowed, std::to_string(typed),
                 std::to_string(previous));
}

std::optional<std::string> acceptAttenuationEdit(const std::string& field, Attenuation& a,
                                                 const Attenuation& previous) {
  const std::pair<const char*, double Attenuation::*> parts[] = {{"constant", &Attenuation::constant},
                                                                 {"linear", &Attenuation::linear},
                                                                 {"quadratic", &Attenuation::quadratic}};
  for (const auto& [name, member] : parts)
    if (auto message =
            acceptEdit(field + "." + name, rules::kAttenuationCoefficient, a.*member, previous.*member)) {
      a = previous;
      return message;
    }
  if (isValidAttenuation(a)) return std::nullopt;
  a = previous;
  return field + ": " + rules::kAttenuationNotAllZero + "; kept the previous coefficients";
}

}  // namespace eggshade
