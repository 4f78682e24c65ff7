// The Debian-shipped imgui_impl_opengl3 backend, behind a type of our own.
#include "gl/imgui_renderer.hpp"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "gl/gl.hpp"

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

ImDrawData& ImGuiRenderer::endFrame() {
  ImGui::Render();
  return *ImGui::GetDrawData();
}

void ImGuiRenderer::draw(const FrameTarget& target, const PixelRect* clip) {
  ImDrawData* data = ImGui::GetDrawData();
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  if (!clip) {
    ImGui_ImplOpenGL3_RenderDrawData(data);
    return;
  }
  // The backend scissors each command to its clip rectangle (and skips an empty one): each is
  // narrowed to `clip` for this draw, then given back.
  const ImVec2 off = data->DisplayPos, scale = data->FramebufferScale;
  const ImVec4 limit(off.x + clip->x / scale.x, off.y + clip->y / scale.y,
                     off.x + (clip->x + clip->width) / scale.x, off.y + (clip->y + clip->height) / scale.y);
  std::vector<ImVec4> kept;
  for (int l = 0; l < data->CmdListsCount; ++l)
    for (ImDrawCmd& cmd : data->CmdLists[l]->CmdBuffer) {
      kept.push_back(cmd.ClipRect);
      cmd.ClipRect = ImVec4(std::max(cmd.ClipRect.x, limit.x), std::max(cmd.ClipRect.y, limit.y),
                            std::min(cmd.ClipRect.z, limit.z), std::min(cmd.ClipRect.w, limit.w));
    }
  ImGui_ImplOpenGL3_RenderDrawData(data);
  std::size_t k = 0;
  for (int l = 0; l < data->CmdListsCount; ++l)
    for (ImDrawCmd& cmd : data->CmdLists[l]->CmdBuffer) cmd.ClipRect = kept[k++];
}

}  // namespace eggshade
