// Presentation mode in the viewer's loop (docs/viewer.md "Presentation mode"): the window made
// fullscreen on its monitor and back, and the UI scale large enough to be read across a room.
#include "app/loop/viewer_loop.hpp"

namespace eggshade {

void Viewer::useUiScale(float scale) {
  if (scale == imguiPlatform_->userScale()) return;
  imguiPlatform_->setUserScale(scale);
  imguiRenderer_->reloadFonts();
  panel_->setUiScale(imguiPlatform_->uiScale());
  panel_->setMonospaceFont(imguiPlatform_->monospaceFont());
  settle_ = kSettleFrames;  // ImGui lays the windows out again at the new size
}

void Viewer::keepUiScale(float scale) {
  if (presentation_.on)
    config_.writePresentationScale(scale);  // the next presentation starts there
  else
    config_.writeUiScale(scale);
}

void Viewer::applyPresentation() {
  const bool wanted = state_.presenting();
  if (wanted == presentation_.on) {
    // Fullscreen ended by someone else (the browser's Esc, a window manager's key): presentation
    // mode ends with it, rather than leaving large type in a window.
    const bool fullscreen = window_.fullscreen();
    if (wanted && presentation_.fullscreen && !fullscreen) state_.setPresenting(false);
    presentation_.fullscreen = fullscreen;
    if (state_.presenting() == presentation_.on) return;
  }
  presentation_.on = state_.presenting();
  presentation_.fullscreen = false;
  window_.setFullscreen(presentation_.on);
  if (!presentation_.on) return useUiScale(presentation_.usualScale);
  presentation_.usualScale = imguiPlatform_->userScale();
  std::optional<float> scale = config_.readPresentationScale();
  if (!scale) {
    const std::optional<GlfwWindow::Monitor> monitor = window_.monitor();
    scale = monitor ? presentationUiScale(monitor->height, monitor->heightMm, window_.contentScale(),
                                          ImGuiPlatform::kTextPixels)
                    : 1.5f;
  }
  useUiScale(*scale);
}

}  // namespace eggshade
