// Dear ImGui on the viewer's window: its GLFW and OpenGL 3 backends, fonts scaled for the monitor.
// The app layer builds the panel with imgui.h; this hides the backends and GLFW from it.
#pragma once

#include <string>

namespace eggshade {

class GlfwWindow;

class ImGuiBackend {
 public:
  // Creates the ImGui context on `window` (whose GL context is current). `iniPath` is where
  // ImGui keeps the panel's layout; empty: nowhere.
  ImGuiBackend(GlfwWindow& window, std::string iniPath);
  // Deletes the backends' GL objects: must run while the GL context still exists.
  ~ImGuiBackend();
  ImGuiBackend(const ImGuiBackend&) = delete;
  ImGuiBackend& operator=(const ImGuiBackend&) = delete;

  // Starts a frame: reads the mouse, sizes and time, then ImGui::NewFrame() (which decides
  // io.WantCaptureMouse / WantCaptureKeyboard for this frame).
  void newFrame();
  // Ends the frame and draws the panel into the currently bound framebuffer.
  void render();
  // The factor applied to sizes and fonts (the monitor's content scale).
  float uiScale() const { return uiScale_; }

 private:
  std::string iniPath_;  // ImGui keeps a pointer to it for its lifetime
  float uiScale_ = 1;
};

}  // namespace eggshade
