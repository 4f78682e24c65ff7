// eggshade in the browser: the desktop viewer (app/loop/viewer.cpp, through app/loop/viewer_session.hpp)
// on the page's canvas, stepped once per display frame by the browser instead of by a loop that
// sleeps; the page's address as its options, its title as the ready signal, the user's files, and
// hooks that scripts and the browser tests call (docs/browser.md).
#include <emscripten.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/page_options.hpp"
#include "app/loop/viewer_session.hpp"
#include "app/state/messages.hpp"
#include "app/state/viewer_state.hpp"
#include "app/web/page_files.hpp"
#include "app/web/page_keys.hpp"
#include "core/egg.hpp"
#include "core/file_input.hpp"
#include "core/frame_plan.hpp"
#include "core/json_text.hpp"
#include "core/scene_json.hpp"
#include "gl/frame_target.hpp"
#include "gl/lighting_variant.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/program.hpp"
#include "gl/renderer.hpp"
#include "gl/shader_library.hpp"
#include "platform/browser_fullscreen.hpp"
#include "platform/browser_page.hpp"
#include "platform/imgui_items.hpp"

namespace eggshade {

// The page's GLSL, WebGL 2's (src/app/web/web_page_dialect.cpp). The test page
// test-pages/glsl330.html links tests/web/glsl330_dialect.cpp instead, which says Core330: the
// browser tests check that it fails, i.e. that they would notice desktop GLSL in the page.
extern const GlslDialect kPageGlslDialect;

namespace {

// Where the page's files live (in memory): the scene files the user gives, and what is written
// for the user before it is downloaded. Their names are the files' own, as the viewer shows them.
constexpr const char* kFilesDirectory = "/files";

class WebPage {
 public:
  explicit WebPage(const PageOptions& options) : options_(options), session_(start(options_)) {
    const Size size = session_.framebufferSize();
    browser::resizeCanvas(size.width, size.height);  // the CSS size: one canvas pixel per device pixel
    // The renderer's own checks of the size and the samples, with the command line's messages:
    // the canvas would quietly be smaller than asked, and the browser chooses its MSAA itself.
    static_cast<void>(OffscreenTarget(size.width, size.height, options_.common.samples.value_or(1)));
    // A lesson's link: the lesson opens with the link's scene and the view's changes over its own.
    ViewerState& state = session_.state();
    if (options_.lesson > 0) {
      if (options_.sceneGiven) state.adoptLessonScene(options_.scene);
      applyGivenComparison(options_, state.view.comparison);
    }
    followed_ = followedState(state);
    session_.state().view.panelVisible = options_.panel;
    collectImGuiItems();  // for eggshade_panel_items()
    browser::acceptUserFiles();
    browser::acceptTouch();
    browser::watchContextLoss();
    browser::guardPresentationKeys();  // F11 is presentation mode's, not the browser's own
    // Nor are Ctrl+S, Ctrl+O, Ctrl+= and F12 the browser's (its Save page, zoom, DevTools).
    browser::guardShortcutKeys(pageShortcutChords());
    browser::onWindowResize([this] { refit(); });
  }

