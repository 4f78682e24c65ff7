// The toasts' list and their lifetimes.
#include "app/state/toasts.hpp"

#include <algorithm>
#include <utility>

namespace eggshade {

void Toasts::post(std::string text, ToastKind kind) {
  if (text.empty()) return;
  toasts_.erase(
      std::remove_if(toasts_.begin(), toasts_.end(), [&](const Toast& t) { return t.text == text; }),
      toasts_.end());
  toasts_.push_back(Toast{std::move(text), kind, -1});
  if (toasts_.size() > kMaxShown) toasts_.erase(toasts_.begin());
}

void Toasts::postLasting(std::string text, ToastKind kind) {
  post(std::move(text), kind);
  if (!toasts_.empty()) toasts_.back().lasting = true;
}

bool Toasts::update(double now) {
  const std::size_t before = toasts_.size();
  for (Toast& t : toasts_)
    if (t.expires < 0) t.expires = now + (t.kind == ToastKind::Error ? kErrorSeconds : kInfoSeconds);
  toasts_.erase(std::remove_if(toasts_.begin(), toasts_.end(),
                               [&](const Toast& t) { return !t.lasting && t.expires <= now; }),
                toasts_.end());
  return toasts_.size() != before;
}

std::optional<double> Toasts::nextExpiry() const {
  std::optional<double> next;
  for (const Toast& t : toasts_)
    if (!t.lasting && t.expires >= 0 && (!next || t.expires < *next)) next = t.expires;
  return next;
}

}  // namespace eggshade
