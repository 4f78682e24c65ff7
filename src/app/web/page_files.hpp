// The page's scene files (app/file_actions.hpp): the browser's file chooser opens one (or a file
// dropped on the page: app/web_main.cpp), a save is a download, and "copy link" shares a link
// that carries the scene, the lesson and the view (#scenez=). Built for the browser only
// (cmake/Web.cmake).
#pragma once

#include <string>

#include "app/cli/page_options.hpp"
#include "app/state/file_actions.hpp"

namespace eggshade {

// What a link to the page in `state` carries besides the scene: the lesson open, the view, and
// the view's baseline (the lesson's own when one is open).
LinkView linkView(const ViewerState& state);
// "copy link" (the panel's button, the canvas's): the link on the clipboard and under the canvas.
void sharePageLink(const ViewerState& state);

class PageFiles final : public FileActions {
 public:
  std::string write(const std::string& path, const Scene& scene) override;
  std::string shownName(const std::string& path) const override;
  bool paths() const override { return false; }
  void chooseFileToOpen() override;
  bool quits() const override { return false; }
  bool canShare() const override { return true; }
  std::string share(const ViewerState& state) override;
};

}  // namespace eggshade
