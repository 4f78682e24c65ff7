// The file browser's logic (app/state/file_browser): folders first then scene files, a huge
// folder cut at the cap in order, and its keys and choices.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/state/file_browser.hpp"

namespace eggshade {
namespace {

class FileBrowserTest : public ::testing::Test {
 protected:
  FileBrowserTest() {
    root = std::filesystem::temp_directory_path() / ("eggshade-browser-" + std::to_string(::getpid()));
    std::filesystem::remove_all(root);
    std::filesystem::create_directories(root / "Scenes");
    std::filesystem::create_directories(root / "art");
    std::filesystem::create_directories(root / ".hidden");
    for (const char* f : {"b.json", "A.JSON", "notes.txt", ".secret.json", "Scenes/inner.json"})
      std::ofstream(root / f) << "{}";
  }
  ~FileBrowserTest() override { std::filesystem::remove_all(root); }
  std::filesystem::path root;
};

TEST_F(FileBrowserTest, ListsFoldersFirstThenSceneFiles) {
  std::string error;
  const std::vector<BrowserEntry> entries = listSceneFolder(root.string(), error);
  EXPECT_TRUE(error.empty());
  const std::vector<BrowserEntry> expected = {
      {"art", true}, {"Scenes", true}, {"A.JSON", false}, {"b.json", false}};
  EXPECT_EQ(entries, expected);
  listSceneFolder((root / "missing").string(), error);
  EXPECT_NE(error.find("cannot be listed"), std::string::npos);
}

TEST_F(FileBrowserTest, AHugeFolderIsListedUpToTheCapInOrder) {
  const std::filesystem::path big = root / "big";
  std::filesystem::create_directory(big);
  const std::size_t files = kMaxListedEntries + 5;
  for (std::size_t k = 0; k < files; ++k) std::ofstream(big / ("s" + std::to_string(100000 + k) + ".json"));
  std::string error;
  std::size_t omitted = 0;
  const std::vector<BrowserEntry> entries = listSceneFolder(big.string(), error, &omitted);
  ASSERT_EQ(entries.size(), kMaxListedEntries);
  EXPECT_EQ(omitted, 5u);
  // The first ones in order are kept (not the directory's own order).
  EXPECT_EQ(entries.front().name, "s100000.json");
  EXPECT_EQ(entries.back().name, "s" + std::to_string(100000 + kMaxListedEntries - 1) + ".json");
  FileBrowser b;
  b.start(FileBrowser::Mode::Open, big.string());
  EXPECT_EQ(b.omitted(), 5u);
}

TEST_F(FileBrowserTest, KeysAndChoices) {
  FileBrowser b;
  b.start(FileBrowser::Mode::Open, root.string());
  b.moveSelection(+1);           // art/
  b.moveSelection(+1);           // Scenes/
  EXPECT_FALSE(b.accept(true));  // a folder is entered, nothing chosen
  EXPECT_EQ(b.folder(), (root / "Scenes").string());
  b.moveSelection(+1);
  EXPECT_EQ(b.name, "inner.json");
  EXPECT_EQ(b.accept(), (root / "Scenes" / "inner.json").string());
  b.up();
  EXPECT_EQ(b.folder(), root.string());
  b.name = "Scenes/../b.json";  // a typed path, relative to the folder
  EXPECT_EQ(b.accept(), (root / "b.json").string());
  FileBrowser save;
  save.start(FileBrowser::Mode::Save, root.string(), "scene.json");
  save.name = "new";
  EXPECT_EQ(save.accept(), (root / "new.json").string());  // a scene file's extension added
  save.name = "art";
  EXPECT_FALSE(save.accept());  // a folder's name: it is entered
  EXPECT_EQ(save.folder(), (root / "art").string());
}

}  // namespace
}  // namespace eggshade
