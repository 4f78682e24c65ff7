// The panel's widgets as the last frame laid them out, for scripts and the browser tests (which
// find a button or a radio button by its label and click it with real mouse events, as the
// desktop's window tests ask EGGSHADE_LAYOUT_LOG where the panel is). Dear ImGui's test-engine
// hooks collect them: the browser build's ImGui is compiled with IMGUI_ENABLE_TEST_ENGINE.
#pragma once

#include <nlohmann/json.hpp>

namespace eggshade {

// Starts collecting (the current ImGui context's).
void collectImGuiItems();
// [{"label":…,"window":…,"x":…,"y":…,"width":…,"height":…,"visible":…,"checked":…,"open":…},…]
// in window coordinates, for the labelled widgets of the last frame: buttons, radio buttons,
// check boxes, headers, selectables. ImGui reports a widget scrolled out of its window only when
// it is a header. `visible`: its full height and its left end inside its window; `checked` for
// check boxes and selectables (ImGui 1.86 gives radio buttons no state), `open` for headers.
nlohmann::ordered_json imGuiItemsJson();  // the app writes it (core/json_text.hpp)

}  // namespace eggshade
