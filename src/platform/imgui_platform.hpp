// Dear ImGui's context and its platform side: the GLFW backend (input, sizes, time), the style
// and the font rasterised at the monitor's scale. Drawing the panel is the GL layer's
// (gl/imgui_renderer.hpp).
#pragma once

#include <string>

namespace eggshade {

class GlfwWindow;

class ImGuiPlatform {
 public:
  // Creates the ImGui context for `window` and installs the GLFW backend's callbacks (chained to
  // the window's own). `iniPath`: where ImGui keeps its layout; empty for nowhere.
  ImGuiPlatform(GlfwWindow& window, std::string iniPath);
  ~ImGuiPlatform();
  ImGuiPlatform(const ImGuiPlatform&) = delete;
  ImGuiPlatform& operator=(const ImGuiPlatform&) = delete;

  // Reads the mouse, sizes and time, then ImGui::NewFrame() (which decides io.WantCaptureMouse /
  // WantCaptureKeyboard for this frame). The renderer's newFrame() comes first.
  void newFrame();
  // The factor applied to sizes and fonts (the monitor's content scale).
  float uiScale() const { return uiScale_; }

 private:
  std::string iniPath_;  // ImGui keeps a pointer to it for its lifetime
  float uiScale_ = 1;
};

}  // namespace eggshade
