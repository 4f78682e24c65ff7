// Dear ImGui's context and its platform side: the GLFW backend (input, sizes, time), the style
// and the fonts (DejaVu Sans from fonts-dejavu-core, found with fontconfig or at Debian's path,
// ImGui's built-in font when neither is there) rasterised at the monitor's content scale times
// the user's UI scale. Drawing the panel is the GL layer's (gl/imgui_renderer.hpp).
#pragma once

#include <imgui.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

struct ImFont;

namespace eggshade {

class GlfwWindow;

// Whether Dear ImGui takes a mouse press at (x, y), window coordinates: one of the windows it
// drew in the last frame is there (as ImGui finds the hovered window, tooltips aside), or a
// popup or menu is open (a press outside it closes it). Decided from the press's own position,
// never from a hover state older than the press: between two frames the pointer may have moved
// onto the panel and off it again. After ImGui::NewFrame.
bool imGuiTakesPressAt(float x, float y);

class ImGuiPlatform {
 public:
  // The panel's text height in layout pixels at scale 1: DejaVu Sans at 15 px reads like a
  // desktop's 10 pt UI text.
  static constexpr float kTextPixels = 15.0f;
  // The bytes of the font file at `path` once checked, or empty with `problem` said: the app reads
  // and checks fonts (stb_truetype, ImGui's rasteriser, trusts every offset in them).
  using FontReader = std::function<std::string(const std::string& path, std::string& problem)>;
  // Why the checked font `bytes` (read from `path`) cannot be rasterised at `pixelHeight` with this
  // oversampling over the characters `ranges` (ImGui's zero-ended pairs), or nullopt: asked before each atlas
  // is built, at each UI scale; the built-in font stands in at a size that fails.
  using FontRasterCheck = std::function<std::optional<std::string>(
      const std::string& path, const std::string& bytes, float pixelHeight, int oversampleH, int oversampleV,
      const ImWchar* ranges)>;

  // Creates the ImGui context for `window` and installs the GLFW backend's callbacks (chained to
  // the window's own). ImGui never touches a file itself (no imgui.ini, no log): the app gives it
  // the layout (LoadIniSettingsFromMemory) and keeps it. `userScale`: the UI scale setting (1 =
  // the content scale alone). DejaVu Sans is read through `readFont`; ImGui's built-in font
  // is used when it is missing or `readFont` refuses it, or at a size `checkRaster` refuses.
  ImGuiPlatform(GlfwWindow& window, float userScale, const FontReader& readFont, FontRasterCheck checkRaster);
  ~ImGuiPlatform();
  ImGuiPlatform(const ImGuiPlatform&) = delete;
  ImGuiPlatform& operator=(const ImGuiPlatform&) = delete;

  // Reads the mouse, sizes and time, then ImGui::NewFrame() (which decides io.WantCaptureMouse /
  // WantCaptureKeyboard for this frame). The renderer's newFrame() comes first. `pointer`, when
  // given, is where ImGui sees the mouse instead of where it is: the benchmark's hover, or where
  // a press waiting in the queue happened (the pointer may have moved on before this frame, and
  // ImGui must see the press where it was).
  void newFrame(const std::optional<ImVec2>& pointer = std::nullopt);
  // The factor applied to sizes and fonts: the monitor's content scale times the user's scale.
  float uiScale() const { return contentScale_ * userScale_; }
  float userScale() const { return userScale_; }
  // The screen's own part of it (the monitor's content scale; a page's devicePixelRatio).
  float screenScale() const { return contentScale_; }
  // A new UI scale setting: the fonts are rasterised again and the style scaled. Only between
  // frames; the GL side then has to upload the new font texture (ImGuiRenderer::reloadFonts).
  void setUserScale(float userScale);
  // The monospaced font (logs, columns of numbers); the proportional one is ImGui's default.
  ImFont* monospaceFont() const { return monospace_; }
  // "DejaVu Sans (/usr/share/fonts/...)" or "Dear ImGui's built-in font": for the Stats section.
  const std::string& fontDescription() const { return fontDescription_; }

 private:
  void buildFontsAndStyle();

  GlfwWindow& window_;
  float contentScale_ = 1, pixelRatio_ = 1, userScale_ = 1;
  std::string textFontFile_, monospaceFontFile_;  // found once; empty when missing
  std::string textFont_, monospaceFont_;          // their checked bytes (the atlas points into them)
  std::string fontProblem_;                       // why DejaVu Sans is not used, when it is not
  FontRasterCheck checkRaster_;
  ImFont* monospace_ = nullptr;
  std::string fontDescription_;
  std::vector<int> forcedKeys_;  // held down for one frame after a press and release between frames
};

}  // namespace eggshade
