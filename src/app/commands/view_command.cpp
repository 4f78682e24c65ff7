// `eggshade view`: the command around the viewer (app/loop): its outputs checked against its
// inputs, the scene file read (a person gets the defaults and the error shown when it cannot be),
// the viewer run, and the --screenshot written once the window is gone.
#include <exception>
#include <future>
#include <optional>
#include <string>
#include <utility>

#include "app/commands/commands.hpp"
#include "app/loop/viewer_loop.hpp"
#include "app/state/errors.hpp"
#include "app/state/messages.hpp"
#include "core/scene_json.hpp"
#include "platform/glfw_window.hpp"

namespace eggshade {

int runView(const Invocation& inv) {
  try {
    if (inv.screenshot) refuseOutputOverInput(*inv.screenshot, inv.common);
    if (inv.timings) refuseOutputOverInput(*inv.timings, inv.common);
    // A scene file that cannot be opened: scripted use (--frames) fails; a person, perhaps started
    // from a launcher or a file manager with no terminal to read, gets the viewer on the defaults
    // with the error shown in it until dismissed (and on stderr too).
    std::optional<std::string> sceneError;
    Scene scene = defaultScene();
    Invocation started = inv;
    try {
      if (inv.common.scenePath) scene = loadSceneFile(*inv.common.scenePath);
    } catch (const std::exception& e) {
      if (inv.frames > 0) throw;
      reportError(e.what());
      sceneError = std::string("eggshade: error: ") + e.what() + " - " +
                   tr("the built-in default scene is shown instead (Esc closes this)");
      started.common.scenePath.reset();
    }
    applyOverrides(inv.common, scene);
    applyEquationOption(inv.common, scene);  // a bad --equation file is a command-line mistake
    std::future<void> screenshot;
    int status = 0;
    {
      Viewer viewer(started, std::move(scene));
      if (sceneError) viewer.state().toasts.postLasting(*sceneError, ToastKind::Error);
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
