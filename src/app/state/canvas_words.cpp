// The canvas's texts, through the interface's message table (app/state/messages_pl.cpp has their Polish).
#include "app/state/canvas_words.hpp"

#include <cstdio>

#include "app/state/lessons.hpp"
#include "app/state/messages.hpp"
#include "app/state/viewer_state.hpp"

namespace eggshade {
namespace {

std::string formatted(const char* format, int number, const char* text = "") {
  char out[256];
  std::snprintf(out, sizeof out, format, number, text);
  return out;
}

}  // namespace

std::string lookLabel(const EggLook& look, bool withSpecular) {
  std::string label = look.reference ? tr("Reference (Phong, N = 1024)") : tr(displayName(look.shading));
  if (look.ownEquation) label += std::string(", ") + tr("your equation");
  if (withSpecular)
    label +=
        std::string(", ") + tr(look.specular == SpecularModel::Blinn ? "Blinn specular" : "Phong specular");
  return label;
}

std::string regionLabel(const ViewRegion& region, bool withSpecular) {
  if (region.difference)
    return lookLabel(region.look, withSpecular) + " - " + lookLabel(region.compared, withSpecular);
  return lookLabel(region.look, withSpecular);
}

bool specularModelsDiffer(const FramePlan& plan) {
  for (const ViewRegion& region : plan.regions)
    if (region.look.specular != plan.regions.front().look.specular ||
        (region.difference && region.compared.specular != region.look.specular))
      return true;
  return false;
}

std::string viewNote(const ViewOptions& view) {
  std::string note;
  const auto add = [&](const std::string& part) { note += (note.empty() ? "" : ", ") + part; };
  if (view.normalsView) {
    add(tr("normals as colours (RGB = N/2 + 1/2)"));
  } else if (view.comparison.terms != kAllTerms) {
    add(tr(view.comparison.terms == kAmbientTerm    ? "ambient only"
           : view.comparison.terms == kDiffuseTerm  ? "diffuse only"
           : view.comparison.terms == kSpecularTerm ? "specular only"
                                                    : "some terms only"));
  }
  if (view.solo >= 0) add(formatted(tr("light %d alone"), view.solo + 1));
  return note;
}

std::string lessonCaption(int index) {
  return formatted(tr("Lesson %d: %s"), index + 1, lesson(index).title.in(currentLanguage()));
}

std::string hiddenPanelHint() { return tr("H shows the panel"); }

}  // namespace eggshade
