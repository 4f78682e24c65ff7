// The page's scene files (app/file_actions.hpp): the browser's file chooser opens one (or a file
// dropped on the page: app/web_main.cpp), a save is a download, and "copy link" shares a link
// that carries the scene and the view (#scene=). Built for the browser only (cmake/Web.cmake).
#pragma once

#include <string>

#include "app/state/file_actions.hpp"

namespace eggshade {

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
