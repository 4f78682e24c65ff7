// `eggshade view`: the window, the renderer, the overlays and the panel, and the event loop that
// draws only when something changed.
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <future>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/viewer_panel.hpp"
#include "app/viewer_state.hpp"
#include "core/atomic_file.hpp"
#include "core/camera.hpp"
#include "core/file_input.hpp"
#include "core/image.hpp"
#include "core/lighting.hpp"
#include "core/probe.hpp"
#include "core/scene_json.hpp"
#include "core/terminal_text.hpp"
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
// --shaders DIR is polled this often: an edit shows within a second, and only a watching viewer
// wakes up while idle.
constexpr double kShaderPollSeconds = 0.25;
// The probe follows its point while the point shows at its projected pixel: the surface found
// there may lie a little off the kept point (another mesh, or the pixel's centre), but a point
// turned to the back of the egg is a whole egg's depth away.
constexpr double kProbeVisibleTolerance = 0.25;

static_assert(terms::kAmbient == kAmbientTerm && terms::kDiffuse == kDiffuseTerm &&
                  terms::kSpecular == kSpecularTerm && terms::kAll == kAllTerms,
              "the viewer's term bits are the renderer's");

// Name → (modification time, size) of the regular files of a directory: any difference is an edit.
using FileStamps = std::map<std::string, std::pair<fs::file_time_type, std::uintmax_t>>;
FileStamps stampFiles(const std::string& directory) {
  FileStamps stamps;
  std::error_code error;
  for (fs::directory_iterator it(directory, error), end; !error && it != end; it.increment(error)) {
    std::error_code e1, e2;
    if (!it->is_regular_file(e1) || e1) continue;
    const auto time = it->last_write_time(e1);
    const auto size = it->file_size(e2);
    if (!e1 && !e2) stamps[it->path().filename().string()] = {time, size};
  }
  return stamps;
}

// EGGSHADE_PROBE_LOG=FILE: a debugging and testing hook; each new probe result is written there
// in the JSON of `eggshade probe`.
std::string probeLogPath() {
  const char* value = std::getenv("EGGSHADE_PROBE_LOG");
  return value ? value : "";
}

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

// The list holds ViewerState::kMaxRecent names: a file larger than that many PATH_MAX-long names
// is not ours (or is damaged) and is not read at all (README, "Robustness rules"); it is
// rewritten at the next change. A FIFO or a device there is not opened either.
constexpr std::size_t kMaxRecentFileBytes = 64 * 1024;

std::vector<std::string> readRecentFiles(const std::string& file) {
  std::vector<std::string> files;
  std::string text;
  try {
    text = readRegularFile(file, kMaxRecentFileBytes, "is larger than 64 KiB");
  } catch (const FileInputError&) {
    return files;  // missing, unreadable, not a regular file or too large: no recent files
  }
  std::istringstream in(text);
  for (std::string line; files.size() < ViewerState::kMaxRecent && std::getline(in, line);)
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
  for (int k = 2; fs::exists(name); ++k)
    name = std::string("eggshade-") + stamp + "-" + std::to_string(k) + ".png";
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
    renderer_.emplace(library, ShaderFallback::Embedded);  // the viewer goes on with a broken file
    state_.view.terms = inv.common.termMask;
    if (inv.common.shaderDirectory) {
      stats_.shaderDirectory = *inv.common.shaderDirectory;
      shaderStamps_ = stampFiles(*inv.common.shaderDirectory);
    }
    overlays_.emplace(library);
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
  // The --screenshot write still under way when run() returns (invalid when there is none).
  std::future<void> takeCommandLineScreenshot() { return std::move(commandLineScreenshot_); }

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
  // After the scene render, before anything is drawn over it: a new pick, then the breakdown at
  // the probed point's current pixel and the colour written there.
  void updateProbe(const Scene& scene, const FrameTarget& target);
  // EGGSHADE_PROBE_LOG: writes one probe's JSON; a failure is a notice, never the end.
  void logProbe(const std::string& json);
  // --shaders DIR: reloads the programs when a file there changed since the last look.
  void pollShaders();
  void saveScreenshot(const FrameTarget& target, const std::string& path, bool fromCommandLine);
  // GL errors so far: in a debug run reported as they come; any makes the exit status 1.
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
  std::string firstGlError_;
  std::optional<std::string> screenshotError_;
  std::future<void> commandLineScreenshot_;  // --screenshot: encoded and written off this thread
  FileStamps shaderStamps_;
  Clock::time_point nextShaderPoll_ = Clock::now();
  std::optional<ProbeRequest> pendingProbe_;
  ProbeDisplay probeDisplay_;
  std::string probeSignature_;  // the last probe JSON: a change redraws the panel (and is logged)
  std::string probeLog_ = probeLogPath();
};

