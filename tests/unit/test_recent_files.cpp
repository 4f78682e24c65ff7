// The recent-files list's format and update (app/state/recent_files.hpp): any file name round-trips, an
// old list is still read, a damaged line is skipped, and two viewers saving in turn keep both files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "app/state/recent_files.hpp"

namespace eggshade {
namespace {

constexpr std::size_t kMax = 8;

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class RecentFilesOnDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/eggshade-recent-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir = pattern;
    list = dir + "/recent-scenes.txt";
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string dir, list;
};

}  // namespace

TEST(RecentFiles, ANameWithANewlineOrBackslashesRoundTrips) {
  const std::vector<std::string> names = {
      "/a/b.json",           "/x/new\nline.json", "/back\\slash\\n.json", "/ends with\\", "/\n",
      "/trailing newline\n", "/tab\there"};
  const std::string text = formatRecentFiles(names);
  EXPECT_EQ(text.rfind(std::string(kRecentFilesHeader) + "\n", 0), 0u);
  EXPECT_EQ(parseRecentFiles(text, kMax), names);
  // The newline never reaches the file raw: one line a name, after the header.
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), static_cast<long>(names.size() + 1));
}

TEST(RecentFiles, EveryByteButNulRoundTrips) {
  std::mt19937 random(27);
  for (int round = 0; round < 500; ++round) {
    std::vector<std::string> names;
    for (std::size_t k = 0; k < kMax; ++k) {
      std::string name = "/" + std::to_string(k);  // distinct, absolute
      const int length = static_cast<int>(random() % 40);
      for (int c = 0; c < length; ++c) name += static_cast<char>(1 + random() % 255);
      names.push_back(name);
    }
    ASSERT_EQ(parseRecentFiles(formatRecentFiles(names), kMax), names) << "round " << round;
  }
}

TEST(RecentFiles, NamesThatCannotBePathsAreNeitherWrittenNorRead) {
  const std::vector<std::string> names = {"", "relative.json", std::string("/nul\0byte.json", 14),
                                          "/ok.json"};
  EXPECT_EQ(parseRecentFiles(formatRecentFiles(names), kMax), std::vector<std::string>{"/ok.json"});
  const std::string header = std::string(kRecentFilesHeader) + "\n";
  EXPECT_EQ(parseRecentFiles(header + std::string("/nul\0.json\n/b\n", 14), kMax),
            std::vector<std::string>{"/b"});
}

TEST(RecentFiles, ADamagedEscapeSkipsThatLineOnly) {
  const std::string text = std::string(kRecentFilesHeader) + "\n/a\\x.json\n/b.json\n/c\\\n/d\\\\.json\n";
  EXPECT_EQ(parseRecentFiles(text, kMax), (std::vector<std::string>{"/b.json", "/d\\.json"}));
}

TEST(RecentFiles, AnOldListIsReadAsItIs) {
  // Before version 2: one name a line, a backslash literal, relative lines ignored.
  EXPECT_EQ(parseRecentFiles("/a.json\nrelative.json\n/b\\n.json\n\n/a.json\n", kMax),
            (std::vector<std::string>{"/a.json", "/b\\n.json"}));
}

TEST(RecentFiles, AtMostMaxNamesWithoutDuplicates) {
  std::string text;
  for (int k = 0; k < 20; ++k) text += "/f" + std::to_string(k % 12) + "\n";
  const std::vector<std::string> names = parseRecentFiles(text, kMax);
  ASSERT_EQ(names.size(), kMax);
  EXPECT_EQ(names.front(), "/f0");
  EXPECT_EQ(names.back(), "/f7");
  EXPECT_EQ(withNewest("/f5", names, kMax).front(), "/f5");
  EXPECT_EQ(withNewest("/f5", names, kMax).size(), kMax);
}

TEST_F(RecentFilesOnDisk, TwoViewersSavingInTurnKeepBothFiles) {
  // Two processes, each with the list it read at its start (empty), save in turn: the second
  // re-reads the file just before writing, so the first one's file stays in the list.
  const auto viewer = [&](const std::string& file) {
    const pid_t pid = fork();
    if (pid == 0) {
      const std::vector<std::string> atStart;  // what this viewer read when it started
      _exit(rememberRecentFileAt(list, file, atStart, kMax).front() == file ? 0 : 1);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  ASSERT_EQ(viewer("/home/a/first.json"), 0);
  ASSERT_EQ(viewer("/home/b/second.json"), 0);
  EXPECT_EQ(readRecentFilesAt(list, kMax),
            (std::vector<std::string>{"/home/b/second.json", "/home/a/first.json"}));
  // And the first viewer, saving again with its stale list, gets the second's file too.
  EXPECT_EQ(rememberRecentFileAt(list, "/home/a/first.json", {"/home/a/first.json"}, kMax),
            (std::vector<std::string>{"/home/a/first.json", "/home/b/second.json"}));
  EXPECT_EQ(readAll(list).rfind(kRecentFilesHeader, 0), 0u);
}

TEST_F(RecentFilesOnDisk, ANewlineInANameAddsNoOtherPath) {
  rememberRecentFileAt(list, "/tmp/evil\n/etc/passwd", {}, kMax);
  EXPECT_EQ(readRecentFilesAt(list, kMax), std::vector<std::string>{"/tmp/evil\n/etc/passwd"});
}

TEST_F(RecentFilesOnDisk, WithoutAFileTheViewersOwnListIsKept) {
  EXPECT_EQ(rememberRecentFileAt(list, "/n.json", {"/o.json"}, kMax),
            (std::vector<std::string>{"/n.json", "/o.json"}));
  EXPECT_EQ(readRecentFilesAt(list, kMax), (std::vector<std::string>{"/n.json", "/o.json"}));
  // An unwritable place: the merged list is still returned, nothing fails.
  EXPECT_EQ(rememberRecentFileAt(dir + "/missing/dir/list", "/n.json", {}, kMax),
            std::vector<std::string>{"/n.json"});
}

}  // namespace eggshade