  // One display frame: what `eggshade view`'s loop does after its wait, when its wait would be over.
  bool frame() {
    // A chosen or dropped file is a request the panel carries out in its next frame (as a drop
    // on the desktop's window, which is an input event there): that frame is due at once, and
    // two more after it, as after input, for Dear ImGui to lay out what the open changed in the
    // panel (its Scene section's line; the panel's scrolling follows a frame later).
    if (browser::contextLost()) {  // nothing to draw with until the browser gives it back
      contextWasLost_ = true;
      return true;
    }
    if (std::exchange(contextWasLost_, false)) restartAfterContextLoss();
    if (const std::optional<std::string> opened = browser::takeOpenedFile()) {
      open(*opened);
      framesAfterOpen_ = 3;
    }
    const bool opening = framesAfterOpen_ > 0;
    const double now = emscripten_get_now();
    const ViewerSession::Wait wait = session_.nextWait();
    const bool timed = framesToTime_ > 0;
    const bool due =
        timed || opening || wait.kind == ViewerSession::Wait::Kind::None || session_.hasEvents() ||
        (wait.kind == ViewerSession::Wait::Kind::Timeout && now - lastStep_ >= 1000 * wait.seconds);
    followState(now);
    if (!due) return true;
    lastStep_ = now;
    const long drawnBefore = session_.framesDrawn();
    session_.step(timed || opening);
    if (opening) --framesAfterOpen_;
    if (timed && session_.framesDrawn() > drawnBefore) {
      // As `eggshade bench`, a frame's time includes its completion. WebGL's glFinish returns
      // before the GPU process has drawn; reading a pixel of the canvas back waits for it.
      Renderer::finishByReadBack(FrameTarget{});
      frameMs_.push_back(emscripten_get_now() - now);
      frameKinds_.push_back(session_.lastFrame().kind);
      if (--framesToTime_ == 0) session_.setBenchFrames(ViewerSession::BenchFrames::None);
    }
    if (session_.glFailed() && browser::contextLost()) {
      contextWasLost_ = true;  // not the viewer's error: the context went while the frame drew
      return true;
    }
    if (session_.glFailed())
      throw std::runtime_error("GL error in the viewer's frame (the console has glGetError()'s code)");
    if (!ready_ && session_.framesDrawn() > 0) {
      ready_ = true;
      browser::showStatus("", false);
      browser::setTitle("eggshade");  // the contract's ready signal, which the browser tests wait for
      browser::showShareButton(tr("copy link"));
      browser::showPanelButton(tr("Panel"));
    }
    return true;
  }

  // The address follows the scene, the lesson and the view, half a second after the last change
  // (history.replaceState: a reload opens what the user had; docs/browser.md "Links"); the
  // title and leaving the page say when the scene has unsaved edits, as the desktop's quit does.
  void followState(double now) {
    const ViewerState& state = session_.state();
    if (!ready_) return;
    // A phone's panel sheet covers the canvas's bottom half: the buttons stand above it.
    if (const bool sheet = state.panelMode() == ViewerState::PanelMode::Sheet; sheet != buttonsAboveSheet_) {
      buttonsAboveSheet_ = sheet;
      browser::liftCanvasButtons(sheet);
    }
    const bool unsaved = state.unsaved();
    if (unsaved != titledUnsaved_) {
      titledUnsaved_ = unsaved;
      browser::setTitle(unsaved ? "eggshade *" : "eggshade");
      browser::askBeforeLeaving(unsaved);
    }
    FollowedState current = followedState(state);
    if (!(current == followed_)) {
      followed_ = std::move(current);
      changedAt_ = now;
    }
    if (changedAt_ && now - *changedAt_ >= kFollowDelayMs) {
      changedAt_.reset();
      browser::replaceAddress(pageLink(browser::pageAddress(), state.scene, linkView(state),
                                       pageOwnParameters(browser::locationSearch())));
    }
  }

  // What the address says of the state.
  struct FollowedState {
    Scene scene;
    ComparisonOptions comparison;
    Language language = Language::English;
    int lesson = -1;
    bool operator==(const FollowedState&) const = default;
  };
  static FollowedState followedState(const ViewerState& state) {
    return {state.scene, state.view.comparison, state.view.language, state.lesson()};
  }

  void copyLink() { sharePageLink(session_.state()); }
  // The canvas's panel button: what H does (a folded panel opens, an opened one folds again in a
  // small window, a whole one hides, a hidden one shows), for a touch screen, which has no H.
  void togglePanel() {
    session_.state().run(Action::Panel);
    framesAfterOpen_ = 3;  // drawn at once, as a chosen file is, with the frames ImGui lays out in
  }

  // The next `count` frames are drawn whether or not anything changed, and timed; `frames` says
  // what they do (ViewerSession::BenchFrames: 0 nothing more, 1 an orbit dragged, 2 the orbit drawn
  // full, 3 a hover on the panel).
  void timeFrames(int count, int frames, bool phases) {
    frameMs_.clear();
    frameKinds_.clear();
    framesToTime_ = std::max(0, count);
    using Bench = ViewerSession::BenchFrames;
    const Bench bench = frames == 1   ? Bench::Orbit
                        : frames == 2 ? Bench::OrbitFull
                        : frames == 3 ? Bench::PanelOnly
                                      : Bench::None;
    session_.setBenchFrames(framesToTime_ > 0 ? bench : Bench::None);
    // Each phase's time, the GPU's too (frameStats' "phases"): a glFinish after each phase, which
    // makes the frames slower (the frame times are measured without).
    if (phases) session_.startPhaseTimings();
    phases_ = phases;
  }

