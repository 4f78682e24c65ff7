// ImGuiPointer: the pointer shown to Dear ImGui at the frame's button events.
#include "platform/imgui_pointer.hpp"

#include <utility>
#include <variant>

namespace eggshade {

std::optional<ImVec2> ImGuiPointer::next(const std::vector<InputEvent>& events) {
  // A release carried over from the last frame comes first: ImGui sees it now.
  std::optional<ImVec2> shown = std::exchange(release_, std::nullopt);
  bool pressed = false;
  for (const InputEvent& e : events) {
    const auto* button = std::get_if<MouseButtonEvent>(&e);
    if (!button) continue;
    const ImVec2 at(static_cast<float>(button->x), static_cast<float>(button->y));
    if (!shown) shown = at;
    if (button->pressed)
      pressed = true;
    else if (pressed && !release_)
      release_ = at;  // ImGui holds the press for this frame and sees its release in the next
  }
  return shown;
}

}  // namespace eggshade
