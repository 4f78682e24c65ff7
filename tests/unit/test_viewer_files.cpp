// The viewer's state and its files and values: saving and opening (a bad file, a FIFO), recent
// files, the lessons' scenes, the checks of typed values and the material presets.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <string>

#include "app/state/data_paths.hpp"
#include "app/state/viewer_presets.hpp"
#include "app/state/viewer_state.hpp"
#include "core/scene_json.hpp"
#include "viewer_state_fixture.hpp"

namespace eggshade {
namespace {

TEST_F(ViewerStateTest, SavingClearsTheUnsavedMarkAndNamesTheFile) {
  state.scene.material.shininess = 40;
  EXPECT_TRUE(state.unsaved());
  state.setSaved("/tmp/some dir/egg.json");
  EXPECT_FALSE(state.unsaved());
  EXPECT_EQ(state.windowTitle(), "eggshade - egg.json");
  EXPECT_EQ(state.recentFiles().front(), "/tmp/some dir/egg.json");
  state.scene.material.shininess = 41;
  EXPECT_EQ(state.windowTitle(), "eggshade - egg.json *");
  state.scene.material.shininess = 40;  // back to the saved state: nothing unsaved
  EXPECT_EQ(state.windowTitle(), "eggshade - egg.json");
  state.handle(character('g'), false, false);  // the shading mode is the view
  EXPECT_EQ(state.windowTitle(), "eggshade - egg.json");
}

TEST_F(ViewerStateTest, LoadingReplacesTheSceneAndResetsTheSelection) {
  state.handle(character('2'), false, false);
  Scene one = defaultScene();
  one.lights.resize(1);
  state.loaded(one, "one.json");
  EXPECT_EQ(state.scene, one);
  EXPECT_EQ(state.selectedLight(), 0);
  EXPECT_FALSE(state.unsaved());
}

TEST_F(ViewerStateTest, RecentFilesAreMostRecentFirstWithoutDuplicates) {
  state.setRecentFiles({"/s/a", "/s/b", "/s/c"});
  EXPECT_EQ(state.recentFiles(), (std::vector<std::string>{"/s/a", "/s/b", "/s/c"}));
  state.addRecentFile("/s/c");
  EXPECT_EQ(state.recentFiles(), (std::vector<std::string>{"/s/c", "/s/a", "/s/b"}));
  for (int k = 0; k < 20; ++k) state.addRecentFile("/s/f" + std::to_string(k));
  EXPECT_EQ(state.recentFiles().size(), ViewerState::kMaxRecent);
  EXPECT_EQ(state.recentFiles().front(), "/s/f19");
}

TEST_F(ViewerStateTest, RecentFilesAreKeptAbsoluteSoTheyOpenFromAnywhere) {
  const std::string cwd = std::filesystem::current_path().string();
  state.addRecentFile("scenes/../egg.json");
  EXPECT_EQ(state.recentFiles().front(), cwd + "/egg.json");
  state.addRecentFile(cwd + "/egg.json");  // the same file: no duplicate
  EXPECT_EQ(state.recentFiles().size(), 1u);
}

TEST_F(ViewerStateTest, ALessonStartsFromItsExampleScene) {
  // The example scenes as the viewer finds them (app/state/data_paths.hpp): here the build tree's.
  const std::filesystem::path file = exampleScenesDirectory() / "lost-highlight.json";
  ASSERT_TRUE(std::filesystem::is_regular_file(file)) << file;
  Scene expected = loadSceneFile(file.string());
  expected.subdivisions = 8;  // what lesson 4 is about, on top of its example
  state.startLesson(3);
  EXPECT_EQ(state.scene, expected);
  EXPECT_NE(state.scene.lights, defaultScene().lights);
  EXPECT_EQ(state.view.comparison.layout, Layout::Side);
  state.startLesson(1);  // a lesson without an example starts from the defaults' lights (dimmed)
  ASSERT_EQ(state.scene.lights.size(), defaultScene().lights.size());
  for (std::size_t k = 0; k < state.scene.lights.size(); ++k) {
    EXPECT_EQ(state.scene.lights[k].azimuth, defaultScene().lights[k].azimuth);
    EXPECT_EQ(state.scene.lights[k].diffuse, 0.7 * defaultScene().lights[k].diffuse);
  }
}

TEST_F(ViewerStateTest, ALessonSetsUpItsSceneAndLeavingItBringsTheOldOneBack) {
  state.scene.material.shininess = 33;  // the user's own edit
  state.view.wireframe = true;
  const Scene mine = state.scene;
  state.startLesson(3);  // Gouraud's lost highlight
  EXPECT_EQ(state.lesson(), 3);
  EXPECT_EQ(state.scene.subdivisions, 8);
  EXPECT_EQ(state.view.comparison.layout, Layout::Side);
  EXPECT_FALSE(state.view.wireframe);
  EXPECT_NE(state.windowTitle().find("lesson 4"), std::string::npos) << state.windowTitle();
  state.startLesson(4);  // another lesson keeps the scene from before the first
  state.scene.subdivisions = 40;
  state.leaveLesson();
  EXPECT_EQ(state.lesson(), -1);
  EXPECT_EQ(state.scene, mine);
  EXPECT_TRUE(state.view.wireframe);
  EXPECT_EQ(state.view.comparison.layout, Layout::Single);
  EXPECT_TRUE(state.unsaved()) << "the user's own edit is still unsaved";
  for (int k = 0; k < lessonCount(); ++k) {
    state.startLesson(k);
    EXPECT_NE(std::string(lesson(k).title.in(Language::Polish)), lesson(k).title.in(Language::English)) << k;
    // A lesson's scene is a valid scene file.
    EXPECT_EQ(parseScene(sceneToJson(state.scene), "lesson"), state.scene) << k;
  }
}

TEST_F(ViewerStateTest, OFocusesTheOpenFieldAndShowsThePanel) {
  state.view.panelVisible = false;
  state.handle(character('o'), false, false);
  EXPECT_TRUE(state.view.panelVisible);
  EXPECT_TRUE(state.takeOpenFocusRequest());
  EXPECT_FALSE(state.takeOpenFocusRequest());
}

TEST_F(ViewerStateTest, OpeningABadFileKeepsTheSceneAndSaysWhy) {
  const std::string path = ::testing::TempDir() + "eggshade-bad-open.json";
  {
    std::ofstream out(path);
    out << R"({"lights":[{"attenuation":{"linear":-1}}]})";
  }
  state.scene.material.shininess = 33;  // an unsaved edit that must survive
  const Scene before = state.scene;
  const auto error = state.openFile(path);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find(path), std::string::npos) << *error;
  EXPECT_NE(error->find("lights[0].attenuation.linear"), std::string::npos) << *error;
  EXPECT_EQ(error->find('\n'), std::string::npos) << "one line";
  EXPECT_EQ(state.scene, before);
  EXPECT_TRUE(state.unsaved());
  EXPECT_EQ(state.scenePath(), "");
  EXPECT_TRUE(state.recentFiles().empty());
  EXPECT_TRUE(state.openFile(path + ".missing")) << "an unreadable file too";
  EXPECT_EQ(state.scene, before);
  // And a good file is opened.
  {
    std::ofstream out(path);
    out << R"({"material":{"shininess":64}})";
  }
  EXPECT_FALSE(state.openFile(path));
  EXPECT_EQ(state.scene.material.shininess, 64);
  EXPECT_EQ(state.scenePath(), path);
  EXPECT_FALSE(state.unsaved());
  std::remove(path.c_str());
}

TEST_F(ViewerStateTest, OpeningAFifoNeitherBlocksNorChangesTheScene) {
  // open(2) of a FIFO blocks until a writer comes: the viewer's window would freeze (docs/robustness.md,
  // "Robustness rules"). It is refused before it is opened.
  const std::string path = ::testing::TempDir() + "eggshade-open-fifo.json";
  std::remove(path.c_str());
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  state.scene.camera.azimuth = 33;
  const Scene before = state.scene;
  auto opening = std::async(std::launch::async, [&] { return state.openFile(path); });
  if (opening.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    ADD_FAILURE() << "Open of a FIFO blocked";
    const int writer = ::open(path.c_str(), O_WRONLY | O_NONBLOCK);  // lets the reader go on
    if (writer >= 0) ::close(writer);
  }
  const auto error = opening.get();
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("is a FIFO (named pipe), not a regular file"), std::string::npos) << *error;
  EXPECT_EQ(state.scene, before);
  std::remove(path.c_str());
}

