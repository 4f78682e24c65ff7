// The XDG Base Directory rules for the configuration directory, and the recent-files list.
#include "app/state/viewer_config.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <sstream>
#include <string>

#include "app/state/errors.hpp"
#include "app/state/recent_files.hpp"
#include "app/state/viewer_state.hpp"
#include "core/atomic_file.hpp"
#include "core/file_input.hpp"

namespace eggshade {
namespace {

constexpr std::size_t kMaxSettingsFileBytes = 4 * 1024;
// imgui.ini holds a few lines for each of the viewer's windows: 64 KiB is hundreds of times that.
// ImGui's own reader is quadratic in the entries (80,000 took 18 s) and kept them all.
constexpr std::size_t kMaxImGuiIniBytes = 64 * 1024;

// $XDG_CONFIG_HOME, else ~/.config; empty when neither can be found.
std::string configHome() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && *xdg == '/') return xdg;  // relative values are invalid
  const char* home = std::getenv("HOME");
  if (home && *home) return std::string(home) + "/.config";
  return {};
}

// Creates `directory` with mode 0700 (XDG) unless it is there; whether it is a directory now.
bool makePrivateDirectory(const std::string& directory) {
  if (::mkdir(directory.c_str(), 0700) == 0) return true;
  struct stat st {};
  return errno == EEXIST && ::stat(directory.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

ViewerConfig::ViewerConfig() {
  const std::string home = configHome();
  if (home.empty()) return;
  configHome_ = home;
  directory_ = home + "/eggshade";
  iniPath_ = directory_ + "/imgui.ini";
  recentPath_ = directory_ + "/recent-scenes.txt";
  settingsPath_ = directory_ + "/settings.txt";
}

bool ViewerConfig::makeDirectory() const {
  // Only the configuration home and eggshade's directory in it are made: never what holds them
  // (a missing HOME is not created from the root), and only when a file must be written.
  const std::string parent = configHome_.substr(0, configHome_.find_last_of('/'));
  struct stat st {};
  if (directory_.empty() || ::stat(parent.empty() ? "/" : parent.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    return false;
  return makePrivateDirectory(configHome_) && makePrivateDirectory(directory_);
}

std::string keepKnownWindows(std::string_view ini, const std::vector<std::string>& known) {
  std::string kept;
  bool keeping = false;
  for (std::size_t at = 0; at < ini.size();) {
    const std::size_t end = std::min(ini.find('\n', at), ini.size());
    const std::string_view line = ini.substr(at, end - at);
    at = end + 1;
    if (!line.empty() && line.front() == '[') {  // "[Window][NAME]" starts a section
      const std::string_view prefix = "[Window][";
      keeping = line.size() > prefix.size() + 1 && line.substr(0, prefix.size()) == prefix &&
                line.back() == ']' &&
                std::find(known.begin(), known.end(),
                          line.substr(prefix.size(), line.size() - prefix.size() - 1)) != known.end();
    }
    if (keeping) kept.append(line).append("\n");
  }
  return kept;
}

std::string ViewerConfig::readImGuiLayout(const std::vector<std::string>& known) {
  if (iniPath_.empty()) return {};
  struct stat st {};
  if (::stat(iniPath_.c_str(), &st) != 0 && errno == ENOENT) return {};  // a first start
  try {
    lastIni_ = readRegularFile(iniPath_, kMaxImGuiIniBytes, "is larger than 64 KiB");
    return keepKnownWindows(lastIni_, known);
  } catch (const FileInputError& e) {
    // Not written over either: what is there is the user's to look at (a FIFO, a huge file).
    reportWarning(iniPath_ + ": " + e.what() + "; the windows' layout is neither read nor kept");
    iniPath_.clear();
    return {};
  }
}

void ViewerConfig::writeImGuiLayout(std::string_view ini, const std::vector<std::string>& known) {
  if (iniPath_.empty()) return;
  std::string text = keepKnownWindows(ini, known);
  if (text == lastIni_) return;
  try {
    if (makeDirectory()) writeFileAtomically(iniPath_, text);
    lastIni_ = std::move(text);
  } catch (const std::exception&) {
    // As the recent files: a convenience that a read-only directory must not turn into a failure.
  }
}

std::vector<std::string> ViewerConfig::readRecentFiles() const {
  return recentPath_.empty() ? std::vector<std::string>{}
                             : readRecentFilesAt(recentPath_, ViewerState::kMaxRecent);
}

std::vector<std::string> ViewerConfig::rememberRecentFile(const std::string& newest,
                                                          const std::vector<std::string>& current) const {
  // The directory is made only now, when something must be written (docs/robustness.md).
  if (recentPath_.empty() || !makeDirectory()) return withNewest(newest, current, ViewerState::kMaxRecent);
  return rememberRecentFileAt(recentPath_, newest, current, ViewerState::kMaxRecent);
}

std::optional<float> ViewerConfig::readScale(const std::string& key) const {
  if (settingsPath_.empty()) return std::nullopt;
  // Through the bounded reader, as the recent files (app/state/recent_files.cpp): a FIFO or a huge file there
  // is ignored.
  std::string text;
  try {
    text = readRegularFile(settingsPath_, kMaxSettingsFileBytes, "is larger than 4 KiB");
  } catch (const FileInputError&) {
    return std::nullopt;
  }
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.compare(0, key.size() + 1, key + "=") != 0) continue;
    try {
      const float scale = std::stof(line.substr(key.size() + 1));
      for (float allowed : kUiScales)
        if (scale == allowed) return scale;  // a hand-edited odd value is not used
    } catch (const std::exception&) {
    }
  }
  return std::nullopt;
}

void ViewerConfig::writeScale(const std::string& key, float scale) const {
  if (settingsPath_.empty()) return;
  // The other setting is kept as it is.
  std::string text = key + "=" + std::to_string(scale) + "\n";
  for (const char* other : {"ui-scale", "presentation-scale"})
    if (key != other)
      if (const std::optional<float> kept = readScale(other))
        text += std::string(other) + "=" + std::to_string(*kept) + "\n";
  try {
    if (makeDirectory()) writeFileAtomically(settingsPath_, text);
  } catch (const std::exception&) {
    // As the recent files: a convenience that a read-only directory must not turn into a failure.
  }
}

float ViewerConfig::readUiScale() const { return readScale("ui-scale").value_or(1.0f); }
void ViewerConfig::writeUiScale(float scale) const { writeScale("ui-scale", scale); }
std::optional<float> ViewerConfig::readPresentationScale() const { return readScale("presentation-scale"); }
void ViewerConfig::writePresentationScale(float scale) const { writeScale("presentation-scale", scale); }

}  // namespace eggshade
