// A fixed table of names in static storage, claimed with atomics: what a signal handler may touch.
#include "core/signal_cleanup.hpp"

#include <limits.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>

namespace eggshade {
namespace {

constexpr int kSlots = 16;
enum SlotState : int { kFree, kFilling, kArmed, kRemoving };

struct Slot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs lock-free atomics");

Slot slots[kSlots];
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGXFSZ};

extern "C" void removeTemporaryFiles(int signal) {
  const int savedErrno = errno;
  for (Slot& slot : slots) {
    int armed = kArmed;
    // kRemoving is never left: the process ends below, and a guard being disarmed meanwhile on
    // another thread leaves the slot alone.
    if (slot.state.compare_exchange_strong(armed, kRemoving)) ::unlink(slot.path);
  }
  // SA_RESETHAND put the default action back on entry; the signal is blocked while this handler
  // runs, so the one raised here is delivered as soon as it returns and ends the process.
  ::raise(signal);
  errno = savedErrno;
}

void installHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int signal : kSignals) {
      struct sigaction current {};
      if (::sigaction(signal, nullptr, &current) != 0) continue;
      if ((current.sa_flags & SA_SIGINFO) || current.sa_handler != SIG_DFL) continue;  // ignored or taken
      struct sigaction action {};
      action.sa_handler = removeTemporaryFiles;
      sigemptyset(&action.sa_mask);
      for (int other : kSignals) sigaddset(&action.sa_mask, other);
      action.sa_flags = SA_RESETHAND;
      ::sigaction(signal, &action, nullptr);
    }
  });
}

}  // namespace

TemporaryFileGuard::TemporaryFileGuard(const std::string& path) {
  installHandlers();
  if (path.size() >= PATH_MAX) return;
  for (int k = 0; k < kSlots; ++k) {
    int expected = kFree;
    if (!slots[k].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(slots[k].path, path.c_str(), path.size() + 1);
    slots[k].state.store(kArmed);  // seq_cst: the name is complete before the handler can see it
    slot_ = k;
    return;
  }
}

void TemporaryFileGuard::disarm() {
  if (slot_ < 0) return;
  int armed = kArmed;
  slots[slot_].state.compare_exchange_strong(armed, kFree);  // kRemoving: the handler has it
  slot_ = -1;
}

}  // namespace eggshade
