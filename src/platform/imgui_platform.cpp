// ImGui context, the GLFW backend, the TrueType fonts at the UI scale, and key presses that last
// less than a frame.
#include "platform/imgui_platform.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_internal.h>  // the windows of the last frame and the popup stack (imGuiTakesPressAt)

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "platform/glfw_window.hpp"

#ifdef __EMSCRIPTEN__
#include <emscripten/html5.h>
#else
#include <fontconfig/fontconfig.h>
#endif

namespace eggshade {
namespace {

// Sizes in layout pixels at scale 1 (the text's: ImGuiPlatform::kTextPixels).
constexpr float kMonospacePixels = 14.0f, kBuiltInPixels = 13.0f;

// Latin-1 and Latin Extended-A (Polish: ą ć ę ł ń ó ś ź ż), Greek, and the punctuation, arrows
// and maths signs the panel writes (– — ‘ ’ “ ” • … ← → ↑ ↓ − ≤ ≥).
constexpr ImWchar kGlyphRanges[] = {0x0020, 0x017F, 0x0370, 0x03FF, 0x2013, 0x2026, 0x2190,
                                    0x2193, 0x2212, 0x2212, 0x2264, 0x2265, 0};

// The font file fontconfig gives for `family`, if it really is that family (fontconfig always
// answers with something); empty otherwise.
std::string fontconfigFile(const char* family) {
  std::string file;
#ifdef __EMSCRIPTEN__
  // The page has no fontconfig: cmake/Web.cmake embeds the fonts in EGGSHADE_FONT_DIR instead.
  static_cast<void>(family);
  return file;
#else
  FcConfig* config = FcInitLoadConfigAndFonts();
  if (!config) return file;
  FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(family));
  if (pattern) {
    FcConfigSubstitute(config, pattern, FcMatchPattern);
    FcDefaultSubstitute(pattern);
    FcResult result = FcResultNoMatch;
    if (FcPattern* match = FcFontMatch(config, pattern, &result)) {
      FcChar8 *path = nullptr, *matched = nullptr;
      if (FcPatternGetString(match, FC_FILE, 0, &path) == FcResultMatch &&
          FcPatternGetString(match, FC_FAMILY, 0, &matched) == FcResultMatch &&
          std::strcmp(reinterpret_cast<const char*>(matched), family) == 0)
        file = reinterpret_cast<const char*>(path);
      FcPatternDestroy(match);
    }
    FcPatternDestroy(pattern);
  }
  FcConfigDestroy(config);
  return file;
#endif
}

#ifdef __EMSCRIPTEN__
// The page embeds subsets of the fonts here (cmake/FontSubset.cmake, assets/fonts/page-glyphs.txt).
#define EGGSHADE_FONT_DIR "/usr/share/eggshade/fonts/"
#else
#define EGGSHADE_FONT_DIR "/usr/share/fonts/truetype/dejavu/"  // Debian's fonts-dejavu-core
#endif

// fontconfig first, then the file in EGGSHADE_FONT_DIR.
std::string findFont(const char* family, const char* debianPath) {
  std::string file = fontconfigFile(family);
  std::error_code error;
  if (file.empty() && std::filesystem::is_regular_file(debianPath, error)) file = debianPath;
  return file;
}

void applyStyle(float scale) {
  ImGuiStyle& style = ImGui::GetStyle();
  style = ImGuiStyle();
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 4;
  style.FrameRounding = 3;
  style.GrabRounding = 2;
  // Menus, combo lists, tooltips and dialogs are opaque: the panel's text never shows through
  // them (Dark's 0.94 lets it). Behind a modal dialog the window is dimmed, not washed out.
  style.Colors[ImGuiCol_PopupBg].w = 1.0f;
  style.Colors[ImGuiCol_ModalWindowDimBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.55f);
  style.ScaleAllSizes(scale);
}

#ifdef __EMSCRIPTEN__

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
#endif

}  // namespace

ImGuiPlatform::ImGuiPlatform(GlfwWindow& window, float userScale, const FontReader& readFont,
                             FontRasterCheck checkRaster)
    : window_(window), userScale_(userScale), checkRaster_(std::move(checkRaster)) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the app reads and writes the layout (bounded, atomic)
  io.LogFilename = nullptr;  // ImGui would otherwise write imgui_log.txt into the working directory
  // Only the title bar moves the panel, so dragging across its empty parts is simply ignored.
  io.ConfigWindowsMoveFromTitleBarOnly = true;

  // On X11 and Windows the framebuffer has the window's size and the content scale says how
  // much bigger things must be drawn; on macOS the framebuffer itself is bigger (ImGui's
  // DisplayFramebufferScale handles that), so only the remaining factor scales the layout.
  const Size fb = window.framebufferSize(), win = window.windowSize();
  pixelRatio_ = win.width > 0 ? std::max(1.0f, float(fb.width) / float(win.width)) : 1.0f;
  contentScale_ = std::clamp(window.contentScale() / pixelRatio_, 1.0f, 4.0f);
  textFontFile_ = findFont("DejaVu Sans", EGGSHADE_FONT_DIR "DejaVuSans.ttf");
  monospaceFontFile_ = findFont("DejaVu Sans Mono", EGGSHADE_FONT_DIR "DejaVuSansMono.ttf");
  if (!textFontFile_.empty()) textFont_ = readFont(textFontFile_, fontProblem_);
  std::string monospaceProblem;
  if (!monospaceFontFile_.empty() && !textFont_.empty())
    monospaceFont_ = readFont(monospaceFontFile_, monospaceProblem);
  buildFontsAndStyle();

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