  std::string frameStats() {
    nlohmann::ordered_json out;
    std::vector<double> sorted = frameMs_;
    std::sort(sorted.begin(), sorted.end());
    auto quantile = [&](double q) {
      return sorted.empty() ? 0.0
                            : sorted[std::min(sorted.size() - 1,
                                              static_cast<std::size_t>(q * (sorted.size() - 1) + 0.5))];
    };
    const ViewerState& state = session_.state();
    const Size size = session_.framebufferSize();
    out["drawn"] = session_.framesDrawn();  // since the page opened
    out["frames"] = frameMs_.size();
    out["pending"] = framesToTime_;
    out["width"] = size.width;
    out["height"] = size.height;
    out["samples"] = options_.common.samples.value_or(kDefaultSamples);
    out["subdivisions"] = state.scene.subdivisions;
    out["shading"] = toString(state.scene.shading);
    out["layout"] = toString(state.view.comparison.layout);
    out["left"] = toString(state.view.comparison.left);
    out["right"] = toString(state.view.comparison.right);
    out["panel"] = state.view.panelVisible;
    out["panel_mode"] = ViewerState::panelModeName(state.panelMode());
    out["presenting"] = state.presenting();  // presentation mode, its lesson and step (0-based; -1: none)
    out["lesson"] = state.lesson();
    out["step"] = state.step();
    out["triangles"] = eggTriangleCount(state.scene.subdivisions);
    out["ms_median"] = quantile(0.5);
    out["ms_p95"] = quantile(0.95);
    // The timed frames by kind: interactive (reduced while the input streams), refined, full,
    // panel-only (docs/performance.md "Progressive frames").
    nlohmann::ordered_json kinds = nlohmann::ordered_json::object();
    for (const char* kind : {"full", "interactive", "refined", "panel-only"}) {
      std::vector<double> ms;
      for (std::size_t k = 0; k < frameMs_.size(); ++k)
        if (frameKinds_[k] == kind) ms.push_back(frameMs_[k]);
      std::sort(ms.begin(), ms.end());
      kinds[kind] = {
          {"frames", ms.size()},
          {"ms_median", ms.empty() ? 0.0 : ms[ms.size() / 2]},
          {"ms_p95",
           ms.empty() ? 0.0 : ms[std::min(ms.size() - 1, std::size_t(0.95 * (ms.size() - 1) + 0.5))]}};
    }
    out["kinds"] = kinds;
    if (!frameMs_.empty() && phases_) out["phases"] = nlohmann::ordered_json::parse(session_.phaseTimings());
    const ViewerSession::FrameReport last = session_.lastFrame();
    out["last_frame"] = {{"kind", last.kind},
                         {"scene_full", last.sceneFull},
                         {"scene_scale", last.sceneScale},
                         {"cost_ms", last.costMs},
                         {"level", last.level},
                         {"present", last.regions ? "regions" : "swap"}};
    out["renderer"] = glRendererString();
    out["scene"] = nlohmann::ordered_json::parse(sceneToJson(state.scene));
    out["scene_file"] = state.scenePath();
    out["unsaved"] = state.unsaved();
    out["notice"] = state.notice();
    // What the panel's menus and dialog say: the step Edit > Undo takes back, whether the
    // unsaved-changes dialog is asking, and the toasts shown.
    out["undo"] = state.history().canUndo() ? state.history().undoName() : "";
    out["dialog"] = state.unsavedDialog().has_value();
    out["toasts"] = nlohmann::ordered_json::array();
    for (const Toasts::Toast& toast : state.toasts.shown()) out["toasts"].push_back(toast.text);
    return jsonText(out);
  }

 private:
  // The GL context is back after a loss (webglcontextlost): every GL object of the old one is
  // gone, so the viewer is made again over the same scene and view, and draws its frame.
  void restartAfterContextLoss() {
    browser::forgetGlObjects();  // deleting the old objects is then a no-op, not a WebGL error
    session_.restart(std::make_unique<PageFiles>());
    collectImGuiItems();  // the new ImGui context's
    std::printf("eggshade: the WebGL context was lost and is back: the viewer was made again\n");
  }

