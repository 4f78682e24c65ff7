// Presentation mode's state and the lessons' steps (docs/viewer.md "Presentation mode"): PgDn and
// PgUp through every lesson's steps as one sequence, a step's growing N, and Esc's last duty.
#include <algorithm>
#include <cmath>

#include "app/state/lessons.hpp"
#include "app/state/messages.hpp"
#include "app/state/viewer_state.hpp"

namespace eggshade {

void ViewerState::setPresenting(bool on) {
  presenting_ = on;
  panelExpanded_ = false;  // entering folds the panel to its bar; leaving shows it as before
}

void ViewerState::escapeOutermost() {
  if (!toasts.shown().empty())
    toasts.dismissAll();
  else if (presenting_)
    setPresenting(false);
}

void ViewerState::goToStep(int lessonIndex, int stepIndex) {
  if (lessonIndex < 0 || lessonIndex >= lessonCount()) return;
  const std::vector<LessonStep>& steps = lessonSteps(lessonIndex);
  if (stepIndex < 0 || stepIndex >= static_cast<int>(steps.size())) return;
  startLesson(lessonIndex);
  step_ = stepIndex;
  const LessonStep& s = steps[static_cast<std::size_t>(stepIndex)];
  if (s.setUp) s.setUp(scene, view);
  history_.reset(scene);  // the step's scene is where the lesson's undo starts
  if (s.growFrom > 0 && s.growSeconds > 0 && s.growFrom < scene.subdivisions)
    growth_ = Growth{s.growFrom, scene.subdivisions, s.growSeconds, 0};
  selected_ = scene.lights.empty() ? -1 : 0;
}

void ViewerState::nextStep() {
  if (lesson_ < 0) return goToStep(0, 0);
  if (step_ + 1 < static_cast<int>(lessonSteps(lesson_).size())) return goToStep(lesson_, step_ + 1);
  if (lesson_ + 1 < lessonCount()) return goToStep(lesson_ + 1, 0);
  toasts.post(tr("the last step of the last lesson"));
}

void ViewerState::previousStep() {
  if (lesson_ < 0) return;
  if (step_ > 0) return goToStep(lesson_, step_ - 1);
  if (lesson_ > 0) return goToStep(lesson_ - 1, static_cast<int>(lessonSteps(lesson_ - 1).size()) - 1);
  toasts.post(tr("the first step of the first lesson"));
}

void ViewerState::firstStep() { goToStep(0, 0); }

void ViewerState::lastStep() {
  const int last = lessonCount() - 1;
  goToStep(last, static_cast<int>(lessonSteps(last).size()) - 1);
}

void ViewerState::advanceGrowth(double seconds) {
  // A change of N meanwhile (the slider) ends the growth: the scene's own N is drawn.
  if (!growth_ || scene.subdivisions != growth_->to) return growth_.reset();
  growth_->elapsed += std::max(0.0, seconds);
  if (growth_->elapsed >= growth_->seconds) growth_.reset();
}

int ViewerState::grownSubdivisions() const {
  // Geometric growth (4, 8, 16... at even times): each doubling of N takes as long, which is how
  // the error shrinks. Rounded to an even N, as the scene file's rule asks.
  const double t = std::clamp(growth_->elapsed / growth_->seconds, 0.0, 1.0);
  const double n = growth_->from * std::pow(double(growth_->to) / growth_->from, t);
  return std::clamp(2 * static_cast<int>(std::lround(n / 2)), growth_->from, growth_->to);
}

float presentationUiScale(int heightPixels, int heightMm, float contentScale, float textPixels) {
  constexpr double kShareOfHeight = 1.0 / 60, kLargestShare = 1.0 / 30, kLeastMm = 4.5;
  double text = heightPixels * kShareOfHeight;
  if (heightMm > 0) text = std::max(text, kLeastMm * heightPixels / heightMm);
  text = std::min(text, heightPixels * kLargestShare);
  const double wanted = text / (std::max(textPixels, 1.0f) * std::max(contentScale, 0.1f));
  float nearest = kUiScales[0];
  for (const float s : kUiScales)
    if (std::abs(s - wanted) < std::abs(nearest - wanted)) nearest = s;
  return std::max(nearest, 1.0f);
}

}  // namespace eggshade
