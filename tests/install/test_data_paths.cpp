// Where the example scenes are found (src/app/state/data_paths.hpp): beside an installed binary under
// any prefix, in the build tree, through XDG_DATA_DIRS, in that order; and which files list.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "app/state/build_info.hpp"
#include "app/state/data_paths.hpp"

namespace eggshade {
namespace {
namespace fs = std::filesystem;

class DataPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("eggshade-data-paths-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // A directory (with parents) under the temporary root.
  fs::path dir(const std::string& relative) {
    fs::create_directories(root_ / relative);
    return root_ / relative;
  }
  void touch(const fs::path& p) { std::ofstream(p) << "{}\n"; }

  fs::path root_;
};

TEST_F(DataPaths, InstalledLayoutIsFoundBesideTheBinaryUnderAnyPrefix) {
  EXPECT_STREQ(build_info::kDataDirFromBinary, "../share/eggshade");  // GNUInstallDirs' defaults
  const fs::path scenes = dir("opt/egg/share/eggshade/scenes");
  EXPECT_EQ(findExampleScenesDirectory(root_ / "opt/egg/bin/eggshade", ""), scenes);
  // Moved as a whole, the tree still finds its own scenes.
  fs::rename(root_ / "opt/egg", root_ / "elsewhere");
  dir("elsewhere/bin");
  EXPECT_EQ(findExampleScenesDirectory(root_ / "elsewhere/bin/eggshade", ""),
            root_ / "elsewhere/share/eggshade/scenes");
}

TEST_F(DataPaths, BuildTreeLayoutIsFoundBesideTheBinary) {
  const fs::path scenes = dir("build/share/eggshade/scenes");
  EXPECT_EQ(findExampleScenesDirectory(root_ / "build/eggshade", ""), scenes);
}

TEST_F(DataPaths, InstalledLayoutComesBeforeTheBuildTreeAndXdg) {
  dir("p/bin/share/eggshade/scenes");  // a build-tree-like directory beside an installed binary
  dir("xdg/eggshade/scenes");
  const fs::path installed = dir("p/share/eggshade/scenes");
  const std::string xdg = (root_ / "xdg").string();
  EXPECT_EQ(findExampleScenesDirectory(root_ / "p/bin/eggshade", xdg.c_str()), installed);
  fs::remove_all(installed);
  EXPECT_EQ(findExampleScenesDirectory(root_ / "p/bin/eggshade", xdg.c_str()),
            root_ / "p/bin/share/eggshade/scenes");
  fs::remove_all(root_ / "p/bin/share");
  EXPECT_EQ(findExampleScenesDirectory(root_ / "p/bin/eggshade", xdg.c_str()), root_ / "xdg/eggshade/scenes");
}

TEST_F(DataPaths, XdgDataDirsAreSearchedInOrderSkippingEmptyAndRelativeEntries) {
  const fs::path second = dir("b/eggshade/scenes");
  dir("c/eggshade/scenes");
  dir("a");  // no scenes there
  const std::string xdg = "::relative/dir:" + (root_ / "a").string() + ":" + (root_ / "b").string() + ":" +
                          (root_ / "c").string() + ":";
  EXPECT_EQ(findExampleScenesDirectory(root_ / "nowhere/bin/eggshade", xdg.c_str()), second);
  EXPECT_EQ(findExampleScenesDirectory(fs::path(), xdg.c_str()), second);  // no binary known
}

TEST_F(DataPaths, NothingFoundIsEmpty) {
  const std::string xdg = (root_ / "none").string();
  EXPECT_EQ(findExampleScenesDirectory(root_ / "bin/eggshade", xdg.c_str()), fs::path());
  // A file where the directory should be is not a directory of scenes.
  dir("q/share/eggshade");
  touch(root_ / "q/share/eggshade/scenes");
  EXPECT_EQ(findExampleScenesDirectory(root_ / "q/bin/eggshade", xdg.c_str()), fs::path());
}

TEST_F(DataPaths, SceneFilesAreTheJsonFilesSortedByName) {
  const fs::path d = dir("scenes");
  for (const char* name : {"gold.json", "brass.json", "notes.txt", "lab-report.json", "backup.json~"})
    touch(d / name);
  dir("scenes/folder.json");  // a directory, not a scene
  const std::vector<fs::path> expected = {d / "brass.json", d / "gold.json", d / "lab-report.json"};
  EXPECT_EQ(sceneFilesIn(d), expected);
  EXPECT_TRUE(sceneFilesIn(fs::path()).empty());
  EXPECT_TRUE(sceneFilesIn(root_ / "missing").empty());
}

TEST(DataPathsOfThisBuild, TheSourceTreesExamplesAreFoundFromTheBuildTree) {
  // The build tree links build/share/eggshade/scenes to assets/scenes (cmake/BuildInfo.cmake).
  const fs::path scenes = fs::path(EGGSHADE_BUILD_DIR) / "share/eggshade/scenes";
  EXPECT_EQ(findExampleScenesDirectory(fs::path(EGGSHADE_BUILD_DIR) / "eggshade", "/nonexistent"), scenes);
  EXPECT_GE(sceneFilesIn(scenes).size(), 5u) << "assets/scenes should hold the example scenes";
}

}  // namespace
}  // namespace eggshade
