// Typed values checked against the scene's rules, refused with the scene file's message.
#include "app/state/typed_values.hpp"

#include <cstdio>
#include <utility>

#include "app/state/messages.hpp"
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

namespace {

// What to type for each rule the panel's widgets check, in words a student uses.
const char* typeInstead(const NumberRule& rule) {
  if (&rule == &rules::kColourComponent) return "type a number from 0 to 1000000 (1 is full brightness)";
  if (&rule == &rules::kShininess) return "type a number from 0 to 128";
  if (&rule == &rules::kAngle) return "type an angle in degrees, such as 45 or -30";
  if (&rule == &rules::kLightElevation) return "type an angle from -90 to 90 degrees";
  if (&rule == &rules::kCameraElevation) return "type an angle from -89 to 89 degrees";
  if (&rule == &rules::kLightDistance) return "type a distance above 0 and at most 1000000";
  if (&rule == &rules::kCameraDistance) return "type a distance from 1 to 200";
  if (&rule == &rules::kFov) return "type an angle from 10 to 120 degrees";
  if (&rule == &rules::kAttenuationCoefficient) return "type a number from 0 to 1000000";
  return rule.allowed;
}

// `instead`: in the interface's language already.
std::string notTaken(const std::string& typed, const char* instead, const std::string& kept) {
  char text[320];
  std::snprintf(text, sizeof text, tr("%s is not taken: %s; %s stays"),
                typed.empty() ? "\"\"" : typed.c_str(), instead, kept.c_str());
  return text;
}

}  // namespace

std::string panelRefusal(const NumberRule& rule, const std::string& typed, const std::string& kept) {
  return notTaken(typed, tr(typeInstead(rule)), kept);
}

std::string panelSubdivisionsRefusal(const std::string& typed, int kept) {
  char instead[128];
  std::snprintf(instead, sizeof instead, tr("type an even whole number from %d to %d, such as 64"),
                kMinSubdivisions, kMaxSubdivisions);
  return notTaken(typed, instead, std::to_string(kept));
}

std::string panelAttenuationRefusal() {
  return tr(
      "constant, linear and quadratic cannot all be 0 (nor all below 0.000000000001): make one "
      "of them larger; the previous values stay");
}

}  // namespace eggshade
