// Values typed into the panel, checked by the scene's own rules (core/scene_rules.hpp).
#pragma once

#include <optional>
#include <string>

#include "core/scene.hpp"
#include "core/scene_rules.hpp"

namespace eggshade {

// A value typed into the panel is checked by the scene's own rules (core/scene_rules.hpp), as a
// scene file's is: one that breaks them is refused, `value` goes back to `previous`, and the
// message says which field, what is allowed, what was typed and what was kept.
std::optional<std::string> acceptEdit(const std::string& field, const NumberRule& rule, double& value,
                                      double previous);
std::optional<std::string> acceptColourEdit(const std::string& field, Colour& colour, const Colour& previous);
std::optional<std::string> acceptSubdivisionsEdit(int& subdivisions, int previous);
std::optional<std::string> acceptAttenuationEdit(const std::string& field, Attenuation& attenuation,
                                                 const Attenuation& previous);

// What the panel says under a widget that refused a typed value, in the interface's language
// (app/state/messages.hpp): what was not taken, what to type instead and what stays, without the file
// format's field names ("300 is not taken: type a number from 0 to 128; 20 stays").
std::string panelRefusal(const NumberRule& rule, const std::string& typed, const std::string& kept);
std::string panelSubdivisionsRefusal(const std::string& typed, int kept);
// Three attenuation coefficients that may not be (all zero, or all tiny).
std::string panelAttenuationRefusal();

}  // namespace eggshade
