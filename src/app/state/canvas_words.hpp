// What the viewer writes on the canvas itself, so that every view says what it shows without the
// panel (docs/viewer.md): each egg's label, the view's note (terms, solo, normals), the
// lesson's title and the hint that brings a hidden panel back. In the interface's language
// (app/state/messages.hpp).
#pragma once

#include <string>

#include "core/frame_plan.hpp"

namespace eggshade {

struct ViewOptions;

// "Phong", "Reference (Phong, N = 1024)"; with `withSpecular` the look's specular model too
// ("Phong, Blinn specular"), for a comparison whose sides differ in it.
std::string lookLabel(const EggLook& look, bool withSpecular);
// A region's label: its look's, or for the difference view "left - right".
std::string regionLabel(const ViewRegion& region, bool withSpecular);
// Whether the plan's eggs differ in their specular model (their labels then name it).
bool specularModelsDiffer(const FramePlan& plan);
// What the view leaves out or shows instead of the lit egg: "specular only", "light 2 alone",
// "normals as colours", joined with ", "; empty when the egg is drawn whole.
std::string viewNote(const ViewOptions& view);
// "Lesson 6: Blinn and Phong specular, and shininess" (`index` 0-based).
std::string lessonCaption(int index);
// With the panel hidden: how to bring it back.
std::string hiddenPanelHint();

}  // namespace eggshade
