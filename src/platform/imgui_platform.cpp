// ImGui context, the GLFW backend and the default font rasterised at the monitor's scale.
#include "platform/imgui_platform.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <algorithm>
#include <stdexcept>

#include "platform/glfw_window.hpp"

#ifdef __EMSCRIPTEN__
#include <GLFW/glfw3.h>
#include <emscripten/html5.h>
#endif

namespace eggshade {

#ifdef __EMSCRIPTEN__
namespace {

// Emscripten's GLFW passes the browser's wheel deltas as they are: pixels (or lines, or pages),
// positive downwards. Desktop GLFW gives steps, positive upwards, and so must the page, for the
// panel's scrolling and the viewer's zoom alike: the wheel is taken from the browser here, with
// its unit, and handed to ImGui's callback, which passes it on to the window's (GlfwWindow).
EM_BOOL onWheel(int, const EmscriptenWheelEvent* event, void* window) {
  // A notch: Chromium's 100 pixels, Firefox's three lines; a page (rare) is three notches.
  double perStep = 100;
  if (event->deltaMode == DOM_DELTA_LINE) perStep = 3;
  if (event->deltaMode == DOM_DELTA_PAGE) perStep = 1.0 / 3;
  ImGui_ImplGlfw_ScrollCallback(static_cast<GLFWwindow*>(window), -event->deltaX / perStep,
                                -event->deltaY / perStep);
  return EM_TRUE;  // the page neither scrolls nor zooms (Ctrl+wheel is the light's distance)
}

}  // namespace
#endif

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
#ifdef __EMSCRIPTEN__
  glfwSetScrollCallback(window.handle(), nullptr);  // onWheel instead (ImGui keeps the chain)
  emscripten_set_wheel_callback("#canvas", window.handle(), true, &onWheel);
#endif
}

ImGuiPlatform::~ImGuiPlatform() {
#ifdef __EMSCRIPTEN__
  emscripten_set_wheel_callback("#canvas", nullptr, true, nullptr);
#endif
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiPlatform::newFrame() {
  ImGui_ImplGlfw_NewFrame();
  // ImGui asserts a positive DeltaTime; the backend's is the difference of two glfwGetTime()
  // readings, which a coarse clock (a browser's) can make zero.
  ImGuiIO& io = ImGui::GetIO();
  io.DeltaTime = std::max(io.DeltaTime, 1e-4f);
  ImGui::NewFrame();
}

}  // namespace eggshade