  // The viewer as `eggshade view` with the address's options would open it, on a canvas of the
  // address's size or filling the window.
  static ViewerSession start(const PageOptions& options) {
    Invocation view;
    view.command = Command::View;
    view.common = options.common;
    view.lesson = options.lesson;
    view.language = options.language;
    view.progressive = options.progressive;
    const browser::PixelSize fitted = browser::windowPixelSize();
    if (!options.widthGiven) view.common.width = fitted.width;
    if (!options.heightGiven) view.common.height = fitted.height;
    return ViewerSession(std::move(view), options.scene, kPageGlslDialect, std::make_unique<PageFiles>());
  }

  // Without ?width / ?height the canvas follows the browser window.
  void refit() {
    if (options_.widthGiven && options_.heightGiven) return;
    const browser::PixelSize fitted = browser::windowPixelSize();
    const Size now = session_.framebufferSize();
    const int width = options_.widthGiven ? now.width : fitted.width;
    const int height = options_.heightGiven ? now.height : fitted.height;
    if (width != now.width || height != now.height) browser::resizeCanvas(width, height);
  }

  // A scene file the user chose or dropped (written under its name in the working directory):
  // opened as the viewer's Open does, through the unsaved-changes dialog when the scene has
  // unsaved changes; the outcome is the panel's (its Scene section and a toast, which shows with
  // the panel hidden too). The file stays until the next one of that name: the dialog may wait.
  void open(const std::string& name) { session_.state().requestOpen(name); }

  PageOptions options_;
  ViewerSession session_;
  bool ready_ = false;
  static constexpr double kFollowDelayMs = 500;
  FollowedState followed_;
  std::optional<double> changedAt_;  // when the state last changed and the address does not say so yet
  bool titledUnsaved_ = false;
  bool buttonsAboveSheet_ = false;  // the canvas's buttons stand above the panel's sheet
  double lastStep_ = 0;
  int framesToTime_ = 0;
  int framesAfterOpen_ = 0;      // frames still drawn for a file just chosen or dropped
  bool contextWasLost_ = false;  // the GL context was lost: it is made again when it is back
  std::vector<double> frameMs_;
  std::vector<std::string> frameKinds_;  // each timed frame's (ViewerSession::FrameReport::kind)
  bool phases_ = false;                  // the timed frames' phases are timed too
};

WebPage* page = nullptr;

// The command line's "eggshade: error: …" line, as the page's title, its status line and stderr
// (the browser's console).
// `offerDefaults`: the address was at fault; a link under the error opens the page without it.
void fail(const std::string& text, bool offerDefaults) {
  const std::string line = "eggshade: error: " + text.substr(0, text.find('\n'));
  browser::setTitle(line);
  browser::showStatus(line, true);
  if (offerDefaults) browser::offerDefaults(browser::pageAddress());
  std::fprintf(stderr, "eggshade: error: %s\n", text.c_str());
}

}  // namespace
}  // namespace eggshade

// For measuring from the browser's console or the DevTools protocol (make bench-web does): draws
// the next `count` frames, each timed up to its completion (a pixel read back), like `eggshade
// bench` (`frames`: what they do, 0 nothing more, 1 an orbit dragged, 2 the orbit drawn full, 3
// a hover on the panel; `phases`: each phase timed too, GPU included); eggshade_frame_stats() then returns
// their median and p95 as JSON, with the page's state.
extern "C" EMSCRIPTEN_KEEPALIVE void eggshade_time_frames(int count, int frames, int phases) {
  if (eggshade::page) eggshade::page->timeFrames(count, frames, phases != 0);
}
// The canvas's panel button (platform/browser_shell.html).
extern "C" EMSCRIPTEN_KEEPALIVE void eggshade_toggle_panel() {
  if (eggshade::page) eggshade::page->togglePanel();
}
// The canvas's "copy link" button (platform/browser_shell.html).
extern "C" EMSCRIPTEN_KEEPALIVE void eggshade_copy_link() {
  if (eggshade::page) eggshade::page->copyLink();
}
extern "C" EMSCRIPTEN_KEEPALIVE const char* eggshade_frame_stats() {
  static std::string stats;
  stats = eggshade::page ? eggshade::page->frameStats() : "{}";
  return stats.c_str();
}

