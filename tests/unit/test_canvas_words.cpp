// What the viewer writes on the canvas (app/canvas_words.hpp) and the lessons' words about it:
// every view says what it shows, in English and in Polish, and no lesson names an egg by a side
// that a stacked layout does not have.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "app/canvas_words.hpp"
#include "app/lessons.hpp"
#include "app/viewer_state.hpp"

namespace eggshade {
namespace {

TEST(CanvasWords, EveryViewSaysWhatItShows) {
  ViewOptions view;
  EXPECT_EQ(viewNote(view, Language::English), "");
  view.terms = kSpecularTerm;
  EXPECT_EQ(viewNote(view, Language::English), "specular only");
  EXPECT_EQ(viewNote(view, Language::Polish), "tylko odbicie");
  view.terms = kAmbientTerm | kDiffuseTerm;
  EXPECT_EQ(viewNote(view, Language::English), "some terms only");
  view.terms = kAllTerms;
  view.solo = 1;
  EXPECT_EQ(viewNote(view, Language::English), "light 2 alone");
  EXPECT_EQ(viewNote(view, Language::Polish), "tylko światło 2");
  view.terms = kDiffuseTerm;
  EXPECT_EQ(viewNote(view, Language::English), "diffuse only, light 2 alone");
  view.normalsView = true;  // the normals replace the lit egg: the terms do not show
  EXPECT_EQ(viewNote(view, Language::English).rfind("normals as colours", 0), 0u);
  EXPECT_NE(hiddenPanelHint(Language::English), hiddenPanelHint(Language::Polish));
  EXPECT_EQ(lessonCaption(5, Language::English), std::string("Lesson 6: ") + lesson(5).title.en);
  EXPECT_EQ(lessonCaption(0, Language::Polish), std::string("Lekcja 1: ") + lesson(0).title.pl);
}

TEST(CanvasWords, EggsAreLabelledByTheirShadingAndWhereTheyDifferTheirSpecularModel) {
  Scene scene = defaultScene();
  EXPECT_EQ(lookLabel(lookOf(SideShading::Gouraud, scene), Language::English, false), "Gouraud");
  EXPECT_EQ(lookLabel(lookOf(SideShading::Reference, scene), Language::Polish, false),
            "Wzorzec (Phong, N = 1024)");
  FrameOptions o;
  const FramePlan single = planFrame(scene, o, 640, 400);
  EXPECT_FALSE(specularModelsDiffer(single));
  EXPECT_EQ(regionLabel(single.regions[0], Language::English, false), "Phong");
  o.layout = Layout::Side;
  o.left = {SideShading::Phong, SpecularModel::Blinn};
  o.right = {SideShading::Phong, SpecularModel::Phong};
  const FramePlan side = planFrame(scene, o, 640, 400);
  ASSERT_TRUE(specularModelsDiffer(side));
  EXPECT_EQ(regionLabel(side.regions[0], Language::English, true), "Phong, Blinn specular");
  EXPECT_EQ(regionLabel(side.regions[1], Language::Polish, true), "Phong, odbicie Phonga");
  o.layout = Layout::Difference;
  const FramePlan difference = planFrame(scene, o, 640, 400);
  EXPECT_TRUE(specularModelsDiffer(difference));
  EXPECT_EQ(regionLabel(difference.regions[0], Language::English, true),
            "Phong, Blinn specular - Phong, Phong specular");
}

// Stacked (a tall window, a large UI scale) the eggs have no left and right: the lessons name
// them by their shading.
TEST(CanvasWords, NoLessonNamesAnEggByItsSide) {
  // The mouse's left and right buttons are another matter.
  const std::regex english(R"(\b(left|right)\b(?! (button|drag)))", std::regex::icase);
  const std::regex polish(R"(\b(lew|praw)(e|a|y|ej|ym|o|ego)\b(?! przycisk))", std::regex::icase);
  for (int k = 0; k < lessonCount(); ++k)
    for (const LessonText* text : {&lesson(k).title, &lesson(k).body, &lesson(k).tryThis}) {
      EXPECT_FALSE(std::regex_search(text->en, english)) << "lesson " << k + 1 << ": " << text->en;
      EXPECT_FALSE(std::regex_search(text->pl, polish)) << "lesson " << k + 1 << ": " << text->pl;
    }
  // What it catches.
  EXPECT_TRUE(std::regex_search("the left egg has lost them", english));
  EXPECT_TRUE(std::regex_search("wracają po lewej", polish));
}

// Lesson 6 compares the two specular models on two Phong eggs at once.
TEST(CanvasWords, LessonSixShowsBothHighlightsAtOnce) {
  ViewerState state(defaultScene());
  state.startLesson(5);
  EXPECT_EQ(state.view.layout, Layout::Side);
  EXPECT_EQ(state.view.left, ComparisonSide(SideShading::Phong, SpecularModel::Blinn));
  EXPECT_EQ(state.view.right, ComparisonSide(SideShading::Phong, SpecularModel::Phong));
  // P over an egg keeps its specular model.
  state.setWindowSize(1280, 800);
  state.setSceneArea(0, 0, 1280, 800);
  state.onCursor({300, 400});
  state.setShading(Shading::Gouraud);
  EXPECT_EQ(state.view.left, ComparisonSide(SideShading::Gouraud, SpecularModel::Blinn));
  EXPECT_EQ(state.view.right, ComparisonSide(SideShading::Phong, SpecularModel::Phong));
}

}  // namespace
}  // namespace eggshade
