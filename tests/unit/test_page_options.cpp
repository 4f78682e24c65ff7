// The browser page's address: query parameters give the command line's values and messages,
// #scene= carries a scene file in base64url with the scene parser's messages.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/cli.hpp"
#include "app/cli/page_options.hpp"
#include "core/scene_json.hpp"

namespace eggshade {
namespace {

// What `eggshade ARGS...` prints on stderr (one line, without its newline).
std::string commandLineError(std::vector<std::string> args) {
  args.insert(args.begin(), "eggshade");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  std::ostringstream errors;
  std::streambuf* const saved = std::cerr.rdbuf(errors.rdbuf());
  const ParseResult parsed = parseCommandLine(static_cast<int>(argv.size()), argv.data());
  std::cerr.rdbuf(saved);
  EXPECT_FALSE(parsed.invocation.has_value());
  std::string line = errors.str();
  if (!line.empty() && line.back() == '\n') line.pop_back();
  return line;
}

// The page's message for an address, with the prefix the page's title puts before it.
std::string pageError(const std::string& search, const std::string& hash = "") {
  try {
    parsePageAddress(search, hash);
  } catch (const std::exception& e) {
    return std::string("eggshade: error: ") + e.what();
  }
  ADD_FAILURE() << search << hash << " was accepted";
  return {};
}

TEST(PageOptions, AnEmptyAddressIsTheDefaultSceneFittedToTheWindow) {
  for (const char* search : {"", "?", "?&"}) {
    const PageOptions page = parsePageAddress(search, "");
    EXPECT_EQ(page.scene, defaultScene());
    EXPECT_FALSE(page.widthGiven);
    EXPECT_FALSE(page.heightGiven);
    EXPECT_TRUE(page.panel);
    EXPECT_EQ(page.common.comparison.terms, 7);
    EXPECT_FALSE(page.common.samples.has_value());
  }
}

TEST(PageOptions, QueryParametersAreTheCommonOptions) {
  const PageOptions page = parsePageAddress(
      "?shading=gouraud&subdivisions=12&width=640&height=400&samples=2&terms=specular&specular=phong&panel=0",
      "");
  EXPECT_EQ(page.scene.shading, Shading::Gouraud);
  EXPECT_EQ(page.scene.subdivisions, 12);
  EXPECT_EQ(page.scene.specularModel, SpecularModel::Phong);
  EXPECT_EQ(page.common.width, 640);
  EXPECT_EQ(page.common.height, 400);
  EXPECT_TRUE(page.widthGiven && page.heightGiven);
  EXPECT_EQ(page.common.samples, 2);
  EXPECT_EQ(page.common.comparison.terms, 4);
  EXPECT_FALSE(page.panel);
  // Percent-encoding and '+' are decoded as browsers write them.
  EXPECT_EQ(parsePageAddress("?shading=gour%61ud", "").scene.shading, Shading::Gouraud);
}

TEST(PageOptions, BadValuesGetTheCommandLinesMessage) {
  struct Case {
    std::string search;
    std::vector<std::string> args;
  };
  const std::vector<Case> cases = {{"?subdivisions=13", {"view", "--subdivisions", "13"}},
                                   {"?width=0", {"view", "--width", "0"}},
                                   {"?height=99999", {"view", "--height", "99999"}},
                                   {"?width=12abc", {"view", "--width", "12abc"}},
                                   {"?shading=toon", {"view", "--shading", "toon"}},
                                   {"?samples=3", {"view", "--samples", "3"}},
                                   {"?terms=glow", {"view", "--terms", "glow"}}};
  for (const Case& c : cases) {
    const std::string expected = commandLineError(c.args);
    ASSERT_EQ(expected.rfind("eggshade: error: ", 0), 0u) << expected;
    EXPECT_EQ(pageError(c.search), expected) << c.search;
  }
  // A value that looks like a flag stays a value.
  EXPECT_EQ(pageError("?width=--help"), commandLineError({"view", "--width=--help"}));
}

// The page's parameters and `eggshade view`'s options, kept in step: each view-option parameter is
// an option of `view` (it is handed to its parser), and each option of `view` is a parameter or
// one the page has no use for; a new option of `view` fails here until it is one or the other.
TEST(PageOptions, TheParametersAreTheOptionsOfViewThePageCanUse) {
  std::vector<std::string> args = {"eggshade", "view", "--help"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  // The help is written to file descriptor 1 itself (core/standard_output.hpp): into a file here.
  const std::string path = testing::TempDir() + "view-help.txt";
  const int file = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ASSERT_GE(file, 0);
  const int savedOutput = ::dup(1);
  ::dup2(file, 1);
  const ParseResult parsed = parseCommandLine(static_cast<int>(argv.size()), argv.data());
  ::dup2(savedOutput, 1);
  ::close(savedOutput);
  ::close(file);
  ASSERT_FALSE(parsed.invocation.has_value());
  std::ifstream help(path);
  std::vector<std::string> options;  // "  --name ..." lines of the help's Options section
  std::stringstream lines;
  lines << help.rdbuf();
  for (std::string line; std::getline(lines, line) && line.rfind("Viewer controls", 0) != 0;) {
    const std::size_t dashes = line.find("--");
    if (line.rfind("  ", 0) != 0 || dashes == std::string::npos || line.find_first_not_of(" -h,") < dashes)
      continue;
    options.push_back(line.substr(dashes + 2, line.find_first_of(" =", dashes) - dashes - 2));
  }
  ASSERT_GT(options.size(), 10u) << lines.str();
  // --present neither: a browser grants fullscreen only on a key press or a click (F11 in the page).
  const std::vector<std::string> notOnThePage = {"help",    "scene",      "shaders", "frames",
                                                 "timings", "screenshot", "present"};
  for (const std::string& option : options) {
    bool parameter = false;
    for (const PageParameter& p : kPageParameters)
      parameter = parameter || (option == p.name && p.viewOption);
    const bool unused = std::find(notOnThePage.begin(), notOnThePage.end(), option) != notOnThePage.end();
    EXPECT_NE(parameter, unused) << "--" << option;
  }
  for (const PageParameter& p : kPageParameters)
    EXPECT_EQ(std::find(options.begin(), options.end(), p.name) != options.end(), p.viewOption) << p.name;
}

TEST(PageOptions, OtherParametersAreRefusedWithWhatIsAllowed) {
  EXPECT_EQ(pageError("?colour=red"),
            "eggshade: error: ?colour: unknown parameter (allowed: width, height, shading, specular, "
            "subdivisions, samples, terms, layout, left, right, diff-gain, lesson, lang, progressive, "
            "frame-budget, "
            "panel; and #scene= "
            "for a scene)");
  EXPECT_EQ(pageError("?panel=2"), "eggshade: error: ?panel: must be 0 or 1 (got 2)");
  EXPECT_NE(pageError("?shaders=/tmp").find("cannot read a shader directory"), std::string::npos);
  EXPECT_NE(pageError("?scene=x").find("#scene="), std::string::npos);
  EXPECT_NE(pageError("?shading=gour%6").find("malformed percent-encoding"), std::string::npos);
  EXPECT_NE(pageError("", "#camera=1").find("unknown"), std::string::npos);
}

TEST(PageOptions, SceneInTheHashLoadsAndTheQueryOverridesIt) {
  Scene scene = defaultScene();
  scene.shading = Shading::Flat;
  scene.camera.azimuth = 30;
  scene.lights.pop_back();
  const std::string hash = "#scene=" + encodeBase64Url(sceneToJson(scene));
  EXPECT_EQ(parsePageAddress("", hash).scene, scene);
  const PageOptions overridden = parsePageAddress("?shading=phong", hash);
  EXPECT_EQ(overridden.scene.shading, Shading::Phong);
  EXPECT_EQ(overridden.scene.camera.azimuth, 30);
}

TEST(PageOptions, ABadSceneGetsTheSceneParsersMessage) {
  const std::string json = R"({"lights": [{}, {"attenuation": {"linear": -1}}]})";
  std::string expected;
  try {
    parseScene(json, "#scene");
  } catch (const SceneError& e) {
    expected = std::string("eggshade: error: ") + e.what();
  }
  EXPECT_EQ(expected,
            "eggshade: error: #scene: lights[1].attenuation.linear: must be a finite number >= 0 and at "
            "most 1e6 (the three not all zero) (got -1)");
  EXPECT_EQ(pageError("", "#scene=" + encodeBase64Url(json)), expected);
  EXPECT_NE(pageError("", "#scene=e30+").find("plain base64"), std::string::npos);
  EXPECT_NE(pageError("", "#scene=e").find("cannot be whole bytes"), std::string::npos);
}

TEST(PageOptions, TheComparisonAndLessonsOptionsAreTheViewersOptions) {
  const PageOptions page =
      parsePageAddress("?layout=side&left=flat&right=reference&diff-gain=8&lesson=3&lang=pl", "");
  EXPECT_EQ(page.common.comparison.layout, Layout::Side);
  EXPECT_EQ(page.common.comparison.left, SideShading::Flat);
  EXPECT_EQ(page.common.comparison.right, SideShading::Reference);
  EXPECT_EQ(page.common.comparison.diffGain, 8);
  EXPECT_EQ(page.lesson, 3);
  EXPECT_EQ(page.language, "pl");
  EXPECT_TRUE(page.languageGiven);  // the browser's language does not override it
  EXPECT_FALSE(parsePageAddress("?layout=side", "").languageGiven);
  EXPECT_EQ(pageError("?layout=grid"), commandLineError({"view", "--layout", "grid"}));
  EXPECT_EQ(pageError("?diff-gain=64"), commandLineError({"view", "--diff-gain", "64"}));
  EXPECT_EQ(pageError("?lesson=9"), commandLineError({"view", "--lesson", "9"}));
  EXPECT_EQ(pageError("?lang=de"), commandLineError({"view", "--lang", "de"}));
}

TEST(PageOptions, ProgressiveFramesAreTheViewersOptionsWithZeroAndOne) {
  EXPECT_TRUE(parsePageAddress("", "").progressive.enabled);
  EXPECT_FALSE(parsePageAddress("?progressive=0", "").progressive.enabled);
  EXPECT_TRUE(parsePageAddress("?progressive=1&frame-budget=50", "").progressive.enabled);
  EXPECT_EQ(parsePageAddress("?frame-budget=50", "").progressive.budgetMs, 50);
  EXPECT_FALSE(parsePageAddress("?progressive=off", "").progressive.enabled);
  EXPECT_EQ(pageError("?progressive=2"), commandLineError({"view", "--progressive", "2"}));
  EXPECT_EQ(pageError("?frame-budget=1"), commandLineError({"view", "--frame-budget", "1"}));
}

// What `eggshade ARGS...` parses into (the command line is accepted).
Invocation invocationOf(std::vector<std::string> args) {
  args.insert(args.begin(), "eggshade");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  const ParseResult parsed = parseCommandLine(static_cast<int>(argv.size()), argv.data());
  EXPECT_TRUE(parsed.invocation.has_value());
  return parsed.invocation.value_or(Invocation{});
}

// The viewer and the page open side by side; the headless commands draw one egg (docs/command-line.md
// "Command line").
TEST(PageOptions, TheViewerAndThePageStartSideBySide) {
  EXPECT_EQ(parsePageAddress("", "").common.comparison.layout, Layout::Side);
  EXPECT_EQ(parsePageAddress("?layout=single", "").common.comparison.layout, Layout::Single);
  EXPECT_EQ(invocationOf({}).common.comparison.layout, Layout::Side);
  EXPECT_EQ(invocationOf({"view"}).common.comparison.layout, Layout::Side);
  EXPECT_EQ(invocationOf({"view", "--layout", "single"}).common.comparison.layout, Layout::Single);
  EXPECT_EQ(invocationOf({"render", "-o", "x.png"}).common.comparison.layout, Layout::Single);
  EXPECT_EQ(invocationOf({"probe", "--x", "1", "--y", "1"}).common.comparison.layout, Layout::Single);
  // A link says single when the view shows one egg, and nothing for the default.
  LinkView single;
  single.comparison.layout = Layout::Single;
  EXPECT_NE(pageLink("p", defaultScene(), single).find("?layout=single#"), std::string::npos);
  EXPECT_EQ(pageLink("p", defaultScene(), LinkView{}).find("layout="), std::string::npos);
}

// The page's "copy link": the link's address gives back the scene and the view.
TEST(PageLink, ALinkOpensTheSameSceneAndView) {
  Scene scene = defaultScene();
  scene.shading = Shading::Gouraud;
  scene.subdivisions = 14;
  scene.camera.azimuth = -33.25;
  scene.lights[1].diffuse = {0.5, 1.5, 0.125};
  LinkView view;
  view.comparison.terms = kSpecularTerm;
  view.comparison.layout = Layout::Difference;
  view.comparison.left = SideShading::Flat;
  view.comparison.right = SideShading::Reference;
  view.comparison.diffGain = 16;
  view.language = "pl";
  const std::string page = "http://127.0.0.1:8000/course/egg/";
  const std::string link = pageLink(page, scene, view);
  ASSERT_EQ(link.rfind(page, 0), 0u) << link;
  const std::size_t hash = link.find('#');
  ASSERT_NE(hash, std::string::npos);
  const PageOptions opened =
      parsePageAddress(link.substr(page.size(), hash - page.size()), link.substr(hash));
  EXPECT_EQ(opened.scene, scene);
  EXPECT_EQ(opened.common.comparison.terms, kSpecularTerm);
  EXPECT_EQ(opened.common.comparison.layout, Layout::Difference);
  EXPECT_EQ(opened.common.comparison.left, SideShading::Flat);
  EXPECT_EQ(opened.common.comparison.right, SideShading::Reference);
  EXPECT_EQ(opened.common.comparison.diffGain, 16);
  EXPECT_EQ(opened.language, "pl");
  EXPECT_FALSE(opened.widthGiven || opened.heightGiven);  // the link fits the receiver's window
  // Defaults leave the query out: the link is the page and the scene.
  EXPECT_EQ(pageLink(page, defaultScene(), LinkView{}),
            page + "#scene=" + encodeBase64Url(sceneToJson(defaultScene())));
}

TEST(Base64Url, Rfc4648VectorsAndTheUrlAlphabet) {
  const std::vector<std::pair<std::string, std::string>> vectors = {
      {"", ""},           {"f", "Zg"},          {"fo", "Zm8"},          {"foo", "Zm9v"},
      {"foob", "Zm9vYg"}, {"fooba", "Zm9vYmE"}, {"foobar", "Zm9vYmFy"}, {"\xfb\xff", "-_8"}};
  for (const auto& [bytes, text] : vectors) {
    EXPECT_EQ(encodeBase64Url(bytes), text);
    EXPECT_EQ(decodeBase64Url(text), bytes);
  }
  EXPECT_EQ(decodeBase64Url("Zm8="), "fo");  // padding is allowed
  std::string all;
  for (int b = 0; b < 256; ++b) all += static_cast<char>(b);
  EXPECT_EQ(decodeBase64Url(encodeBase64Url(all)), all);
  EXPECT_THROW(decodeBase64Url("Zm9v*"), std::invalid_argument);
}

}  // namespace
}  // namespace eggshade