void ImGuiPlatform::setUserScale(float userScale) {
  userScale_ = userScale;
  buildFontsAndStyle();
}

void ImGuiPlatform::buildFontsAndStyle() {
  ImGuiIO& io = ImGui::GetIO();
  const float scale = uiScale();
  applyStyle(scale);
  io.Fonts->Clear();
  // Rasterised at the real pixel size so text stays sharp, then drawn at the layout size.
  const float pixels = scale * pixelRatio_;
  io.FontGlobalScale = 1.0f / pixelRatio_;
  ImFontConfig config;
  config.OversampleH = 2;  // the atlas stays small at large scales; 2 is sharp enough for UI text
  config.FontDataOwnedByAtlas = false;  // the bytes are textFont_ and monospaceFont_
  // A font is handed to ImGui only at a size where every glyph rasterises (checkRaster_).
  const auto add = [&](const std::string& path, std::string& bytes, float size,
                       std::string& problem) -> ImFont* {
    if (bytes.empty()) return nullptr;
    if (std::optional<std::string> failed =
            checkRaster_(path, bytes, size, config.OversampleH, config.OversampleV, kGlyphRanges)) {
      problem = *failed;
      return nullptr;
    }
    return io.Fonts->AddFontFromMemoryTTF(bytes.data(), static_cast<int>(bytes.size()), size, &config,
                                          kGlyphRanges);
  };
  std::string problem = fontProblem_;
  ImFont* textFont = add(textFontFile_, textFont_, kTextPixels * pixels, problem);
  if (textFont) {
    fontDescription_ = "DejaVu Sans (" + textFontFile_ + ")";
  } else {
    ImFontConfig builtIn;
    builtIn.SizePixels = kBuiltInPixels * pixels;
    io.Fonts->AddFontDefault(&builtIn);
    fontDescription_ = textFontFile_.empty()
                           ? "Dear ImGui's built-in font (DejaVu Sans not found: install fonts-dejavu-core)"
                           : "Dear ImGui's built-in font (" + textFontFile_ + " " + problem + ")";
  }
  // The built-in font is monospaced itself.
  std::string monospaceProblem;
  monospace_ = textFont ? add(monospaceFontFile_, monospaceFont_, kMonospacePixels * pixels, monospaceProblem)
                        : nullptr;
  if (!monospace_) monospace_ = io.Fonts->Fonts[0];
}

bool imGuiTakesPressAt(float x, float y) {
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  if (!g.OpenPopupStack.empty()) return true;
  // As Dear ImGui's FindHoveredWindow, over the windows the last frame drew (NewFrame has moved
  // their Active to WasActive), with its padding for windows resized from their edges.
  const ImVec2 at(x, y);
  for (int k = g.Windows.Size - 1; k >= 0; --k) {
    const ImGuiWindow* window = g.Windows[k];
    if (!window->WasActive || window->Hidden || (window->Flags & ImGuiWindowFlags_NoMouseInputs)) continue;
    ImRect box(window->OuterRectClipped);
    const bool fixed = window->Flags & (ImGuiWindowFlags_ChildWindow | ImGuiWindowFlags_NoResize |
                                        ImGuiWindowFlags_AlwaysAutoResize);
    box.Expand(fixed || !g.IO.ConfigWindowsResizeFromEdges ? g.Style.TouchExtraPadding
                                                           : g.WindowsHoverPadding);
    if (box.Contains(at)) return true;
  }
  return false;
}

void ImGuiPlatform::newFrame(const std::optional<ImVec2>& pointer) {
  // Dear ImGui 1.86 sees a key only if it is down when a frame starts: a key pressed and released
  // while the loop slept (a quick tap on a slow frame, xdotool) is held for this one frame.
  ImGuiIO& io = ImGui::GetIO();
  const int keyCount = static_cast<int>(IM_ARRAYSIZE(io.KeysDown));
  for (int key : std::exchange(forcedKeys_, {})) io.KeysDown[key] = window_.keyDown(key);
  for (int key : window_.takeKeyPresses())
    if (key >= 0 && key < keyCount && !io.KeysDown[key]) {
      io.KeysDown[key] = true;
      forcedKeys_.push_back(key);
    }
  io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
  io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
  io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
  ImGui_ImplGlfw_NewFrame();
  // ImGui asserts a positive DeltaTime; the backend's is the difference of two glfwGetTime()
  // readings, which a coarse clock (a browser's) can make zero.
  io.DeltaTime = std::max(io.DeltaTime, 1e-4f);
  if (pointer) io.MousePos = *pointer;
  ImGui::NewFrame();
}

}  // namespace eggshade
