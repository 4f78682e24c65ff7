// The XDG Base Directory rules for the configuration directory, and the recent-files list.
#include "app/viewer_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/atomic_file.hpp"

namespace eggshade {
namespace {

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
  std::vector<std::string> files;
  if (recentPath_.empty()) return files;
  std::ifstream in(recentPath_);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.front() == '/') files.push_back(line);
  return files;
}

void ViewerConfig::writeRecentFiles(const std::vector<std::string>& files) const {
  if (recentPath_.empty()) return;
  std::string text;
  for (const std::string& f : files) text += f + "\n";
  try {
    writeFileAtomically(recentPath_, text);
  } catch (const std::exception&) {
    // The list is a convenience: a read-only config directory must not disturb the viewer.
  }
}

float ViewerConfig::readUiScale() const {
  if (settingsPath_.empty()) return 1.0f;
  std::ifstream in(settingsPath_);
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
