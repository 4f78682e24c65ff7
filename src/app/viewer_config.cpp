// The XDG Base Directory rules for the configuration directory, and the recent-files list.
#include "app/viewer_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <sstream>
#include <string>

#include "app/recent_files.hpp"
#include "app/viewer_state.hpp"
#include "core/atomic_file.hpp"
#include "core/file_input.hpp"

namespace eggshade {
namespace {

constexpr std::size_t kMaxSettingsFileBytes = 4 * 1024;

// $XDG_CONFIG_HOME/eggshade, else ~/.config/eggshade; empty when neither can be found.
std::string configDirectory() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && *xdg == '/') return std::string(xdg) + "/eggshade";  // relative values are invalid
  const char* home = std::getenv("HOME");
  if (home && *home) return std::string(home) + "/.config/eggshade";
  return {};
}

}  // namespace

ViewerConfig::ViewerConfig() {
  const std::string directory = configDirectory();
  if (directory.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) return;
  directory_ = directory;
  iniPath_ = directory + "/imgui.ini";
  recentPath_ = directory + "/recent-scenes.txt";
  settingsPath_ = directory + "/settings.txt";
}

std::vector<std::string> ViewerConfig::readRecentFiles() const {
  return recentPath_.empty() ? std::vector<std::string>{}
                             : readRecentFilesAt(recentPath_, ViewerState::kMaxRecent);
}

std::vector<std::string> ViewerConfig::rememberRecentFile(const std::string& newest,
                                                          const std::vector<std::string>& current) const {
  if (recentPath_.empty()) return withNewest(newest, current, ViewerState::kMaxRecent);
  return rememberRecentFileAt(recentPath_, newest, current, ViewerState::kMaxRecent);
}

float ViewerConfig::readUiScale() const {
  if (settingsPath_.empty()) return 1.0f;
  // Through the bounded reader, as the recent files (app/recent_files.cpp): a FIFO or a huge file there is
  // ignored.
  std::string text;
  try {
    text = readRegularFile(settingsPath_, kMaxSettingsFileBytes, "is larger than 4 KiB");
  } catch (const FileInputError&) {
    return 1.0f;
  }
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::string key = "ui-scale=";
    if (line.compare(0, key.size(), key) != 0) continue;
    try {
      const float scale = std::stof(line.substr(key.size()));
      for (float allowed : kUiScales)
        if (scale == allowed) return scale;  // a hand-edited odd value falls back to 100 %
    } catch (const std::exception&) {
    }
  }
  return 1.0f;
}

void ViewerConfig::writeUiScale(float scale) const {
  if (settingsPath_.empty()) return;
  try {
    writeFileAtomically(settingsPath_, "ui-scale=" + std::to_string(scale) + "\n");
  } catch (const std::exception&) {
    // As the recent files: a convenience that a read-only directory must not turn into a failure.
  }
}

}  // namespace eggshade
