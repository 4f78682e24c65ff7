// Temporary files removed when SIGINT, SIGTERM, SIGHUP or SIGXFSZ ends the process mid-write.
#pragma once

#include <string>

namespace eggshade {

// A temporary file's name, removed by the signal handler if one of those signals arrives while
// the guard lives (docs/robustness.md). The handler is async-signal-safe: it only calls
// unlink() on names kept in static storage, then restores the default action and re-raises the
// signal, so the process still ends as that signal says (exit status 128 + N in a shell). The
// handlers are installed at the first guard, and only for signals whose action is the default:
// an ignored SIGHUP (nohup) stays ignored. Arm the guard before the file is created, so that no
// moment exists in which the file exists and is not covered; disarm it (or destroy the guard)
// once the file has been renamed or removed. A name longer than PATH_MAX, or more than 16 guards
// at once, is not covered (the write itself goes on).
class TemporaryFileGuard {
 public:
  explicit TemporaryFileGuard(const std::string& path);
  ~TemporaryFileGuard() { disarm(); }
  TemporaryFileGuard(const TemporaryFileGuard&) = delete;
  TemporaryFileGuard& operator=(const TemporaryFileGuard&) = delete;
  void disarm();

 private:
  int slot_ = -1;
};

}  // namespace eggshade
