// Where Dear ImGui is shown the mouse pointer in a frame: where the mouse's buttons went down
// and up, not where the pointer has gone since, when one frame gathers several events.
#pragma once

#include <imgui.h>

#include <optional>
#include <vector>

#include "platform/input_events.hpp"

namespace eggshade {

// Dear ImGui 1.86 reads the pointer and the buttons once a frame, as they are when it starts. A
// slow frame that gathered a click's release and the move after it would show the release far
// from the press, which is then no click (the file browser's row clicked, then the pointer on to
// Save: the row was never selected). So ImGui is shown the pointer at the frame's first button
// event; after a press and its release in one frame (ImGui sees the release in the next), at the
// release in the next one. Without button events, nothing: ImGui reads the pointer itself.
class ImGuiPointer {
 public:
  std::optional<ImVec2> next(const std::vector<InputEvent>& events);
  // A release is still to be shown where it happened: the next frame is needed.
  bool pending() const { return release_.has_value(); }

 private:
  std::optional<ImVec2> release_;
};

}  // namespace eggshade
