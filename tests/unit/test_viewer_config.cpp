// The viewer's configuration directory (app/state/viewer_config.hpp): where it is, that it is made only
// to write (never a missing HOME, mode 0700), and imgui.ini through the input and output rules.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/state/viewer_config.hpp"

namespace eggshade {
namespace {

namespace fs = std::filesystem;

// A fresh temporary directory, and HOME and XDG_CONFIG_HOME as a test sets them, restored after.
class ViewerConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[] = "/tmp/eggshade-config-XXXXXX";
    ASSERT_NE(::mkdtemp(name), nullptr);
    root_ = name;
    for (const char* v : {"HOME", "XDG_CONFIG_HOME"})
      if (const char* value = std::getenv(v)) saved_.emplace_back(v, value);
  }
  void TearDown() override {
    ::unsetenv("HOME");
    ::unsetenv("XDG_CONFIG_HOME");
    for (const auto& [name, value] : saved_) ::setenv(name.c_str(), value.c_str(), 1);
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  static unsigned mode(const fs::path& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 ? st.st_mode & 07777 : 0;
  }
  fs::path root_;
  std::vector<std::pair<std::string, std::string>> saved_;
};

TEST_F(ViewerConfigTest, AMissingHomeIsNeverCreated) {
  ::unsetenv("XDG_CONFIG_HOME");
  ::setenv("HOME", (root_ / "missing").c_str(), 1);
  ViewerConfig config;
  config.writeUiScale(1.5f);
  static_cast<void>(config.rememberRecentFile("/a.json", {}));
  EXPECT_FALSE(fs::exists(root_ / "missing"));
  EXPECT_EQ(config.readUiScale(), 1.0f);
}

TEST_F(ViewerConfigTest, TheDirectoryIsMadePrivateAndOnlyToWrite) {
  ::setenv("HOME", (root_ / "home").c_str(), 1);
  fs::create_directory(root_ / "home");
  {
    ViewerConfig config;
    static_cast<void>(config.readRecentFiles());
    static_cast<void>(config.readImGuiLayout({"eggshade"}));
    EXPECT_FALSE(fs::exists(root_ / "home" / ".config")) << "made by reading";
    config.writeUiScale(1.5f);
    EXPECT_EQ(mode(root_ / "home" / ".config"), 0700u);
    EXPECT_EQ(mode(root_ / "home" / ".config" / "eggshade"), 0700u);
    EXPECT_EQ(config.readUiScale(), 1.5f);
  }
  ::setenv("XDG_CONFIG_HOME", (root_ / "xdg").c_str(), 1);  // missing: made, as the XDG rules say
  ViewerConfig config;
  config.writeUiScale(2.0f);
  EXPECT_EQ(mode(root_ / "xdg"), 0700u);
  EXPECT_EQ(mode(root_ / "xdg" / "eggshade"), 0700u);
  ::setenv("XDG_CONFIG_HOME", (root_ / "no" / "xdg").c_str(), 1);  // what holds it is never made
  ViewerConfig deeper;
  deeper.writeUiScale(2.0f);
  EXPECT_FALSE(fs::exists(root_ / "no"));
}

TEST_F(ViewerConfigTest, UnknownWindowsAreDropped) {
  const std::string ini =
      "[Window][eggshade]\nPos=0,0\nSize=300,700\nCollapsed=0\n\n"
      "[Window][Debug##Default]\nPos=60,60\n\n"
      "[Window][Old panel]\nPos=1,1\n\n"
      "[Table][0xABCD,2]\nColumn 0 Width=4\n\n"
      "[Window][Probe]\nPos=700,0\n";
  EXPECT_EQ(keepKnownWindows(ini, {"eggshade", "Probe"}),
            "[Window][eggshade]\nPos=0,0\nSize=300,700\nCollapsed=0\n\n[Window][Probe]\nPos=700,0\n");
  EXPECT_EQ(keepKnownWindows("Pos=1,1\n[Window][eggshade\n[Window]x]\n", {"eggshade"}), "");
}

TEST_F(ViewerConfigTest, ImGuiIniIsReadBoundedAndWrittenAtomically) {
  ::setenv("XDG_CONFIG_HOME", root_.c_str(), 1);
  const fs::path ini = root_ / "eggshade" / "imgui.ini";
  {
    ViewerConfig config;
    EXPECT_EQ(config.readImGuiLayout({"eggshade"}), "");  // none yet: no warning, nothing made
    EXPECT_FALSE(fs::exists(ini.parent_path()));
    config.writeImGuiLayout("[Window][eggshade]\nPos=1,2\n[Window][Gone]\nPos=3,4\n", {"eggshade"});
    std::ifstream in(ini);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "[Window][eggshade]\nPos=1,2\n");
  }
  {
    ViewerConfig config;
    EXPECT_EQ(config.readImGuiLayout({"eggshade"}), "[Window][eggshade]\nPos=1,2\n");
  }
  // Larger than 64 KiB: refused with a warning, and not written over (let alone larger).
  const std::string huge(80 * 1024, '\n');
  std::ofstream(ini, std::ios::binary) << huge;
  {
    ViewerConfig config;
    EXPECT_EQ(config.readImGuiLayout({"eggshade"}), "");
    config.writeImGuiLayout("[Window][eggshade]\nPos=5,6\n", {"eggshade"});
    EXPECT_EQ(fs::file_size(ini), huge.size());
  }
  // A FIFO: refused unopened (opening it would wait for a writer forever), never written.
  fs::remove(ini);
  ASSERT_EQ(::mkfifo(ini.c_str(), 0600), 0);
  ViewerConfig config;
  EXPECT_EQ(config.readImGuiLayout({"eggshade"}), "");
  config.writeImGuiLayout("[Window][eggshade]\nPos=5,6\n", {"eggshade"});
  EXPECT_TRUE(fs::is_fifo(ini));
}

}  // namespace
}  // namespace eggshade
