// Transient notifications ("toasts") in a fixed corner of the window: a screenshot taken, a file
// saved or opened, an error. They do not move the panel's layout; what also belongs in the panel
// (a file error) is shown there as well. Pure logic: the clock is passed in.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace eggshade {

enum class ToastKind { Info, Success, Error };

class Toasts {
 public:
  static constexpr double kInfoSeconds = 3.0;
  static constexpr double kErrorSeconds = 7.0;  // errors are longer to read
  static constexpr std::size_t kMaxShown = 4;

  struct Toast {
    std::string text;
    ToastKind kind = ToastKind::Info;
    double expires = -1;   // set by update(): the time the toast goes; −1 until then
    bool lasting = false;  // stays until dismissed (Esc)
    bool operator==(const Toast& o) const { return text == o.text && kind == o.kind; }
  };

  // Shows `text` from the next update() on; the same text again restarts its time.
  void post(std::string text, ToastKind kind = ToastKind::Info);
  // A toast that stays until Esc dismisses it: what a user started from a launcher must not miss
  // (a scene file that could not be opened).
  void postLasting(std::string text, ToastKind kind);
  // Starts the new toasts' time at `now` and drops those whose time is up. True when the list
  // of toasts shown changed.
  bool update(double now);
  // Esc with nothing else open: every toast goes at once.
  void dismissAll() { toasts_.clear(); }
  // When the next toast goes (for the loop's wait), nullopt when none is shown.
  std::optional<double> nextExpiry() const;
  // Oldest first; at most kMaxShown.
  const std::vector<Toast>& shown() const { return toasts_; }
  bool operator==(const Toasts& o) const { return toasts_ == o.toasts_; }

 private:
  std::vector<Toast> toasts_;
};

}  // namespace eggshade
