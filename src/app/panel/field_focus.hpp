// A text field given the keyboard from code (a dialog opening, a refused name to correct)
// without taking a click that the user aimed at a button beside it.
#pragma once

#include <imgui.h>

struct ImGuiWindow;  // imgui_internal.h

namespace eggshade::panel {

// Dear ImGui 1.86 makes an item active a frame after SetKeyboardFocusHere() asks for it, and an
// item made active so takes the mouse's next press from whatever it is over: a click on Cancel
// as a refused name's error appears, on a slow frame, would be lost. Here a press wins.
class FieldFocus {
 public:
  // The field gets the keyboard when it is next drawn (unless a press is under way then).
  void ask() { asked_ = true; }
  // Just before the field's widget.
  void beforeField();
  // Just after it (its item is the last one).
  void afterField() const;

 private:
  bool asked_ = false;
  struct Active {
    ImGuiID id = 0;
    ImGuiWindow* window = nullptr;
    int mouseButton = -1;
  } before_;  // the item active just before the field, as beforeField found it
};

}  // namespace eggshade::panel