void Viewer::pollShaders() {
  if (!inv_.common.shaderDirectory || Clock::now() < nextShaderPoll_) return;
  nextShaderPoll_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(kShaderPollSeconds));
  FileStamps now = stampFiles(*inv_.common.shaderDirectory);
  if (now == shaderStamps_) return;
  shaderStamps_ = std::move(now);
  // On failure the renderer keeps its last good programs; the log stays in the panel until a
  // later edit compiles.
  stats_.shaderLog = renderer_->reloadShaders();
  state_.markChanged();
}

void Viewer::updateProbe(const Scene& scene, const FrameTarget& target) {
  const Size win = window_.windowSize();
  const int terms = state_.view.terms;
  if (const std::optional<ProbeRequest> request = std::exchange(pendingProbe_, std::nullopt)) {
    int px = 0, py = 0;
    if (framebufferPixel(request->x, request->y, win.width, win.height, target.width, target.height, px,
                         py)) {
      Scene shaded = scene;
      shaded.shading = state_.shadingAtPixel(px, target.width);
      const auto hit = probePixel(shaded, renderer_->mesh(), target.width, target.height, px, py, terms);
      if (hit) {
        state_.setProbe({hit->position, hit->normal, hit->u, hit->v});
      } else {
        state_.clearProbe();  // a probe click on the background ends the probe
        if (!probeLog_.empty()) {
          int rgb[3];
          readPixel(target, px, py, rgb);
          probeSignature_ = probeJson(shaded, std::nullopt, {rgb[0], rgb[1], rgb[2]});
          logProbe(probeSignature_);
        }
      }
    }
  }
  if (!state_.probe()) {
    probeDisplay_ = ProbeDisplay{};
    return;
  }
  const ProbeAnchor& anchor = *state_.probe();
  const ViewProjection vp = viewProjection(scene.camera, target.width, target.height);
  ProbeDisplay d;
  d.active = true;
  d.eye = vp.eye;
  d.specular = scene.specular;
  d.terms = terms;
  d.shading = scene.shading;
  // Where the kept point is on screen now: the probe is re-run at that pixel, so the numbers are
  // those of the pixel that shows the point (and comparable with what was written there).
  const glm::dvec4 clip = vp.projection * vp.view * glm::dvec4(anchor.position, 1.0);
  if (clip.w > 0) {
    const double sx = (clip.x / clip.w * 0.5 + 0.5) * target.width;
    const double sy = (0.5 - clip.y / clip.w * 0.5) * target.height;
    if (sx >= 0 && sx < target.width && sy >= 0 && sy < target.height) {
      const int px = static_cast<int>(sx), py = static_cast<int>(sy);
      Scene shaded = scene;
      shaded.shading = state_.shadingAtPixel(px, target.width);
      const auto hit = probePixel(shaded, renderer_->mesh(), target.width, target.height, px, py, terms);
      if (hit && glm::length(hit->position - anchor.position) <= kProbeVisibleTolerance) {
        d.visible = true;
        d.result = *hit;
        d.shading = shaded.shading;
        d.x = px;
        d.y = py;
        int rgb[3];
        readPixel(target, px, py, rgb);
        d.pixel = {rgb[0], rgb[1], rgb[2]};
        const glm::dvec3 expected = glm::round(hit->shaded * 255.0);
        d.expected = {int(expected.x), int(expected.y), int(expected.z)};
        d.normalsView = state_.view.normalsView;
      }
    }
  }
  if (!d.visible) {
    // Turned away or out of the frame: the equation at the kept point, but no pixel to compare.
    ProbeResult& r = d.result;
    r.u = anchor.u;
    r.v = anchor.v;
    r.position = anchor.position;
    r.normal = anchor.normal;
    r.surfaceNormal = eggNormal(anchor.u, anchor.v);
    r.lighting = evaluateLighting(scene, anchor.position, anchor.normal, vp.eye);
    r.total = selectedTerms(r.lighting, terms);
    r.shaded = outputColour(scene, r.total);
  }
  probeDisplay_ = d;
  Scene shaded = scene;
  shaded.shading = d.shading;
  std::string signature = probeJson(shaded, d.result, d.pixel, state_.view.terms);
  if (!d.visible) signature = "hidden " + signature;
  if (signature == probeSignature_) return;
  probeSignature_ = std::move(signature);
  state_.markChanged();  // the panel was built before these numbers: one more frame shows them
  if (!probeLog_.empty() && d.visible) logProbe(probeSignature_);
}

