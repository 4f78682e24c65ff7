// The guided lessons (docs/viewer.md "Lessons"): short steps that reproduce the report's experiments and
// the classic lessons of local illumination, each setting up the scene and the view, in English
// and in Polish (the report's language).
#pragma once

#include <string>
#include <vector>

#include "app/state/messages.hpp"
#include "core/scene.hpp"

namespace eggshade {

struct ViewOptions;

struct LessonText {
  const char* en;
  const char* pl;
  const char* in(Language language) const { return language == Language::Polish ? pl : en; }
};

// One step of a lesson (docs/viewer.md "Presentation mode"): a title and one line of text, the
// caption presentation mode writes on the canvas, and what the step changes of the lesson's scene
// and view (the camera, the layout, the terms, an animation). Each step starts from the lesson's
// own set-up, so that PgUp shows the step before exactly as it was.
struct LessonStep {
  LessonText title, text;
  void (*setUp)(Scene& scene, ViewOptions& view) = nullptr;  // nullptr: the lesson as it is
  // N grows from this to the step's subdivisions over `growSeconds` (a view: the scene keeps its
  // N); 0: no growth.
  int growFrom = 0;
  double growSeconds = 0;
};

struct Lesson {
  LessonText title, body, tryThis;
  // Sets up the lesson from its starting scene (the caller keeps what it wants of the view).
  void (*setUp)(Scene& scene, ViewOptions& view);
  // The example scene (assets/scenes, installed under share/eggshade/scenes) the lesson starts
  // from, by name without .json; nullptr, or not found: the built-in defaults.
  const char* exampleScene = nullptr;
};

int lessonCount();
// Lesson `index`, 0-based (the command line and the panel count from 1).
const Lesson& lesson(int index);
// Lesson `index`'s scene and view as the lesson starts them (its example scene set up), what a
// link in the lesson counts its changes from (app/state/viewer_commands.cpp).
Scene lessonScene(int index, ViewOptions* view = nullptr);
// The steps of lesson `index` (2 to 4 each, app/state/lesson_steps.cpp).
const std::vector<LessonStep>& lessonSteps(int index);

}  // namespace eggshade
