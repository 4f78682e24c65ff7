// What a frame of `eggshade view` writes out (app/loop/viewer_loop.hpp): screenshots (F12 and
// --screenshot) and the layout log (EGGSHADE_LAYOUT_LOG) the window tests read.
#include <filesystem>
#include <stdexcept>

#include "app/loop/viewer_loop.hpp"
#include "app/state/messages.hpp"

namespace eggshade {
namespace {

namespace fs = std::filesystem;

// eggshade-YYYYmmdd-HHMMSS.png in the working directory, with -2, -3… if taken. A name that
// cannot be looked at (a symbolic link loop, an unsearchable directory) is an error of this save,
// which the caller's toast reports: the viewer goes on (docs/robustness.md).
std::string screenshotName() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  std::string name = std::string("eggshade-") + stamp + ".png";
  std::error_code error;
  for (int k = 2; fs::exists(name, error); ++k)
    name = std::string("eggshade-") + stamp + "-" + std::to_string(k) + ".png";
  if (error) throw std::runtime_error(name + ": cannot be looked at: " + error.message());
  return name;
}

std::string absolute(const std::string& path) {
  std::error_code error;
  const fs::path p = fs::absolute(path, error);
  return error ? path : p.string();
}

}  // namespace

void Viewer::writeLayout(const FramePlan& plan, const Size& window,
                         const std::vector<CanvasText>& canvasTexts) {
  if (layoutLogPath_.empty()) return;
  ScreenLayout layout = screenLayout(plan, window.width, window.height);
  layout.canvasTexts = canvasTexts;
  layout.panel = panel_->panelRect();
  layout.probeWindow = panel_->probeWindowRect();
  layout.dialog = panel_->dialogRect();
  layout.widgets = panel_->widgets();
  layout.untranslated = untranslated();
  for (const Toasts::Toast& t : state_.toasts.shown()) layout.toasts.push_back(t.text);
  layout.overflow = panel_->overflow();
  layout.uiScale = imguiPlatform_->userScale();
  // The scene area: what the regions' viewports cover together.
  int x0 = plan.width, y0 = plan.height, x1 = 0, y1 = 0;
  for (const ViewRegion& r : plan.regions) {
    x0 = std::min(x0, r.viewport.x), y0 = std::min(y0, r.viewport.y);
    x1 = std::max(x1, r.viewport.x + r.viewport.width), y1 = std::max(y1, r.viewport.y + r.viewport.height);
  }
  if (x1 > x0 && y1 > y0) {
    const double sx = double(window.width) / plan.width, sy = double(window.height) / plan.height;
    layout.sceneArea = ScreenRect{x0 * sx, y0 * sy, (x1 - x0) * sx, (y1 - y0) * sy};
  }
  layout.difference = stats_.difference;
  layout.lights = state_.scene.lights;
  layout.camera = state_.drawnScene().camera;
  layout.sceneFull = drawnQuality_.full();
  layout.sceneScale = drawnQuality_.scale;
  if (state_.view.lightMarkers) {
    const double sx = double(window.width) / plan.width, sy = double(window.height) / plan.height;
    for (const MarkerSpot& m : markerSpots(plan))
      layout.markers.push_back({m.light, m.centre.x * sx, m.centre.y * sy});
    for (const LightArrow& a : lightArrows(plan, 0))
      layout.arrows.push_back(
          {plan.lighting.lights[a.lit].sceneIndex, a.tip.x * sx, a.tip.y * sy, a.direction.x, a.direction.y});
  }
  std::string json = layoutJson(layout);
  if (json == lastLayout_) return;
  try {
    writeFileAtomically(layoutLogPath_, json + "\n");
    lastLayout_ = std::move(json);
  } catch (const std::exception& e) {
    const std::string message = std::string("EGGSHADE_LAYOUT_LOG: ") + e.what() + "; the layout log is off";
    reportWarning(message);
    state_.setNotice(message);
    layoutLogPath_.clear();
  }
}

void Viewer::saveScreenshot(const FrameTarget& target, const std::string& chosenPath, bool fromCommandLine) {
  try {
    const std::string path = chosenPath.empty() ? screenshotName() : chosenPath;
    if (fromCommandLine) {
      // The last frame of --frames K: the PNG is encoded and written while the window and the GL
      // context are torn down (runView waits for it and reports its error).
      commandLineScreenshot_ = std::async(std::launch::async, [image = readFramebuffer(target), path] {
        writePng(path, image);  // atomic: a failed write leaves no file
      });
      return;
    }
    writePng(path, readFramebuffer(target));  // atomic: a failed write leaves no file
    const std::string saved = std::string(tr("screenshot saved:")) + " " + handOverUserFile(absolute(path));
    panel_->setScreenshotResult(saved, false);
    state_.toasts.post(saved, ToastKind::Success);
  } catch (const std::exception& e) {
    if (fromCommandLine) {
      screenshotError_ = e.what();
    } else {
      panel_->setScreenshotResult(e.what(), true);
      state_.toasts.post(e.what(), ToastKind::Error);
    }
  }
}

}  // namespace eggshade
