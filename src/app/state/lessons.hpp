// The guided lessons (docs/viewer.md "Lessons"): short steps that reproduce the report's experiments and
// the classic lessons of local illumination, each setting up the scene and the view, in English
// and in Polish (the report's language).
#pragma once

#include <string>

#include "app/state/messages.hpp"
#include "core/scene.hpp"

namespace eggshade {

struct ViewOptions;

struct LessonText {
  const char* en;
  const char* pl;
  const char* in(Language language) const { return language == Language::Polish ? pl : en; }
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

}  // namespace eggshade
