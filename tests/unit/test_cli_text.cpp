// "Did you mean": the edit distance and when a name is close enough to suggest; the help's
// wrapping to 80 columns (continuation under the description, "(default X)" kept whole).
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "app/cli/cli_text.hpp"

namespace eggshade {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(editDistance("shading", "shading"), 0u);
  EXPECT_EQ(editDistance("shade", "shading"), 3u);
  EXPECT_EQ(editDistance("veiw", "view"), 1u);  // a swap is one edit
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("rendr", "render"), 1u);
}

TEST(ClosestName, SuggestsOnlyWhenClose) {
  const std::vector<std::string> options = {
      "--scene", "--width", "--height", "--shading", "--specular", "--subdivisions", "--x", "--y", "--help"};
  EXPECT_EQ(closestName("--shade", options), "--shading");
  EXPECT_EQ(closestName("--widht", options), "--width");
  EXPECT_EQ(closestName("--subdivision", options), "--subdivisions");
  EXPECT_EQ(closestName("--speculr", options), "--specular");
  EXPECT_FALSE(closestName("--frobnicate", options));
  EXPECT_FALSE(closestName("--z", options)) << "one letter is no evidence";
  EXPECT_FALSE(closestName("--foo", options));
  const std::vector<std::string> subcommands = {"view", "render", "bench", "probe", "mesh", "scene"};
  EXPECT_EQ(closestName("veiw", subcommands), "view");
  EXPECT_EQ(closestName("rendr", subcommands), "render");
  EXPECT_FALSE(closestName("compile", subcommands));
}

TEST(WrapHelp, EveryLineFitsAndContinuesUnderItsText) {
  const std::string option =
      "  --timings FILE              With --frames K: the full frame K times (scene included, as during an "
      "orbit); per-phase medians and p95 to FILE (JSON)";
  const std::string wrapped = wrapHelp(option + "\nshort line\n");
  std::istringstream lines(wrapped);
  std::string line, all;
  int count = 0;
  while (std::getline(lines, line)) {
    EXPECT_LE(line.size(), kHelpColumns) << line;
    if (count > 0 && line != "short line") {
      EXPECT_EQ(line.find_first_not_of(' '), 30u) << "under the description: " << line;
    }
    all += line.substr(line.find_first_not_of(' ')) + " ";
    ++count;
  }
  EXPECT_GE(count, 3);
  EXPECT_NE(wrapped.find("\nshort line\n"), std::string::npos);
  EXPECT_NE(all.find("per-phase medians and p95 to FILE (JSON)"), std::string::npos) << all;
  // A default stays with its option.
  const std::string withDefault =
      "  --samples INT               MSAA samples: 1 (off), 2, 4, 8 or 16, the more the smoother (default 4)";
  EXPECT_EQ(wrapHelp(withDefault).find("(default\n"), std::string::npos) << wrapHelp(withDefault);
  EXPECT_EQ(wrapHelp("fits\n"), "fits\n");
}

}  // namespace
}  // namespace eggshade
