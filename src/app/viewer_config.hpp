// Where the viewer keeps what it remembers between runs: ImGui's layout and the recent scene
// files, in $XDG_CONFIG_HOME/eggshade (or ~/.config/eggshade); nothing when neither is known.
#pragma once

#include <string>
#include <vector>

namespace eggshade {

class ViewerConfig {
 public:
  // Finds (and creates) the directory; when it cannot, nothing is kept and nothing fails.
  ViewerConfig();
  // imgui.ini's path, empty when nothing is kept.
  const std::string& imguiIniPath() const { return iniPath_; }
  std::vector<std::string> readRecentFiles() const;
  // Best effort: a read-only configuration directory must not disturb the viewer.
  void writeRecentFiles(const std::vector<std::string>& files) const;

 private:
  std::string directory_, iniPath_, recentPath_;
};

}  // namespace eggshade