TEST(TypedValues, AreCheckedByTheScenesRulesAndRefusedWithTheirMessage) {
  double shininess = 300;
  auto m = acceptEdit("material.shininess", rules::kShininess, shininess, 20);
  ASSERT_TRUE(m);
  EXPECT_EQ(shininess, 20) << "refused: the previous value stays";
  EXPECT_EQ(*m, "material.shininess: must be a number 0-128 (got 300); kept 20");
  double ok = 128;
  EXPECT_FALSE(acceptEdit("material.shininess", rules::kShininess, ok, 20));
  EXPECT_EQ(ok, 128);
  double distance = 0;
  EXPECT_TRUE(acceptEdit("lights[0].distance", rules::kLightDistance, distance, 10));
  EXPECT_EQ(distance, 10);
  double azimuth = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(acceptEdit("camera.azimuth", rules::kAngle, azimuth, -45));
  EXPECT_EQ(azimuth, -45);
}

TEST(TypedValues, SubdivisionsAreEvenAndBounded) {
  for (int typed : {65, 2, 5000, -4}) {
    int n = typed;
    const auto m = acceptSubdivisionsEdit(n, 64);
    ASSERT_TRUE(m) << typed;
    EXPECT_EQ(n, 64) << typed;
    EXPECT_NE(m->find("an even integer 4-2048 (got " + std::to_string(typed) + ")"), std::string::npos) << *m;
  }
  int n = 66;
  EXPECT_FALSE(acceptSubdivisionsEdit(n, 64));
  EXPECT_EQ(n, 66);
}

