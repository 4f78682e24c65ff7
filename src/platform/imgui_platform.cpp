// ImGui context, the GLFW backend and the default font rasterised at the monitor's scale.
#include "platform/imgui_platform.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <algorithm>
#include <stdexcept>

#include "platform/glfw_window.hpp"

namespace eggshade {

ImGuiPlatform::ImGuiPlatform(GlfwWindow& window, std::string iniPath) : iniPath_(std::move(iniPath)) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = iniPath_.empty() ? nullptr : iniPath_.c_str();
  io.LogFilename = nullptr;  // ImGui would otherwise write imgui_log.txt into the working directory
  // Only the title bar moves the panel, so dragging across its empty parts is simply ignored.
  io.ConfigWindowsMoveFromTitleBarOnly = true;

  // On X11 and Windows the framebuffer has the window's size and the content scale says how
  // much bigger things must be drawn; on macOS the framebuffer itself is bigger (ImGui's
  // DisplayFramebufferScale handles that), so only the remaining factor scales the layout.
  const Size fb = window.framebufferSize(), win = window.windowSize();
  const float pixelRatio = win.width > 0 ? std::max(1.0f, float(fb.width) / float(win.width)) : 1.0f;
  const float contentScale = window.contentScale();
  uiScale_ = std::clamp(contentScale / pixelRatio, 1.0f, 4.0f);

  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 4;
  style.FrameRounding = 3;
  style.ScaleAllSizes(uiScale_);
  ImFontConfig font;
  // Rasterise at the real pixel size so text stays sharp, then draw it at the layout size.
  font.SizePixels = 13.0f * uiScale_ * pixelRatio;
  io.Fonts->AddFontDefault(&font);
  io.FontGlobalScale = 1.0f / pixelRatio;

  if (!ImGui_ImplGlfw_InitForOpenGL(window.handle(), true)) {
    ImGui::DestroyContext();
    throw std::runtime_error("Dear ImGui: the GLFW backend failed to start");
  }
}

ImGuiPlatform::~ImGuiPlatform() {
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiPlatform::newFrame() {
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

}  // namespace eggshade
