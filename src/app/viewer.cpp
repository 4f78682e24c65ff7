// `eggshade view`: the window, the renderer, the overlays and the panel, and the event loop that
// draws only when something changed.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/commands.hpp"
#include "app/viewer_panel.hpp"
#include "app/viewer_state.hpp"
#include "core/atomic_file.hpp"
#include "core/image.hpp"
#include "core/scene_json.hpp"
#include "gl/debug.hpp"
#include "gl/framebuffer_read.hpp"
#include "gl/overlays.hpp"
#include "gl/renderer.hpp"
#include "platform/glfw_window.hpp"
#include "platform/imgui_backend.hpp"

namespace eggshade {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kDefaultSamples = 4;
// ImGui updates hover and active highlights from the state of the previous frame, so after an
// input the panel is drawn a couple more times before the loop sleeps again.
constexpr int kSettleFrames = 2;

bool glDebugRequested() {
  const char* value = std::getenv("EGGSHADE_GL_DEBUG");
  return value && *value && std::string(value) != "0";
}

// $XDG_CONFIG_HOME/eggshade, else ~/.config/eggshade (XDG Base Directory); empty when neither
// can be found, and then nothing is kept.
std::string configDirectory() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && *xdg == '/') return std::string(xdg) + "/eggshade";  // relative values are invalid
  const char* home = std::getenv("HOME");
  if (home && *home) return std::string(home) + "/.config/eggshade";
  return {};
}

std::vector<std::string> readRecentFiles(const std::string& file) {
  std::vector<std::string> files;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) files.push_back(line);
  return files;
}

void writeRecentFiles(const std::string& file, const std::vector<std::string>& files) {
  std::string text;
  for (const std::string& f : files) text += f + "\n";
  try {
    writeFileAtomically(file, text);
  } catch (const std::exception&) {
    // The list is a convenience: a read-only config directory must not disturb the viewer.
  }
}

// eggshade-YYYYmmdd-HHMMSS.png in the working directory, with -2, -3… if taken.
std::string screenshotName() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  std::string name = std::string("eggshade-") + stamp + ".png";
  for (int k = 2; fs::exists(name); ++k) name = std::string("eggshade-") + stamp + "-" + std::to_string(k) + ".png";
  return name;
}

std::string absolute(const std::string& path) {
  std::error_code error;
  const fs::path p = fs::absolute(path, error);
  return error ? path : p.string();
}

// Members are destroyed in reverse order: the panel's backends and every GL object go before
// the window, which owns the context.
class Viewer {
 public:
  Viewer(const Invocation& inv, Scene scene)
      : inv_(inv),
        debug_(glDebugRequested()),
        window_(windowOptions(inv, debug_)),
        glVersion_(loadGlFunctions(&GlfwWindow::getProcAddress)),
        state_(std::move(scene), inv.common.scenePath.value_or("")) {
    if (!glVersion_) throw std::runtime_error("the window's context does not provide OpenGL 3.3 core");
    messenger_.emplace(debug_);
    const ShaderLibrary library =
        inv.common.shaderDirectory ? ShaderLibrary(*inv.common.shaderDirectory) : ShaderLibrary();
    renderer_.emplace(library);
    renderer_->setTermMask(inv.common.termMask);
    try {
      overlays_.emplace(library);
    } catch (const std::exception&) {
      // A --shaders directory holds the lesson's shaders; the overlays' own may be missing there.
      overlays_.emplace(ShaderLibrary());
    }
    configDir_ = configDirectory();
    std::string iniPath;
    if (!configDir_.empty()) {
      std::error_code error;
      fs::create_directories(configDir_, error);
      if (!error) {
        iniPath = configDir_ + "/imgui.ini";
        recentPath_ = configDir_ + "/recent-scenes.txt";
        state_.setRecentFiles(readRecentFiles(recentPath_));
      }
    }
    imgui_.emplace(window_, iniPath);
    panel_.emplace(imgui_->uiScale());
    stats_.glRenderer = glRendererString();
    stats_.glVersion = glVersionString();
    stats_.samples = window_.samples();
    stats_.debugContext = isDebugContext();
    if (inv.common.scenePath) state_.addRecentFile(*inv.common.scenePath);
    for (const std::string& message : enforceScene(state_.scene)) state_.setNotice(message);
  }

