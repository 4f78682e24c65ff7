// The viewer's mouse and keyboard controls as one table: the command line's --help, the panel's
// Controls section and the README's table all show this list.
#pragma once

#include <string>

namespace eggshade {

struct Control {
  const char* input;   // "left drag", "G / P / F"
  const char* action;  // "orbit the camera"
};

inline constexpr Control kControls[] = {
    {"left drag", "orbit the camera (on a light's marker: move that light)"},
    {"scroll", "zoom"},
    {"right drag", "move the selected light"},
    {"ctrl+scroll", "the selected light's distance"},
    {"1-8", "select a light"},
    {"shift+1-8", "solo a light (again: all lights)"},
    {"G / P / F", "Gouraud / Phong / Flat (comparing: the side under the pointer)"},
    {"T", "terms: all/ambient/diffuse/specular"},
    {"ctrl+click", "probe the lighting at a point"},
    {"V", "normals as colours (N*0.5+0.5)"},
    {"C", "side by side: two eggs, two shadings"},
    {"D", "difference: |left - right| as a heat map"},
    {"W", "wireframe overlay"},
    {"N", "normals"},
    {"L", "light markers"},
    {"R / shift+R", "reset the camera / the lights"},
    {"F12", "screenshot (PNG in the working directory)"},
    {"O", "open a scene: focus the path field"},
    {"H", "hide the panel (open it when folded)"},
    {"ctrl+z", "undo (ctrl+shift+z, ctrl+y: redo)"},
    {"ctrl+s", "save (ctrl+shift+s: save as)"},
    {"ctrl+o", "open a scene file (file browser)"},
    {"ctrl+= / ctrl+-", "UI scale (ctrl+0: 100 %)"},
    {"drop a file", "open that scene file"},
    {"Esc", "close the innermost popup, menu, edit or toast"},
    {"ctrl+q", "quit (asks first about unsaved changes)"},
};

// The table as text: "  INPUT  ACTION" lines, `columns` entries side by side (2 for --help).
std::string controlsText(int columns);

}  // namespace eggshade
