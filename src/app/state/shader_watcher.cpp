// Polling by modification time and size: portable, and cheap for a handful of files.
#include "app/state/shader_watcher.hpp"

namespace eggshade {

namespace fs = std::filesystem;

ShaderWatcher::ShaderWatcher(std::optional<std::string> directory) : directory_(std::move(directory)) {
  if (directory_) stamps_ = stamp(*directory_);
}

ShaderWatcher::Stamps ShaderWatcher::stamp(const std::string& directory) {
  Stamps stamps;
  std::error_code error;
  for (fs::directory_iterator it(directory, error), end; !error && it != end; it.increment(error)) {
    std::error_code e1, e2;
    if (!it->is_regular_file(e1) || e1) continue;
    const auto time = it->last_write_time(e1);
    const auto size = it->file_size(e2);
    if (!e1 && !e2) stamps[it->path().filename().string()] = {time, size};
  }
  return stamps;
}

bool ShaderWatcher::changed() {
  if (!directory_ || Clock::now() < nextLook_) return false;
  nextLook_ =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kPollSeconds));
  Stamps now = stamp(*directory_);
  if (now == stamps_) return false;
  stamps_ = std::move(now);
  return true;
}

}  // namespace eggshade