  int run();

 private:
  static WindowOptions windowOptions(const Invocation& inv, bool debug) {
    WindowOptions o;
    o.width = inv.common.width;
    o.height = inv.common.height;
    o.samples = inv.common.samples.value_or(kDefaultSamples);
    o.debug = debug;
    o.title = "eggshade";
    return o;
  }
  // Draws one frame; returns how many input events it handled.
  std::size_t frame(bool fixedRun, bool lastFixedFrame, double seconds);
  void drawScene(const FrameTarget& target);
  void saveScreenshot(const FrameTarget& target, const std::string& path, bool fromCommandLine);
  // GL errors so far: reported once each; in a debug run they make the exit status 1.
  void checkGl(const char* where);

  const Invocation& inv_;
  bool debug_;
  GlfwWindow window_;
  int glVersion_;
  ViewerState state_;
  std::optional<GlDebugMessenger> messenger_;
  std::optional<Renderer> renderer_;
  std::optional<Overlays> overlays_;
  std::optional<ImGuiBackend> imgui_;
  std::optional<ViewerPanel> panel_;
  PanelStats stats_;
  std::string configDir_, recentPath_, title_;
  bool glFailed_ = false;
  std::optional<std::string> screenshotError_;
};

void Viewer::checkGl(const char* where) {
  messenger_->checkErrors(where);
  for (const std::string& e : messenger_->takeErrors()) {
    if (debug_) reportError("GL error: " + e);
    glFailed_ = true;
  }
}

void Viewer::drawScene(const FrameTarget& target) {
  const Scene& scene = state_.scene;
  const ViewOptions& view = state_.view;
  if (view.compare) {
    // The divider is placed in window coordinates; the framebuffer may have more pixels.
    const int split = std::clamp(static_cast<int>(std::lround(view.split * target.width)), 1, target.width - 1);
    renderer_->renderRegion(scene, target, view.compareLeft, {0, 0, split, target.height});
    renderer_->renderRegion(scene, target, view.compareRight, {split, 0, target.width - split, target.height});
  } else {
    renderer_->render(scene, target);
  }
  if (view.wireframe) overlays_->drawWireframe(scene, target, renderer_->mesh());
  if (view.normals) overlays_->drawNormals(scene, target, renderer_->mesh());
  if (view.lightMarkers) overlays_->drawLightMarkers(scene, target, state_.selectedLight());
}

void Viewer::saveScreenshot(const FrameTarget& target, const std::string& path, bool fromCommandLine) {
  try {
    writePng(path, readFramebuffer(target));  // atomic: a failed write leaves no file
    if (!fromCommandLine) panel_->setScreenshotResult("screenshot saved: " + absolute(path), false);
  } catch (const std::exception& e) {
    if (fromCommandLine) screenshotError_ = e.what();
    else panel_->setScreenshotResult(e.what(), true);
  }
}

