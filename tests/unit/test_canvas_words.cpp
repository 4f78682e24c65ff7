// What the viewer writes on the canvas (app/state/canvas_words.hpp) and the lessons' words about it:
// every view says what it shows, in English and in Polish, and no lesson names an egg by a side
// that a stacked layout does not have.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "app/state/canvas_words.hpp"
#include "app/state/lessons.hpp"
#include "app/state/messages.hpp"
#include "app/state/viewer_state.hpp"

namespace eggshade {
namespace {

// Each test speaks English unless it says otherwise.
class CanvasWords : public ::testing::Test {
 protected:
  void TearDown() override { setLanguage(Language::English); }
};

TEST_F(CanvasWords, EveryViewSaysWhatItShows) {
  ViewOptions view;
  EXPECT_EQ(viewNote(view), "");
  view.terms = kSpecularTerm;
  EXPECT_EQ(viewNote(view), "specular only");
  view.terms = kAmbientTerm | kDiffuseTerm;
  EXPECT_EQ(viewNote(view), "some terms only");
  view.terms = kAllTerms;
  view.solo = 1;
  EXPECT_EQ(viewNote(view), "light 2 alone");
  view.terms = kDiffuseTerm;
  EXPECT_EQ(viewNote(view), "diffuse only, light 2 alone");
  const std::string hint = hiddenPanelHint();
  EXPECT_EQ(lessonCaption(5), std::string("Lesson 6: ") + lesson(5).title.en);
  setLanguage(Language::Polish);
  EXPECT_EQ(viewNote(view), "tylko rozproszenie, tylko światło 2");
  EXPECT_NE(hiddenPanelHint(), hint);
  EXPECT_EQ(lessonCaption(0), std::string("Lekcja 1: ") + lesson(0).title.pl);
  setLanguage(Language::English);
  view.normalsView = true;  // the normals replace the lit egg: the terms do not show
  EXPECT_EQ(viewNote(view).rfind("normals as colours", 0), 0u);
  EXPECT_EQ(viewNote(view).find("only"), std::string::npos);
}

TEST_F(CanvasWords, EggsAreLabelledByTheirShadingAndWhereTheyDifferTheirSpecularModel) {
  Scene scene = defaultScene();
  EXPECT_EQ(lookLabel(lookOf(SideShading::Gouraud, scene), false), "Gouraud");
  FrameOptions o;
  const FramePlan single = planFrame(scene, o, 640, 400);
  EXPECT_FALSE(specularModelsDiffer(single));
  EXPECT_EQ(regionLabel(single.regions[0], false), "Phong");
  o.layout = Layout::Side;
  o.left = {SideShading::Phong, SpecularModel::Blinn};
  o.right = {SideShading::Phong, SpecularModel::Phong};
  const FramePlan side = planFrame(scene, o, 640, 400);
  ASSERT_TRUE(specularModelsDiffer(side));
  EXPECT_EQ(regionLabel(side.regions[0], true), "Phong, Blinn specular");
  o.layout = Layout::Difference;
  const FramePlan difference = planFrame(scene, o, 640, 400);
  EXPECT_TRUE(specularModelsDiffer(difference));
  EXPECT_EQ(regionLabel(difference.regions[0], true), "Phong, Blinn specular - Phong, Phong specular");
  setLanguage(Language::Polish);
  EXPECT_EQ(regionLabel(side.regions[1], true), "Phong, odbicie Phonga");
  EXPECT_EQ(lookLabel(lookOf(SideShading::Reference, scene), false), "Odniesienie (Phong, N = 1024)");
  EXPECT_EQ(lookLabel(lookOf(SideShading::Flat, scene), false), "Płaskie");
}

// Stacked (a tall window, a large UI scale) the eggs have no left and right: the lessons name
// them by their shading.
TEST_F(CanvasWords, NoLessonNamesAnEggByItsSide) {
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
TEST_F(CanvasWords, LessonSixShowsBothHighlightsAtOnce) {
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
