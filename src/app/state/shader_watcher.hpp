// `--shaders DIR` in the viewer: looks at the directory a few times a second and says when a
// file there changed (docs/viewer.md "Teaching tools", shader watch).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace eggshade {

class ShaderWatcher {
 public:
  using Clock = std::chrono::steady_clock;
  // How often the directory is looked at: an edit shows within a second, and only a watching
  // viewer wakes up while idle.
  static constexpr double kPollSeconds = 0.25;

  // Nothing is watched without a directory.
  explicit ShaderWatcher(std::optional<std::string> directory);
  bool watching() const { return directory_.has_value(); }
  const std::string& directory() const { return *directory_; }
  // True once per change of a file's modification time or size (or a file added or removed),
  // looking only when kPollSeconds have passed since the last look.
  bool changed();

 private:
  using Stamps = std::map<std::string, std::pair<std::filesystem::file_time_type, std::uintmax_t>>;
  static Stamps stamp(const std::string& directory);
  std::optional<std::string> directory_;
  Stamps stamps_;
  Clock::time_point nextLook_ = Clock::now();
};

}  // namespace eggshade
