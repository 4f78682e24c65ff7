// eggshade in the browser (phase 1: the egg without the panel): the address's options, the
// renderer drawing into an offscreen target copied to the canvas, G / P / F to switch shading.
// The browser calls frame() once per display frame; nothing is drawn unless something changed.
#include <GLFW/glfw3.h>
#include <emscripten.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/page_options.hpp"
#include "core/egg.hpp"
#include "core/frame_plan.hpp"
#include "gl/debug.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/renderer.hpp"
#include "platform/browser_window.hpp"

namespace eggshade {

// The page's GLSL, WebGL 2's (src/app/web_page_dialect.cpp). The test page
// test-pages/glsl330.html links tests/web/glsl330_dialect.cpp instead, which says Core330: the
// browser tests check that it fails, i.e. that they would notice desktop GLSL in the page.
extern const GlslDialect kPageGlslDialect;

namespace {

constexpr int kDefaultSamples = 4;  // as `eggshade render`: 4, or the most the GL has

class WebPage {
 public:
  explicit WebPage(PageOptions options) : options_(std::move(options)), scene_(options_.scene) {
    const browser::PixelSize fitted = browser::windowPixelSize();
    window_.emplace(options_.widthGiven ? options_.common.width : fitted.width,
                    options_.heightGiven ? options_.common.height : fitted.height, "eggshade (loading)");
    if (!loadGlFunctions(nullptr)) throw std::runtime_error("the canvas's context is not WebGL 2");
    messenger_.emplace();
    const FramebufferLimits limits = queryFramebufferLimits();
    samples_ = options_.common.samples.value_or(std::min(kDefaultSamples, std::max(limits.maxSamples, 1)));
    renderer_.emplace(ShaderLibrary().withDialect(kPageGlslDialect));
    makeTarget();
    window_->onKey([this](int key, int mods) { onKey(key, mods); });
    window_->onWindowResize([this] { refit(); });
  }

  // One display frame: draws when something changed. False stops the loop (after an error).
  bool frame() {
    if (!failure_.empty()) throw std::runtime_error(failure_);
    if (!dirty_ && framesToTime_ == 0) return true;
    const bool timed = framesToTime_ > 0;
    const double start = emscripten_get_now();
    FrameOptions view;
    view.terms = options_.common.termMask;
    const FramePlan plan = planFrame(scene_, view, target_->width(), target_->height());
    renderer_->draw(plan, meshes_, target_->target());
    target_->blitTo(0);
    if (timed) {
      // As `eggshade bench`, a frame's time includes its completion. WebGL's glFinish returns
      // before the GPU process has drawn; reading a pixel back waits for it.
      std::uint8_t pixel[4];
      glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
      glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
      frameMs_.push_back(emscripten_get_now() - start);
      --framesToTime_;
    }
    messenger_->checkErrors("frame");
    const std::vector<std::string> errors = messenger_->takeErrors();
    if (!errors.empty()) throw std::runtime_error("GL error: " + errors.front());
    dirty_ = false;
    ++framesDrawn_;
    if (!ready_) {
      ready_ = true;
      browser::showStatus("", false);
      browser::setTitle("eggshade");  // what the browser tests wait for
    }
    return true;
  }

  // The next `count` frames are drawn and timed (eggshade_time_frames).
  void timeFrames(int count) {
    frameMs_.clear();
    framesToTime_ = std::max(0, count);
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
    out["drawn"] = framesDrawn_;  // since the page opened
    out["frames"] = frameMs_.size();
    out["pending"] = framesToTime_;
    out["width"] = target_->width();
    out["height"] = target_->height();
    out["samples"] = target_->samples();
    out["subdivisions"] = scene_.subdivisions;
    out["shading"] = toString(scene_.shading);
    out["triangles"] = meshes_.get(scene_.subdivisions).triangleCount();
    out["ms_median"] = quantile(0.5);
    out["ms_p95"] = quantile(0.95);
    out["renderer"] = glRendererString();
    return out.dump();
  }

 private:
  void makeTarget() {
    target_.reset();  // the old one's memory first
    target_.emplace(window_->width(), window_->height(), samples_);
    dirty_ = true;
  }