std::size_t Viewer::frame(bool fixedRun, bool lastFixedFrame, double seconds) {
  const auto start = Clock::now();
  const Size fb = window_.framebufferSize(), win = window_.windowSize();
  imgui_->newFrame();
  // Decided now, after NewFrame: ImGui has seen this frame's presses and pointer position.
  const ImGuiIO& io = ImGui::GetIO();
  const bool mouseCaptured = io.WantCaptureMouse, keyboardCaptured = io.WantCaptureKeyboard;
  state_.setWindowSize(win.width, win.height);
  const std::vector<InputEvent> events = window_.takeEvents();
  for (const InputEvent& e : events) state_.handle(e, mouseCaptured, keyboardCaptured);
  state_.animate(seconds);
  if (!mouseCaptured && (state_.overDivider(io.MousePos.x) || (state_.dragging() && state_.view.compare &&
                                                               state_.overDivider(state_.dividerX()))))
    ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
  if (state_.view.panelVisible) panel_->build(state_, stats_);
  panel_->drawSplitDecorations(state_, win.width, win.height);
  if (panel_->takeRecentChanged() && !recentPath_.empty()) writeRecentFiles(recentPath_, state_.recentFiles());

  const FrameTarget target{0, fb.width, fb.height};
  drawScene(target);
  imgui_->render();
  if (state_.takeScreenshotRequest()) saveScreenshot(target, screenshotName(), false);
  if (fixedRun && lastFixedFrame && inv_.screenshot) saveScreenshot(target, *inv_.screenshot, true);
  const std::string title = state_.windowTitle();
  if (title != title_) window_.setTitle(title_ = title);
  checkGl("the viewer's frame");
  window_.swapBuffers();
  stats_.frameMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  stats_.triangles = renderer_->triangleCount();
  stats_.framebufferWidth = fb.width;
  stats_.framebufferHeight = fb.height;
  return events.size();
}

int Viewer::run() {
  const bool fixedRun = inv_.frames > 0;
  // Two frames of the panel that are never shown: ImGui sizes new windows during their first
  // frame, and even `--frames 1` must show the panel as a user sees it.
  for (int k = 0; k < 2; ++k) {
    imgui_->newFrame();
    if (state_.view.panelVisible) panel_->build(state_, stats_);
    ImGui::EndFrame();
  }
  int drawn = 0, settle = kSettleFrames;
  auto last = Clock::now();
  while (!state_.quitRequested()) {
    const Size fb = window_.framebufferSize();
    const bool minimised = fb.width <= 0 || fb.height <= 0;
    if (fixedRun || (!minimised && (settle > 0 || state_.needsRedraw()))) {
      window_.pollEvents();
    } else if (ImGui::GetIO().WantTextInput) {
      window_.waitEvents(0.5);  // while a text field is edited: its cursor blinks, slowly
    } else {
      window_.waitEvents();  // idle: no CPU until the next event
    }
    if (window_.closeRequested()) state_.requestQuit();
    if (window_.framebufferSize().width <= 0 || window_.framebufferSize().height <= 0) {
      // Minimised: nothing to draw into. Close requests still count.
      for (const InputEvent& e : window_.takeEvents())
        if (std::holds_alternative<CloseEvent>(e)) state_.requestQuit();
      last = Clock::now();
      continue;
    }
    const auto now = Clock::now();
    // After an idle wait the clock jumped; the animation continues from where it stopped.
    const double seconds = std::min(0.1, std::chrono::duration<double>(now - last).count());
    last = now;
    const std::size_t events = frame(fixedRun, fixedRun && drawn + 1 == inv_.frames, seconds);
    ++drawn;
    if (events > 0 || state_.needsRedraw()) settle = kSettleFrames;
    else if (settle > 0) --settle;
    state_.clearRedraw();
    if (fixedRun && drawn >= inv_.frames) break;
  }
  if (screenshotError_) {
    reportError(*screenshotError_);
    return 1;
  }
  if (glFailed_ && debug_) return 1;
  return 0;
}

}  // namespace

int runView(const Invocation& inv) {
  try {
    Scene scene = inv.common.scenePath ? loadSceneFile(*inv.common.scenePath) : defaultScene();
    applyOverrides(inv.common, scene);
    Viewer viewer(inv, std::move(scene));
    return viewer.run();
  } catch (const NoDisplayError& e) {
    reportError(std::string(e.what()) +
                "; the viewer needs a display: use `eggshade render --output OUT.png` to draw the scene "
                "without one");
    return 1;
  } catch (const std::exception& e) {
    reportError(e.what());
    return 1;
  }
}

}  // namespace eggshade