void Viewer::logProbe(const std::string& json) {
  try {
    writeFileAtomically(probeLog_, json + "\n");
  } catch (const std::exception& e) {
    // A debugging hook must not end the session (and lose unsaved work): said once, in the
    // panel and on stderr, and the logging stops.
    const std::string message =
        "EGGSHADE_PROBE_LOG: " + std::string(e.what()) + "; probes are no longer logged";
    std::fprintf(stderr, "eggshade: warning: %s\n", terminalSafe(message, kMessageLineBytes).c_str());
    state_.setNotice(message);
    probeLog_.clear();
  }
}

void Viewer::checkGl(const char* where) {
  messenger_->checkErrors(where);
  for (const std::string& e : messenger_->takeErrors()) {
    if (debug_) reportError("GL error: " + e);
    if (!glFailed_) firstGlError_ = e;
    glFailed_ = true;
  }
}

void Viewer::drawScene(const FrameTarget& target) {
  // A copy with the solo applied: the user's scene (and its unsaved mark) is left alone.
  const Scene scene = state_.drawnScene();
  const ViewOptions& view = state_.view;
  renderer_->setTermMask(view.terms);
  renderer_->setSurfaceView(view.normalsView ? SurfaceView::Normals : SurfaceView::Lit);
  if (view.compare) {
    // The divider is placed in window coordinates; the framebuffer may have more pixels.
    const int split = state_.splitPixel(target.width);
    renderer_->renderRegion(scene, target, view.compareLeft, {0, 0, split, target.height});
    renderer_->renderRegion(scene, target, view.compareRight,
                            {split, 0, target.width - split, target.height});
  } else {
    renderer_->render(scene, target);
  }
  // A combination first drawn after a --shaders edit that did not compile: shown like a reload's log.
  if (std::string log = renderer_->takeFallbackLog(); !log.empty()) stats_.shaderLog = std::move(log);
  updateProbe(scene, target);
  if (view.wireframe) overlays_->drawWireframe(scene, target, renderer_->mesh());
  if (view.normals) overlays_->drawNormals(scene, target, renderer_->mesh());
  if (view.lightMarkers) overlays_->drawLightMarkers(scene, target, state_.selectedLight());
  if (probeDisplay_.active) {
    // Arrows from the kept point: N, V, then each light's L (in its colour) and H or R.
    const ProbeResult& r = probeDisplay_.result;
    std::vector<ProbeArrow> arrows;
    arrows.push_back({glm::vec3(r.normal), glm::vec3(1.0f)});
    arrows.push_back(
        {glm::vec3(glm::normalize(probeDisplay_.eye - r.position)), glm::vec3(0.3f, 1.0f, 0.3f)});
    for (const LightContribution& c : r.lighting.lights) {
      glm::vec3 colour =
          glm::clamp(glm::vec3(scene.lights[static_cast<std::size_t>(c.index)].diffuse), 0.0f, 1.0f);
      if (glm::max(colour.x, glm::max(colour.y, colour.z)) < 0.05f) colour = glm::vec3(0.5f);
      arrows.push_back({glm::vec3(c.toLight), colour});
      arrows.push_back({glm::vec3(c.specularVector), glm::vec3(1.0f, 0.4f, 1.0f)});
    }
    overlays_->drawProbe(scene, target, glm::vec3(state_.probe()->position), arrows);
  }
}

