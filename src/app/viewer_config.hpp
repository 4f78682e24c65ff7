// Where the viewer keeps what it remembers between runs: ImGui's layout, the recent scene files
// and the UI scale, in $XDG_CONFIG_HOME/eggshade (or ~/.config/eggshade); nothing when neither
// is known.
#pragma once

#include <string>
#include <vector>

#include "app/viewer_state.hpp"  // kUiScales

namespace eggshade {

class ViewerConfig {
 public:
  // Finds (and creates) the directory; when it cannot, nothing is kept and nothing fails.
  ViewerConfig();
  // imgui.ini's path, empty when nothing is kept.
  const std::string& imguiIniPath() const { return iniPath_; }
  // Absolute paths only: a relative one (kept by an older version) named a file relative to
  // wherever that viewer was started, which is not known any more.
  std::vector<std::string> readRecentFiles() const;
  // Puts `newest` first in the list on disk, merged with what another viewer wrote there since
  // (app/recent_files.hpp), and returns the list to show. Best effort: a read-only configuration
  // directory must not disturb the viewer.
  std::vector<std::string> rememberRecentFile(const std::string& newest,
                                              const std::vector<std::string>& current) const;
  // The UI scale setting (settings.txt, "ui-scale=1.5"); 1 when none is kept.
  float readUiScale() const;
  void writeUiScale(float scale) const;

 private:
  std::string directory_, iniPath_, recentPath_, settingsPath_;
};

}  // namespace eggshade
