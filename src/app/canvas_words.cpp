// The canvas's texts in both languages; the lessons' Polish words where they name the same thing.
#include "app/canvas_words.hpp"

#include <cstdio>

#include "app/viewer_state.hpp"

namespace eggshade {
namespace {

const LessonText kReference = {"Reference (Phong, N = 1024)", "Wzorzec (Phong, N = 1024)"};
const LessonText kFlat = {"Flat", "Flat (płaskie)"};
const LessonText kSpecularOf[] = {{"Blinn specular", "odbicie Blinna"}, {"Phong specular", "odbicie Phonga"}};
const LessonText kTermsOnly[] = {{"ambient only", "tylko otoczenie"},
                                 {"diffuse only", "tylko rozproszenie"},
                                 {"specular only", "tylko odbicie"},
                                 {"some terms only", "tylko wybrane składowe"}};
const LessonText kSolo = {"light %d alone", "tylko światło %d"};
const LessonText kNormals = {"normals as colours (RGB = N/2 + 1/2)",
                             "normalne jako kolory (RGB = N/2 + 1/2)"};
const LessonText kLesson = {"Lesson %d: %s", "Lekcja %d: %s"};
const LessonText kHiddenPanel = {"H shows the panel", "H pokazuje panel"};

std::string formatted(const char* format, int number, const char* text = "") {
  char out[256];
  std::snprintf(out, sizeof out, format, number, text);
  return out;
}

}  // namespace

std::string lookLabel(const EggLook& look, Language language, bool withSpecular) {
  std::string label = look.reference                  ? kReference.in(language)
                      : look.shading == Shading::Flat ? kFlat.in(language)
                                                      : displayName(sideOf(look.shading));
  if (withSpecular) label += std::string(", ") + kSpecularOf[static_cast<int>(look.specular)].in(language);
  return label;
}

std::string regionLabel(const ViewRegion& region, Language language, bool withSpecular) {
  if (region.difference)
    return lookLabel(region.look, language, withSpecular) + " - " +
           lookLabel(region.compared, language, withSpecular);
  return lookLabel(region.look, language, withSpecular);
}

bool specularModelsDiffer(const FramePlan& plan) {
  for (const ViewRegion& region : plan.regions)
    if (region.look.specular != plan.regions.front().look.specular ||
        (region.difference && region.compared.specular != region.look.specular))
      return true;
  return false;
}

std::string viewNote(const ViewOptions& view, Language language) {
  std::string note;
  const auto add = [&](const std::string& part) { note += (note.empty() ? "" : ", ") + part; };
  if (view.normalsView) {
    add(kNormals.in(language));
  } else if (view.terms != kAllTerms) {
    const int which = view.terms == kAmbientTerm    ? 0
                      : view.terms == kDiffuseTerm  ? 1
                      : view.terms == kSpecularTerm ? 2
                                                    : 3;
    add(kTermsOnly[which].in(language));
  }
  if (view.solo >= 0) add(formatted(kSolo.in(language), view.solo + 1));
  return note;
}

std::string lessonCaption(int index, Language language) {
  return formatted(kLesson.in(language), index + 1, lesson(index).title.in(language));
}

std::string hiddenPanelHint(Language language) { return kHiddenPanel.in(language); }

}  // namespace eggshade
