// File > Export animation's frames (app/state/animation_export.hpp): between the viewer's frames,
// as many of the export's frames as fit in a short budget (at least one), each drawn with the
// viewer's renderer into an offscreen target of the export's size and handed to the same
// AnimationExport `render --animate` uses (core/animation_export.hpp), so the window stays
// responsive and its progress bar moves. In the page the file is then a download (APNG only:
// core/gif_web.cpp).
#include <algorithm>
#include <chrono>
#include <exception>
#include <string>
#include <utility>

#include "app/loop/viewer_loop.hpp"
#include "app/state/messages.hpp"
#include "platform/user_files.hpp"

namespace eggshade {

void Viewer::stepAnimationExport() {
  const std::optional<AnimationExportJob::Order>& order = animationExport_.order();
  if (!order) {  // none, or cancelled: the frames drawn so far and their target are dropped
    exporting_.reset();
    exportTarget_.reset();
    return;
  }
  const AnimationExportSettings& settings = order->settings;
  try {
    if (!exporting_ || exportingGeneration_ != order->generation) {
      // The dialog checked the name (animationFileProblem): its extension is the format.
      const AnimationFormat format = animationFormatOf(settings.path).value_or(AnimationFormat::Gif);
      exporting_.emplace(order->scene, settings.kind, settings.frames, settings.fps, format);
      exportingGeneration_ = order->generation;
      exportTarget_.emplace(settings.width, settings.height, std::max(sceneSamples_, 1));
    }
    // Long enough for a few small frames, short enough that the window answers at once.
    constexpr auto kBudget = std::chrono::milliseconds(40);
    const Clock::time_point until = Clock::now() + kBudget;
    do {
      const FramePlan framePlan =
          planFrame(exporting_->nextScene(), order->view, settings.width, settings.height);
      renderer_->draw(framePlan, exportMeshes_, exportTarget_->target());
      exporting_->addFrame(exportTarget_->read());
    } while (!exporting_->complete() && Clock::now() < until);
    checkGl("export animation");
    // After offscreen draws and reads the window's back buffer may not keep its pixels (as
    // after the slice's): the next frame is drawn whole.
    swappedLast_ = true;
    animationExport_.progressed(exporting_->framesAdded());
    if (!exporting_->complete()) return;
    exporting_->write(settings.path);
    // Where the user finds it: the path, or in the page the download (platform/user_files.hpp).
    FileOutcome saved{std::string(tr("animation saved:")) + " " + handOverUserFile(settings.path) + " (" +
                      trCount(settings.frames, "%d frame", "%d frames") + ")"};
    state_.toasts.post(saved.message, ToastKind::Success);
    animationExport_.finished(std::move(saved));
  } catch (const std::exception& e) {
    // A failed encoding or write leaves no file (core/atomic_file.hpp), and says why.
    state_.toasts.post(e.what(), ToastKind::Error);
    animationExport_.finished({e.what(), true});
  }
  exporting_.reset();
  exportTarget_.reset();
  // The dialog's progress bar gives way to the outcome's lines, and Dear ImGui fits the dialog's
  // height to them a frame later: two more frames, as after an input.
  settle_ = kSettleFrames;
}
}  // namespace eggshade