void Viewer::saveScreenshot(const FrameTarget& target, const std::string& path, bool fromCommandLine) {
  try {
    if (fromCommandLine) {
      // The last frame of --frames K: the PNG is encoded and written while the window and the GL
      // context are torn down (runView waits for it and reports its error).
      commandLineScreenshot_ = std::async(std::launch::async, [image = readFramebuffer(target), path] {
        writePng(path, image);  // atomic: a failed write leaves no file
      });
      return;
    }
    writePng(path, readFramebuffer(target));  // atomic: a failed write leaves no file
    panel_->setScreenshotResult("screenshot saved: " + absolute(path), false);
  } catch (const std::exception& e) {
    if (fromCommandLine)
      screenshotError_ = e.what();
    else
      panel_->setScreenshotResult(e.what(), true);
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
  if (auto request = state_.takeProbeRequest()) pendingProbe_ = request;
  state_.animate(seconds);
  if (!mouseCaptured && (state_.overDivider(io.MousePos.x) ||
                         (state_.dragging() && state_.view.compare && state_.overDivider(state_.dividerX()))))
    ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
  if (state_.view.panelVisible) panel_->build(state_, stats_, probeDisplay_);
  panel_->drawSplitDecorations(state_, win.width, win.height);
  if (panel_->takeRecentChanged() && !recentPath_.empty())
    writeRecentFiles(recentPath_, state_.recentFiles());

  const FrameTarget target{0, fb.width, fb.height};
  drawScene(target);
  imgui_->render();
  if (state_.takeScreenshotRequest()) saveScreenshot(target, screenshotName(), false);
  if (fixedRun && lastFixedFrame && inv_.screenshot) saveScreenshot(target, *inv_.screenshot, true);
  const std::string title = state_.windowTitle();
  if (title != title_) window_.setTitle(title_ = title);
  checkGl("the viewer's frame");
  // The last frame of `--frames K` is not presented: the window closes right after it, so
  // nobody could see it, and on llvmpipe the present (MSAA resolve, copy to the X server) was
  // 30-40 ms of `view --frames 1 --screenshot`'s start-up. The screenshot has its pixels.
  if (!(fixedRun && lastFixedFrame)) window_.swapBuffers();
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
    if (state_.view.panelVisible) panel_->build(state_, stats_, probeDisplay_);
    ImGui::EndFrame();
  }
  int drawn = 0, settle = kSettleFrames;
  auto last = Clock::now();
  const bool watching = inv_.common.shaderDirectory.has_value();
  while (!state_.quitRequested()) {
    const Size fb = window_.framebufferSize();
    const bool minimised = fb.width <= 0 || fb.height <= 0;
    if (fixedRun || (!minimised && (settle > 0 || state_.needsRedraw()))) {
      window_.pollEvents();
    } else if (ImGui::GetIO().WantTextInput) {
      // While a text field is edited: its cursor blinks, slowly.
      window_.waitEvents(watching ? kShaderPollSeconds : 0.5);
    } else if (watching) {
      window_.waitEvents(kShaderPollSeconds);  // the shader directory is looked at while idle
    } else {
      window_.waitEvents();  // idle: no CPU until the next event
    }
    if (window_.closeRequested()) state_.requestQuit();
    pollShaders();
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
    if (events > 0 || state_.needsRedraw())
      settle = kSettleFrames;
    else if (settle > 0)
      --settle;
    state_.clearRedraw();
    if (fixedRun && drawn >= inv_.frames) break;
  }
  if (screenshotError_) {
    reportError(*screenshotError_);
    return 1;
  }
  // A GL error during the session makes the exit status 1 in every run, said once at the end
  // (in a debug run each was also reported as it came).
  if (glFailed_) {
    reportError("GL error during the session: " + firstGlError_);
    return 1;
  }
  return 0;
}

}  // namespace

int runView(const Invocation& inv) {
  try {
    if (inv.screenshot) refuseOutputOverInput(*inv.screenshot, inv.common);
    Scene scene = inv.common.scenePath ? loadSceneFile(*inv.common.scenePath) : defaultScene();
    applyOverrides(inv.common, scene);
    std::future<void> screenshot;
    int status = 0;
    {
      Viewer viewer(inv, std::move(scene));
      status = viewer.run();
      screenshot = viewer.takeCommandLineScreenshot();
    }  // the window and the GL context go while the screenshot is written
    if (screenshot.valid()) {
      try {
        screenshot.get();
      } catch (const std::exception& e) {
        reportError(e.what());
        return 1;
      }
    }
    return status;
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
