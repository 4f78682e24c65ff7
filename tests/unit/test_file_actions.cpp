// The document's commands (src/app/file_actions.hpp) as the panel asks for them, on the desktop
// and in the page alike: opening and saving with their outcome and toasts, an example scene
// opened through the unsaved-changes dialog, a light rig, a material preset and "reset all" as
// one named undo step each.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/state/file_actions.hpp"
#include "app/state/light_rigs.hpp"
#include "app/state/viewer_presets.hpp"
#include "app/state/viewer_state.hpp"
#include "core/scene_json.hpp"

namespace eggshade {
namespace {

// The page's kind of files (paths() false): what was written, where it went, or a failure.
class FakeFiles final : public FileActions {
 public:
  std::string write(const std::string& path, const Scene& scene) override {
    if (fail) throw std::runtime_error(path + ": cannot save there");
    written.emplace_back(path, scene);
    return path + " (your downloads)";
  }
  std::string shownName(const std::string& path) const override {
    return std::filesystem::path(path).filename().string();
  }
  bool paths() const override { return false; }
  void chooseFileToOpen() override { ++chooserOpened; }
  bool quits() const override { return false; }
  bool canShare() const override { return true; }
  std::string share(const ViewerState&) override { return "shared"; }
  bool fail = false;
  int chooserOpened = 0;
  std::vector<std::pair<std::string, Scene>> written;
};

class FileActionsTest : public ::testing::Test {
 protected:
  FileActionsTest() : state(defaultScene()) {
    folder = std::filesystem::temp_directory_path() / ("eggshade-file-actions-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    Scene example = defaultScene();
    example.material.shininess = 64;
    saveSceneFile((folder / "example.json").string(), example);
  }
  ~FileActionsTest() override { std::filesystem::remove_all(folder); }
  void commit() { state.commitChange(false, clock += 2.0); }
  // What the panel does with the state's file requests in the page (panel_files.cpp).
  std::optional<FileOutcome> carryOutRequest() {
    const std::optional<ViewerState::FileRequest> request = state.takeFileRequest();
    if (!request) return std::nullopt;
    if (request->kind == ViewerState::FileRequest::Kind::Open)
      return openDocument(state, request->path, files);
    return saveDocument(state, proposedSaveName(state, request->target), request->target, files);
  }
  std::string lastToast() const {
    return state.toasts.shown().empty() ? "" : state.toasts.shown().back().text;
  }
  ViewerState state;
  FakeFiles files;
  std::filesystem::path folder;
  double clock = 0;
};

TEST_F(FileActionsTest, AnExampleOverUnsavedChangesAsksFirstThenOpensWithAToast) {
  const std::string example = (folder / "example.json").string();
  state.scene.srgb = true;  // an edit: unsaved
  commit();
  ASSERT_TRUE(state.unsaved());
  state.requestOpen(example);  // what the Scene section's Examples do, in the page too
  ASSERT_TRUE(state.unsavedDialog());
  EXPECT_EQ(state.unsavedDialog()->path, example);
  EXPECT_FALSE(carryOutRequest()) << "opened before the dialog was answered";
  state.answerUnsavedDialog(ViewerState::DialogAnswer::Discard);
  const std::optional<FileOutcome> opened = carryOutRequest();
  ASSERT_TRUE(opened);
  EXPECT_FALSE(opened->failed) << opened->message;
  EXPECT_EQ(opened->message, "opened example.json");  // the page names the file, not its path
  EXPECT_EQ(lastToast(), "opened example.json");
  EXPECT_EQ(state.scene.material.shininess, 64);
  EXPECT_EQ(state.scenePath(), example);
  EXPECT_FALSE(state.unsaved());
}

TEST_F(FileActionsTest, SaveInTheDialogDownloadsThenOpens) {
  state.scene.srgb = true;
  commit();
  state.requestOpen((folder / "example.json").string());
  state.answerUnsavedDialog(ViewerState::DialogAnswer::Save);
  const std::optional<FileOutcome> saved = carryOutRequest();
  ASSERT_TRUE(saved);
  EXPECT_EQ(saved->message, "saved scene.json (your downloads)");
  ASSERT_EQ(files.written.size(), 1u);
  EXPECT_TRUE(files.written[0].second.srgb);
  const std::optional<FileOutcome> opened = carryOutRequest();  // the open that waited for the save
  ASSERT_TRUE(opened);
  EXPECT_EQ(state.scene.material.shininess, 64);
}

TEST_F(FileActionsTest, AFailedSaveSaysWhyAndDropsWhatWaited) {
  state.scene.srgb = true;
  commit();
  state.requestClose();
  ASSERT_TRUE(state.unsavedDialog());
  state.answerUnsavedDialog(ViewerState::DialogAnswer::Save);
  files.fail = true;
  const std::optional<FileOutcome> saved = carryOutRequest();
  ASSERT_TRUE(saved);
  EXPECT_TRUE(saved->failed);
  EXPECT_EQ(saved->message, "scene.json: cannot save there");
  EXPECT_EQ(lastToast(), saved->message);
  EXPECT_FALSE(state.quitRequested());
  EXPECT_TRUE(state.unsaved());
}

TEST_F(FileActionsTest, ABadFileLeavesTheSceneAndSaysTheReadersLine) {
  const std::string bad = (folder / "bad.json").string();
  std::ofstream(bad) << R"({"camera": {"elevation": 95}})";
  const FileOutcome outcome = openDocument(state, bad, files);
  EXPECT_TRUE(outcome.failed);
  EXPECT_NE(outcome.message.find("camera.elevation"), std::string::npos) << outcome.message;
  EXPECT_EQ(lastToast(), outcome.message);
  EXPECT_EQ(state.scene, defaultScene());
  EXPECT_TRUE(state.scenePath().empty());
}

TEST_F(FileActionsTest, ALessonsCopyIsSavedUnderItsOwnName) {
  EXPECT_EQ(proposedSaveName(state, ViewerState::SaveTarget::UserScene), "scene.json");
  state.startLesson(2);
  state.requestSave(false);
  const std::optional<FileOutcome> saved = carryOutRequest();
  ASSERT_TRUE(saved);
  EXPECT_EQ(saved->message, "saved a copy of the lesson's scene: lesson-3.json (your downloads)");
  EXPECT_TRUE(state.scenePath().empty());  // the user's scene has still no file
}

TEST_F(FileActionsTest, ARigIsOneNamedStepAndKeepsTheSelectionOnALight) {
  const LightRig& threePoint = lightRigs()[2];
  applyLightRig(state, threePoint);
  commit();
  EXPECT_EQ(state.history().undoCount(), 1u);
  EXPECT_EQ(state.history().undoName(), "light rig: three-point");
  EXPECT_EQ(matchingRig(state.scene.lights), &threePoint);
  // A rig with fewer lights than the selected and the soloed one: both move to a light it has.
  state.selectLight(2);
  state.toggleSolo(2);
  const LightRig& one = lightRigs()[3];
  ASSERT_EQ(one.lights.size(), 1u);
  applyLightRig(state, one);
  commit();
  EXPECT_EQ(state.selectedLight(), 0);
  EXPECT_EQ(state.view.solo, -1);
  EXPECT_EQ(state.history().undoCount(), 2u);
  state.undo();
  state.undo();
  EXPECT_EQ(state.scene.lights, defaultScene().lights);
  EXPECT_EQ(matchingRig(state.scene.lights), &lightRigs()[0]);  // the report's red and blue
}

TEST_F(FileActionsTest, APresetIsOneNamedStep) {
  const MaterialPreset& preset = materialPresets()[1];
  applyMaterialPreset(state, preset);
  commit();
  EXPECT_EQ(state.scene.material, preset.material);
  EXPECT_EQ(state.history().undoName(), std::string("material: ") + preset.name);
}

TEST_F(FileActionsTest, ResetAllIsANamedStepWhereverItIsAsked) {
  state.scene.material.shininess = 90;
  commit();
  state.run(Action::ResetAll);  // Edit > Reset all, and the Scene section's button
  commit();
  EXPECT_EQ(state.history().undoName(), "reset all");
  state.scene.material.shininess = 91;
  commit();
  state.resetAll();
  commit();
  EXPECT_EQ(state.history().undoName(), "reset all");
  EXPECT_TRUE(state.undo());
  EXPECT_EQ(state.scene.material.shininess, 91);
}

}  // namespace
}  // namespace eggshade
