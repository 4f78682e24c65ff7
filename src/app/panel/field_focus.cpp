// FieldFocus: a field focused from code a frame late, a click elsewhere in that frame winning.
#include "app/panel/field_focus.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // the active item and the mouse's hover: what the focus took, given back

namespace eggshade::panel {

void FieldFocus::beforeField() {
  // A press already under way (on a button, held across this frame) stays where it is.
  const bool pressing = ImGui::IsAnyItemActive() || ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  if (asked_ && !pressing) ImGui::SetKeyboardFocusHere();
  asked_ = false;
  // What is active before the field: an item drawn above it (a row of the file browser) that the
  // mouse pressed in this frame, or nothing.
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  before_ = {g.ActiveId, g.ActiveIdWindow, g.ActiveIdMouseButton};
}

void FieldFocus::afterField() const {
  // Made active in this frame by the focus asked for in the last one, while the mouse was pressed
  // elsewhere (a click on the field itself would be over it): the press goes back to the item it
  // was on, or on to the widget under it drawn after the field, which also needs the mouse's
  // hover that keyboard focus turns off.
  if (!ImGui::IsItemActivated() || !ImGui::IsMouseClicked(ImGuiMouseButton_Left) ||
      ImGui::IsMouseHoveringRect(ImGui::GetItemRectMin(), ImGui::GetItemRectMax()))
    return;
  ImGuiContext& g = *ImGui::GetCurrentContext();
  ImGui::SetActiveID(before_.id, before_.window);
  g.ActiveIdMouseButton = before_.mouseButton;
  g.NavDisableMouseHover = false;
}

}  // namespace eggshade::panel
