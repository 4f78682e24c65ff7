// Where the viewer keeps what it remembers between runs: ImGui's layout, the recent scene files
// and the UI scale, in $XDG_CONFIG_HOME/eggshade (or ~/.config/eggshade); nothing when neither
// is known.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/state/viewer_state.hpp"  // kUiScales

namespace eggshade {

// imgui.ini's text with only the sections "[Window][NAME]" of the names in `known`: a window the
// viewer does not have (an older version's, a hand-edited one) is dropped.
std::string keepKnownWindows(std::string_view ini, const std::vector<std::string>& known);

class ViewerConfig {
 public:
  // Finds the directory; it is created (mode 0700) only when a file is written, and when it
  // cannot be, nothing is kept and nothing fails.
  ViewerConfig();
  // imgui.ini's text, only the sections of the `known` windows: read through the bounded reader
  // (64 KiB), never by ImGui itself. A file there that cannot be read (a FIFO, too large) is one
  // warning, and the layout is not kept this session.
  std::string readImGuiLayout(const std::vector<std::string>& known);
  // Writes ImGui's settings (SaveIniSettingsToMemory), only the `known` windows, atomically and
  // only when they changed. Best effort, as the recent files.
  void writeImGuiLayout(std::string_view ini, const std::vector<std::string>& known);
  // Absolute paths only: a relative one (kept by an older version) named a file relative to
  // wherever that viewer was started, which is not known any more.
  std::vector<std::string> readRecentFiles() const;
  // Puts `newest` first in the list on disk, merged with what another viewer wrote there since
  // (app/state/recent_files.hpp), and returns the list to show. Best effort: a read-only configuration
  // directory must not disturb the viewer.
  std::vector<std::string> rememberRecentFile(const std::string& newest,
                                              const std::vector<std::string>& current) const;
  // The UI scale setting (settings.txt, "ui-scale=1.5"); 1 when none is kept.
  float readUiScale() const;
  void writeUiScale(float scale) const;
  // Presentation mode's UI scale as the user last set it there (Ctrl+= / Ctrl+-,
  // "presentation-scale=2"); nullopt when none is kept (the monitor's size decides).
  std::optional<float> readPresentationScale() const;
  void writePresentationScale(float scale) const;

 private:
  // Makes the configuration home and eggshade's directory in it, never what holds them.
  bool makeDirectory() const;
  // A setting of settings.txt that is one of kUiScales ("KEY=VALUE"), and writing one while
  // keeping the others.
  std::optional<float> readScale(const std::string& key) const;
  void writeScale(const std::string& key, float scale) const;

  std::string configHome_, directory_, iniPath_, recentPath_, settingsPath_;
  std::string lastIni_;  // imgui.ini as last read or written: an unchanged layout is not written
};

}  // namespace eggshade