// The panel's widgets in the last frame drawn, with their labels and rectangles in canvas pixels
// (platform/imgui_items.hpp): how a script or a test finds what to click.
extern "C" EMSCRIPTEN_KEEPALIVE const char* eggshade_panel_items() {
  static std::string items;
  items = eggshade::page ? eggshade::jsonText(eggshade::imGuiItemsJson()) : "[]";
  return items.c_str();
}

// The layout log the viewer writes where EGGSHADE_LAYOUT_LOG says (docs/development.md "Tests"),
// as the last frame left it, in the page's file system: where a test finds the light markers.
// Empty when the variable is not set or nothing was written yet.
extern "C" EMSCRIPTEN_KEEPALIVE const char* eggshade_layout() {
  static std::string text;
  text.clear();
  if (const char* path = std::getenv("EGGSHADE_LAYOUT_LOG")) try {
      text = eggshade::readRegularFile(path, 1 << 20, "the layout log is over 1 MiB");
    } catch (const std::exception&) {
      // not written yet: empty
    }
  return text.c_str();
}

// Compiles every shader stage under shaders/ (the embedded copies, in the page's dialect, with
// the default scene's lighting defines) and returns {"stages":N,"failed":[{"file":…,"log":…}]}:
// the browser tests check that every one compiles for WebGL 2, the ones the page has not drawn
// with yet included.
extern "C" EMSCRIPTEN_KEEPALIVE const char* eggshade_check_shaders() {
  using namespace eggshade;
  static std::string report;
  nlohmann::ordered_json out;
  if (!page) return "{\"error\":\"the page did not start\"}";
  const ShaderLibrary library = ShaderLibrary().withDialect(kPageGlslDialect);
  const std::string defines =
      lightingVariant(planFrame(defaultScene(), FrameOptions{}, 1, 1).lighting).defines();
  nlohmann::ordered_json failed = nlohmann::ordered_json::array();
  int stages = 0;
  for (const ShaderFile& file : embeddedShaders()) {
    const std::string name = file.name;
    const bool vertex = name.size() > 5 && name.compare(name.size() - 5, 5, ".vert") == 0;
    const bool fragment = name.size() > 5 && name.compare(name.size() - 5, 5, ".frag") == 0;
    if (!vertex && !fragment) continue;
    ++stages;
    const std::string log = stageCompileError(library, name, vertex, defines);
    if (!log.empty()) failed.push_back({{"file", name}, {"log", log}});
  }
  out["stages"] = stages;
  out["failed"] = failed;
  report = jsonText(out);
  return report.c_str();
}

int main() {
  using namespace eggshade;
  try {
    PageOptions options = parsePageAddress(browser::locationSearch(), browser::locationHash());
    // No ?lang=: the browser's language, where the interface speaks it (docs/browser.md).
    if (const std::optional<Language> spoken = firstSpokenLanguage(browser::languages());
        spoken && !options.languageGiven)
      options.language = languageCode(*spoken);
    if (!options.ignored.empty()) browser::warnOnConsole(options.ignored);
    // Emscripten's file system starts with a umask of 0777: every file written (a saved scene, a
    // screenshot) would have no permissions, and reading it back for the download would fail.
    umask(022);
    std::error_code ignored;  // chdir below says when the directory is not there
    std::filesystem::create_directories(kFilesDirectory, ignored);
    if (chdir(kFilesDirectory) != 0)
      throw std::runtime_error("the page's file system has no " + std::string(kFilesDirectory));
    // Nothing is kept between visits: no configuration directory (ImGui's layout, recent files).
    unsetenv("XDG_CONFIG_HOME");
    unsetenv("HOME");
    page = new WebPage(options);  // lives as long as the page
  } catch (const std::exception& e) {
    // Before the first frame: the address's options, or the GL's limits on them.
    fail(pageWording(e.what()), true);
    return 0;
  }
  browser::runFrameLoop([] {
    try {
      return page->frame();
    } catch (const std::exception& e) {
      fail(e.what(), false);
      return false;
    }
  });
  return 0;
}
