// The Debian-shipped imgui_impl_opengl3 backend, behind a type of our own.
#include "gl/imgui_renderer.hpp"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <stdexcept>

namespace eggshade {

ImGuiRenderer::ImGuiRenderer() {
  if (!ImGui_ImplOpenGL3_Init(kGlslVersionLine))
    throw std::runtime_error("Dear ImGui: the OpenGL 3 backend failed to start");
}

ImGuiRenderer::~ImGuiRenderer() { ImGui_ImplOpenGL3_Shutdown(); }

void ImGuiRenderer::newFrame() { ImGui_ImplOpenGL3_NewFrame(); }

void ImGuiRenderer::reloadFonts() {
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  if (!ImGui_ImplOpenGL3_CreateFontsTexture())
    throw std::runtime_error("Dear ImGui: the font texture could not be made");
}

void ImGuiRenderer::render(const FrameTarget& target) {
  ImGui::Render();
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace eggshade