TEST(TypedValues, ColoursAreNonNegative) {
  Colour c{-1, 0.5, 3};
  const auto m = acceptColourEdit("material.diffuse", c, Colour(1, 1, 1));
  ASSERT_TRUE(m);
  EXPECT_EQ(c, Colour(1, 1, 1));
  EXPECT_NE(m->find("material.diffuse: must be three finite numbers >= 0"), std::string::npos) << *m;
  Colour bright{0, 0.5, 3};  // above 1 is allowed
  EXPECT_FALSE(acceptColourEdit("material.diffuse", bright, Colour(1, 1, 1)));
  EXPECT_EQ(bright, Colour(0, 0.5, 3));
}

TEST(TypedValues, AllZeroOrNegativeAttenuationIsRefused) {
  const Attenuation before{};
  Attenuation a{0, 0, 0};
  const auto m = acceptAttenuationEdit("lights[0].attenuation", a, before);
  ASSERT_TRUE(m);
  EXPECT_EQ(a, before);
  EXPECT_NE(m->find("must not all be zero"), std::string::npos) << *m;
  Attenuation negative{-1, 0.1, 0};
  EXPECT_TRUE(acceptAttenuationEdit("lights[0].attenuation", negative, before));
  EXPECT_EQ(negative, before);
  Attenuation quadraticOnly{0, 0, 0.01};
  EXPECT_FALSE(acceptAttenuationEdit("lights[0].attenuation", quadraticOnly, before));
  EXPECT_EQ(quadraticOnly.quadratic, 0.01);
}

TEST(TypedValues, ValuesThatWouldOverflowTheRenderersFloatsAreRefused) {
  // The scene file's rules (docs/robustness.md), applied to what the panel types.
  Colour c{2e6, 0.5, 1e308};
  const auto colour = acceptColourEdit("material.diffuse", c, Colour(1, 1, 1));
  ASSERT_TRUE(colour);
  EXPECT_EQ(c, Colour(1, 1, 1));
  EXPECT_NE(colour->find("at most 1e6"), std::string::npos) << *colour;
  Colour edge{1e6, 0, 1e6};
  EXPECT_FALSE(acceptColourEdit("material.diffuse", edge, Colour(1, 1, 1)));
  const Attenuation before{};
  Attenuation weak{0, 5e-324, 1e-13};
  const auto tooWeak = acceptAttenuationEdit("lights[0].attenuation", weak, before);
  ASSERT_TRUE(tooWeak);
  EXPECT_EQ(weak, before);
  EXPECT_NE(tooWeak->find("nor all below 1e-12"), std::string::npos) << *tooWeak;
  Attenuation weakest{0, 0, 1e-12};
  EXPECT_FALSE(acceptAttenuationEdit("lights[0].attenuation", weakest, before));
  Attenuation strong{1e7, 0, 0};
  EXPECT_TRUE(acceptAttenuationEdit("lights[0].attenuation", strong, before));
  EXPECT_EQ(strong, before);
  double distance = 1e308;
  const auto far = acceptEdit("lights[1].distance", rules::kLightDistance, distance, 10);
  ASSERT_TRUE(far);
  EXPECT_EQ(distance, 10);
  EXPECT_NE(far->find("at most 1e6"), std::string::npos) << *far;
  double farthest = 1e6;
  EXPECT_FALSE(acceptEdit("lights[1].distance", rules::kLightDistance, farthest, 10));
}

TEST(MaterialPresets, AreValidSceneMaterialsAndStartWithTheReportsDefault) {
  const auto& presets = materialPresets();
  ASSERT_GE(presets.size(), 4u);
  EXPECT_STREQ(presets.front().name, "report default");
  Scene reference = defaultScene();
  EXPECT_TRUE(presets.front().material.shininess == reference.material.shininess);
  for (const MaterialPreset& p : presets) {
    Scene s = defaultScene();
    s.material = p.material;
    // Valid by the scene's rules (the parser checks them), and it survives a scene file round
    // trip, so a saved preset reloads as itself.
    EXPECT_EQ(parseScene(sceneToJson(s), "preset"), s) << p.name;
  }
}

}  // namespace
}  // namespace eggshade