  // Without ?width / ?height the canvas follows the browser window.
  void refit() {
    if (options_.widthGiven && options_.heightGiven) return;
    const browser::PixelSize fitted = browser::windowPixelSize();
    const int width = options_.widthGiven ? window_->width() : fitted.width;
    const int height = options_.heightGiven ? window_->height() : fitted.height;
    if (width == window_->width() && height == window_->height()) return;
    try {
      window_->resize(width, height);
      makeTarget();
    } catch (const std::exception& e) {
      failure_ = e.what();  // reported by the next frame, as the frame loop's own errors are
    }
  }

  // The desktop viewer's shading keys (README, "The viewer").
  void onKey(int key, int mods) {
    if (mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER)) return;  // the browser's shortcuts
    const Shading before = scene_.shading;
    if (key == GLFW_KEY_G) scene_.shading = Shading::Gouraud;
    if (key == GLFW_KEY_P) scene_.shading = Shading::Phong;
    if (key == GLFW_KEY_F) scene_.shading = Shading::Flat;
    dirty_ = dirty_ || scene_.shading != before;
  }

  PageOptions options_;
  Scene scene_;
  int samples_ = 1;
  // Destroyed in reverse order: every GL object before the window and its context.
  std::optional<browser::Window> window_;
  std::optional<GlDebugMessenger> messenger_;
  EggMeshCache meshes_;
  std::optional<Renderer> renderer_;
  std::optional<OffscreenTarget> target_;
  bool dirty_ = true, ready_ = false;
  std::string failure_;  // from an event handler, for the next frame to report
  int framesToTime_ = 0;
  long framesDrawn_ = 0;
  std::vector<double> frameMs_;
};

WebPage* page = nullptr;

// The command line's "eggshade: error: …" line, as the page's title, its status line and stderr
// (the browser's console).
void fail(const std::string& text) {
  const std::string line = "eggshade: error: " + text.substr(0, text.find('\n'));
  browser::setTitle(line);
  browser::showStatus(line, true);
  std::fprintf(stderr, "eggshade: error: %s\n", text.c_str());
}

}  // namespace
}  // namespace eggshade

// For measuring from the browser's console or the DevTools protocol (make bench-web does): draws
// the next `count` frames, each timed up to its completion (a pixel read back), like `eggshade
// bench`; eggshade_frame_stats() then returns their median and p95 as JSON.
extern "C" EMSCRIPTEN_KEEPALIVE void eggshade_time_frames(int count) {
  if (eggshade::page) eggshade::page->timeFrames(count);
}
extern "C" EMSCRIPTEN_KEEPALIVE const char* eggshade_frame_stats() {
  static std::string stats;
  stats = eggshade::page ? eggshade::page->frameStats() : "{}";
  return stats.c_str();
}

// Compiles every shader stage under shaders/ (the embedded copies, in the page's dialect, with
// the default scene's lighting defines) and returns {"stages":N,"failed":[{"file":…,"log":…}]}:
// the page draws only the egg's programs, the browser tests check the others (the viewer's
// overlays, the probe) compile for WebGL 2 too.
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
    std::string log;
    try {
      const std::string text = library.resolve(name, defines).text;
      const GLuint shader = glCreateShader(vertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER);
      const char* source = text.c_str();
      glShaderSource(shader, 1, &source, nullptr);
      glCompileShader(shader);
      GLint ok = GL_FALSE, length = 0;
      glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
      glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
      if (!ok) {
        log.resize(static_cast<std::size_t>(std::max(length, 1)));
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        log = log.c_str();
        if (log.empty()) log = "compile error (no log)";
      }
      glDeleteShader(shader);
    } catch (const std::exception& e) {
      log = e.what();
    }
    if (!log.empty()) failed.push_back({{"file", name}, {"log", log}});
  }
  out["stages"] = stages;
  out["failed"] = failed;
  report = out.dump();
  return report.c_str();
}

int main() {
  using namespace eggshade;
  try {
    PageOptions options = parsePageAddress(browser::locationSearch(), browser::locationHash());
    page = new WebPage(std::move(options));  // lives as long as the page
  } catch (const std::exception& e) {
    fail(e.what());
    return 0;
  }
  browser::runFrameLoop([] {
    try {
      return page->frame();
    } catch (const std::exception& e) {
      fail(e.what());
      return false;
    }
  });
  return 0;
}
