// The panel's own widgets over the scene's doubles: sliders and colour edits that write back only
// on an edit (an untouched value is never rounded to float) and check what was typed against the
// scene's rules, plus the small text helpers every section uses.
#pragma once

#include <imgui.h>

#include <glm/vec3.hpp>
#include <string>

#include "app/viewer_state.hpp"

namespace eggshade::panel {

inline const ImVec4 kNoticeColour(1.0f, 0.85f, 0.3f, 1.0f);
inline const ImVec4 kErrorColour(1.0f, 0.45f, 0.4f, 1.0f);
inline const ImVec4 kOkColour(0.5f, 0.9f, 0.5f, 1.0f);

// A slider over [lo, hi] for a value of the scene field `field`; a value typed with Ctrl+click
// may leave the slider's range, and is then checked against `rule` (refused with a notice when
// it breaks it). True when the value was edited.
bool slider(const char* label, const std::string& field, double& value, double lo, double hi, const char* format,
            const NumberRule& rule, ViewerState& state, ImGuiSliderFlags flags = 0);
// A colour of the scene (components may exceed 1); a negative typed component is refused.
bool colour(const char* label, const std::string& field, Colour& c, ViewerState& state);
bool shadingCombo(const char* label, Shading& shading);
// A "(?)" after the last item with `text` as its tooltip.
void help(const char* text);
// "( 0.123, -0.456,  0.789)" with a fixed width, so that columns of vectors line up.
std::string vec(const glm::dvec3& v, const char* format = "%6.3f");
// A small square of colour `c` (clamped to 0-1) after the last item.
void swatch(const char* id, const glm::dvec3& c);

}  // namespace eggshade::panel
