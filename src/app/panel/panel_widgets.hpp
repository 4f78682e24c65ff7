// The panel's own widgets over the scene's doubles: sliders with a value box beside them, drags
// and colour edits. A drag stores the value rounded to what the widget shows; a typed value is
// committed with Enter (Esc or a click elsewhere leaves the value as it was), kept exactly as
// typed, and checked against the scene's rules, a refusal being said under the widget. Plus the
// small layout and text helpers every section uses.
#pragma once

#include <imgui.h>

#include <glm/vec3.hpp>
#include <map>
#include <string>

#include "app/state/layout_log.hpp"
#include "app/state/messages.hpp"
#include "core/scene.hpp"
#include "core/scene_rules.hpp"

namespace eggshade::panel {

inline const ImVec4 kNoticeColour(1.0f, 0.85f, 0.3f, 1.0f);
inline const ImVec4 kErrorColour(1.0f, 0.45f, 0.4f, 1.0f);
inline const ImVec4 kOkColour(0.5f, 0.9f, 0.5f, 1.0f);

// A slider over [lo, hi] for a value of the scene field `field`, with a box showing the value
// (`format`, e.g. "%.1f°") that a click (or Ctrl+click on the slider) turns into a text entry. A
// typed value may leave the slider's range; it is checked against `rule`. True when edited.
bool slider(const char* label, const std::string& field, double& value, double lo, double hi,
            const char* format, const NumberRule& rule, ImGuiSliderFlags flags = 0);
// The egg's subdivisions: a logarithmic slider that snaps to even values, a typed value checked
// against the scene's rule (an even integer kMinSubdivisions to kMaxSubdivisions).
bool subdivisionsSlider(const char* label, int& subdivisions);
// A drag over a value ≥ `lo` (the attenuation coefficients): double-click or Ctrl+click to type.
bool drag(const char* label, const std::string& field, double& value, double speed, double lo, double hi,
          const char* format, const NumberRule& rule);
// A colour of the scene: three drags (components may exceed 1) and a swatch that opens a picker.
bool colour(const char* label, const std::string& field, Colour& c);
bool shadingCombo(const char* label, Shading& shading);
// The interface's language (kLanguages), applied at once.
void languageCombo(Language& language);
// Shows `message` under the last widget as the refusal of a value edited there (drags that would
// break a rule together, such as three zero attenuation coefficients).
void refuse(const std::string& message);
// Drops the refusal shown under a widget (the scene it was about was replaced).
void forgetRefusals();

// A "(?)" after the last item with `text` as its tooltip (on the next line when it does not fit):
// help() translates it, helpText() shows text already in the interface's language.
void help(const char* text);
void helpText(const std::string& text);
// printf into a string: a translated format with the numbers of the code's constants put in
// (tr("N = %d to %d"), kMinSubdivisions, kMaxSubdivisions), so that no count is written twice.
std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));
// ImGui::SameLine() when an item `width` wide still fits on the current line; else a new line.
void sameLineIfFits(float width);
// The width of a button labelled `label`.
float buttonWidth(const char* label);
// "( 0.123, -0.456,  0.789)" with a fixed width, so that columns of vectors line up.
std::string vec(const glm::dvec3& v, const char* format = "%6.3f");
// A small square of colour `c` (clamped to 0-1) after the last item.
void swatch(const char* id, const glm::dvec3& c);

// panel_text.cpp: user text drawn as it is. A Selectable showing `text` whole, whatever it holds
// (`##`, `###`, `%`): its ID is the caller's (ImGui::PushID around it).
bool plainSelectable(const std::string& text, bool selected = false, ImGuiSelectableFlags flags = 0);
// `text` cut in the middle ("/home/...long.../scene.json") to fit in `width` points.
std::string middleCut(const std::string& text, float width);
// `text` on one line, cut in the middle to the available width, whole in a tooltip: a long path
// never wraps, so the widgets below it do not move when it changes.
void oneLineText(const std::string& text);

// Where the widgets of this frame put their value boxes, by scene field ("value:egg.subdivisions"):
// the panel passes its map of named widgets (the layout log's), nullptr for none.
void recordWidgetsIn(std::map<std::string, ScreenRect>* widgets);

// panel_dialogs.cpp: where the dialogs stand. The next window (a dialog) centred in the main
// viewport's work area under `cond` (ImGuiCond_Appearing: where it opens; Always: kept there).
void centreNextWindow(ImGuiCond cond);
// Where the current window is, in window coordinates: the layout log's box of a dialog.
ScreenRect currentWindowRect();

// How far the current window's content reached past its right edge in this frame, in points
// (0: nothing was cut): the layout log reports it, the window tests want 0.
float contentOverflow();

}  // namespace eggshade::panel
