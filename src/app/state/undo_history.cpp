// The undo and redo lists, bounded, with merged wheel steps; and the names of changes.
#include "app/state/undo_history.hpp"

#include <cstdio>
#include <utility>

#include "app/state/messages.hpp"

namespace eggshade {

UndoHistory::UndoHistory(const Scene& current, std::size_t limit)
    : limit_(limit < 1 ? 1 : limit), recorded_(current) {}

void UndoHistory::reset(const Scene& current) {
  undo_.clear();
  redo_.clear();
  recorded_ = current;
}

bool UndoHistory::record(const Scene& current, const std::string& name, bool mergeable, double now) {
  if (current == recorded_) return false;
  redo_.clear();
  if (mergeable && !undo_.empty() && undo_.back().mergeable && undo_.back().name == name &&
      now - undo_.back().time <= kMergeSeconds) {
    undo_.back().after = current;
    undo_.back().time = now;
  } else {
    undo_.push_back(Step{recorded_, current, name, mergeable, now});
    if (undo_.size() > limit_) undo_.erase(undo_.begin());  // the oldest step goes
  }
  recorded_ = current;
  return true;
}

std::optional<Scene> UndoHistory::undo() {
  if (undo_.empty()) return std::nullopt;
  Step step = std::move(undo_.back());
  undo_.pop_back();
  step.mergeable = false;  // a later wheel turn is a step of its own
  recorded_ = step.before;
  redo_.push_back(std::move(step));
  return recorded_;
}

std::optional<Scene> UndoHistory::redo() {
  if (redo_.empty()) return std::nullopt;
  Step step = std::move(redo_.back());
  redo_.pop_back();
  recorded_ = step.after;
  undo_.push_back(std::move(step));
  return recorded_;
}

std::string describeChange(const Scene& a, const Scene& b) {
  std::vector<std::string> parts;
  if (a.shading != b.shading) parts.push_back(tr("shading"));
  if (a.specularModel != b.specularModel) parts.push_back(tr("specular model"));
  if (a.srgb != b.srgb) parts.push_back(tr("sRGB output"));
  if (a.subdivisions != b.subdivisions) parts.push_back(tr("subdivisions"));
  if (!(a.material == b.material)) parts.push_back(tr("material"));
  if (a.globalAmbient != b.globalAmbient) parts.push_back(tr("global ambient"));
  if (a.lights.size() != b.lights.size()) {
    parts.push_back(tr("lights"));
  } else {
    int changed = 0, last = 0;
    for (std::size_t i = 0; i < a.lights.size(); ++i)
      if (!(a.lights[i] == b.lights[i])) ++changed, last = static_cast<int>(i);
    if (changed == 1) {
      char text[64];
      std::snprintf(text, sizeof text, tr("light %d"), last + 1);
      parts.push_back(text);
    }
    if (changed > 1) parts.push_back(tr("lights"));
  }
  if (!(a.camera == b.camera)) parts.push_back(tr("camera"));
  if (a.background != b.background) parts.push_back(tr("background"));
  if (parts.size() == 1) return parts.front();
  return parts.empty() ? tr("nothing") : tr("scene");
}

}  // namespace eggshade
