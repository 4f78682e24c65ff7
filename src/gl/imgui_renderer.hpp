// Dear ImGui's GL side: its OpenGL 3 backend drawing the panel's draw data into a target.
#pragma once

#include "core/pixel_rect.hpp"
#include "gl/frame_target.hpp"

struct ImDrawData;

namespace eggshade {

class ImGuiRenderer {
 public:
  // Needs the ImGui context (platform/imgui_platform.hpp) and a current GL 3.3 context.
  ImGuiRenderer();
  // Deletes the backend's GL objects: must run while the GL context still exists.
  ~ImGuiRenderer();
  ImGuiRenderer(const ImGuiRenderer&) = delete;
  ImGuiRenderer& operator=(const ImGuiRenderer&) = delete;

  // Before ImGui::NewFrame (the first one makes the font texture).
  void newFrame();
  // Ends the frame (ImGui::Render): its draw data, which draw() draws.
  ImDrawData& endFrame();
  // Draws the frame's draw data into `target`, only within `clip` when given (framebuffer pixels
  // from the top-left). The backend saves and restores the GL state it changes.
  void draw(const FrameTarget& target, const PixelRect* clip = nullptr);
  // Uploads the font atlas again after the platform side rebuilt it (a new UI scale); between frames.
  void reloadFonts();
};

}  // namespace eggshade
