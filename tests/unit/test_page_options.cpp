// The browser page's address: query parameters give the command line's values and messages
// (worded for the page), #scene= carries a scene file in base64url and #scenez= the same
// compressed, with the scene parser's messages; what is not the page's is ignored.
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
#include "app/state/lessons.hpp"
#include "core/raw_deflate.hpp"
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

// The command line's message for `args` as the page words it, with the prefix.
std::string pageWorded(std::vector<std::string> args) {
  return "eggshade: error: " + pageWording(commandLineError(std::move(args)).substr(17));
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

TEST(PageOptions, BadValuesGetTheCommandLinesMessageWordedForThePage) {
  struct Case {
    std::string search;
    std::vector<std::string> args;
    std::string page;  // what the page says
  };
  const std::vector<Case> cases = {
      {"?subdivisions=13",
       {"view", "--subdivisions", "13"},
       "?subdivisions: must be an even integer 4-2048 (got 13)"},
      {"?width=0", {"view", "--width", "0"}, "?width: must be an integer 1-16384 (got 0)"},
      {"?height=99999", {"view", "--height", "99999"}, "?height: must be an integer 1-16384 (got 99999)"},
      {"?width=12abc", {"view", "--width", "12abc"}, "?width: must be an integer 1-16384 (got 12abc)"},
      {"?shading=toon",
       {"view", "--shading", "toon"},
       "?shading: toon is not one of gouraud, phong, flat, analytic"},
      {"?samples=3", {"view", "--samples", "3"}, "?samples: must be 1, 2, 4, 8 or 16 (got 3)"},
      {"?terms=glow",
       {"view", "--terms", "glow"},
       "?terms: glow is not one of all, ambient, diffuse, specular"},
      // A value with a space at an end (a link cut in a mail), and no value: quoted, and said.
      {"?subdivisions=12%20",
       {"view", "--subdivisions", "12 "},
       "?subdivisions: must be an even integer 4-2048 (got \"12 \")"},
      {"?shading=phong+",
       {"view", "--shading", "phong "},
       "?shading: \"phong \" is not one of gouraud, phong, flat, analytic"},
      {"?shading=", {"view", "--shading="}, "?shading: no value (one of gouraud, phong, flat, analytic)"},
      {"?subdivisions", {"view", "--subdivisions="}, "?subdivisions: no value"}};
  for (const Case& c : cases) {
    const std::string command = commandLineError(c.args);
    ASSERT_EQ(command.rfind("eggshade: error: ", 0), 0u) << command;
    EXPECT_EQ(pageError(c.search), "eggshade: error: " + c.page) << c.search;
    // The same message underneath: only the wording is the page's.
    EXPECT_EQ(pageWording(command.substr(17)), c.page) << command;
  }
  // The viewer's own checks of an option, before its first frame, as the page words them.
  EXPECT_EQ(pageWording("--samples 8 is more than this GL supports (at most 4)"),
            "?samples=8 is more than this GL supports (at most 4)");
  // A value that looks like a flag stays a value.
  EXPECT_EQ(pageError("?width=--help"), "eggshade: error: ?width: must be an integer 1-16384 (got --help)");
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
  // --equation is a file too: the page's link carries the equation in its scene (#scenez=).
  const std::vector<std::string> notOnThePage = {"help",    "scene",      "shaders", "frames",
                                                 "timings", "screenshot", "present", "equation"};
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

TEST(PageOptions, ParametersAndFragmentsNotThePagesAreIgnoredWithOneLine) {
  // A link through a mail or a social site, to an anchor: the defaults, and one line for the console.
  const PageOptions page = parsePageAddress("?utm_source=x&fbclid=y&shading=flat", "#top");
  EXPECT_EQ(page.scene.shading, Shading::Flat);
  EXPECT_FALSE(page.sceneGiven);
  EXPECT_EQ(
      page.ignored,
      "eggshade: ignored ?utm_source, ?fbclid, #top (not #scene= or #scenez=); the page takes ?width, "
      "height, shading, specular, subdivisions, samples, terms, layout, left, right, diff-gain, lesson, "
      "lang, progressive, frame-budget, panel and #scene= or #scenez=");
  EXPECT_EQ(page.given, std::vector<std::string>{"shading"});
  EXPECT_EQ(parsePageAddress("?width=64", "").ignored, "");
  EXPECT_NE(parsePageAddress("?shaders=/tmp", "").ignored.find("cannot read a shader directory"),
            std::string::npos);
  EXPECT_NE(parsePageAddress("?scene=x", "").ignored.find("#scene="), std::string::npos);
  // The page's own parameters still say what they take.
  EXPECT_EQ(pageError("?panel=2"), "eggshade: error: ?panel: must be 0 or 1 (got 2)");
  EXPECT_EQ(pageError("?panel="), "eggshade: error: ?panel: must be 0 or 1 (got no value)");
  EXPECT_NE(pageError("?shading=gour%6").find("malformed percent-encoding"), std::string::npos);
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
  EXPECT_EQ(pageError("?layout=grid"), pageWorded({"view", "--layout", "grid"}));
  EXPECT_EQ(pageError("?diff-gain=64"), pageWorded({"view", "--diff-gain", "64"}));
  EXPECT_EQ(pageError("?lesson=9"), pageWorded({"view", "--lesson", "9"}));
  EXPECT_EQ(pageError("?lang=de"), "eggshade: error: ?lang: de is not one of en, pl");
}

TEST(PageOptions, ProgressiveFramesAreTheViewersOptionsWithZeroAndOne) {
  EXPECT_TRUE(parsePageAddress("", "").progressive.enabled);
  EXPECT_FALSE(parsePageAddress("?progressive=0", "").progressive.enabled);
  EXPECT_TRUE(parsePageAddress("?progressive=1&frame-budget=50", "").progressive.enabled);
  EXPECT_EQ(parsePageAddress("?frame-budget=50", "").progressive.budgetMs, 50);
  EXPECT_FALSE(parsePageAddress("?progressive=off", "").progressive.enabled);
  EXPECT_EQ(pageError("?progressive=2"), "eggshade: error: ?progressive: must be 0 or 1 (got 2)");
  EXPECT_EQ(pageError("?frame-budget=1"), pageWorded({"view", "--frame-budget", "1"}));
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
  // Defaults leave the query out: the link is the page and an empty scene (every field the default's).
  EXPECT_EQ(pageLink(page, defaultScene(), LinkView{}),
            page + "#scenez=" + encodeBase64Url(deflateRaw("{}")));
}

TEST(PageLink, CarriesTheScenesOwnEquationAndItsValues) {
  Scene scene = defaultScene();
  scene.equation.source =
      "uniform float wrap; // slider 0 1 0.5\n"
      "LightTerms lightTerms(vec3 N, vec3 L, vec3 V, Light light, Material material) {\n"
      "    LightTerms terms;\n    terms.ambient = vec3(0.0);\n    terms.diffuse = vec3(wrap);\n"
      "    terms.specular = vec3(0.0);\n    return terms;\n}\n";
  scene.equation.values["wrap"] = 0.25;
  LinkView view;
  view.comparison.right = SideShading::Custom;
  const std::string page = "http://127.0.0.1:8000/";
  const std::string link = pageLink(page, scene, view);
  const std::size_t hash = link.find('#');
  ASSERT_NE(hash, std::string::npos);
  const PageOptions opened =
      parsePageAddress(link.substr(page.size(), hash - page.size()), link.substr(hash));
  EXPECT_EQ(opened.scene.equation, scene.equation);
  EXPECT_EQ(opened.common.comparison.right, SideShading::Custom);
  EXPECT_LT(link.size(), 600u) << "compressed, the equation is a few hundred characters: " << link;
}

TEST(PageLink, AnEquationTooLongForALinkIsLeftOutOfTheSharedOne) {
  Scene scene = defaultScene();
  scene.equation.source = "// a short one\n";
  EXPECT_FALSE(sharedLink("p", scene, LinkView{}).equationLeftOut);
  // Comments that do not compress: about 16 KiB of pseudo-random digits.
  std::string noise = "// ";
  unsigned x = 12345;
  while (noise.size() < 15000) {
    x = x * 1103515245u + 12345u;
    noise += static_cast<char>('0' + (x >> 16) % 10);
    if (noise.size() % 70 == 0) noise += "\n// ";
  }
  scene.equation.source = noise + "\n";
  ASSERT_GT(pageLink("p", scene, LinkView{}).size(), kMaxEquationLinkChars);
  const SharedLink shared = sharedLink("p", scene, LinkView{});
  EXPECT_TRUE(shared.equationLeftOut);
  EXPECT_LE(shared.link.size(), kMaxEquationLinkChars);
  Scene without = scene;
  without.equation = {};
  EXPECT_EQ(shared.link, pageLink("p", without, LinkView{}));
}

TEST(PageLink, TheSceneIsWhatDiffersFromTheDefaultsCompressed) {
  Scene scene = defaultScene();
  scene.camera.azimuth = 30;
  scene.lights[1].enabled = false;
  scene.material.shininess = 64;
  EXPECT_EQ(compactSceneJson(scene),
            R"({"material":{"shininess":64},"lights":[{},{"enabled":false}],"camera":{"azimuth":30}})");
  EXPECT_EQ(parseScene(compactSceneJson(scene), "test"), scene);
  // Three lights: the third as its changes from default light 0 (i mod 2).
  scene.lights.push_back(defaultLight(0));
  scene.lights[2].azimuth = 90;
  EXPECT_EQ(parseScene(compactSceneJson(scene), "test"), scene);
  scene.lights.clear();
  EXPECT_EQ(parseScene(compactSceneJson(scene), "test"), scene);
  // The link is short: lesson 4 with a turned camera, counted from the lesson's own scene.
  Scene turned = lessonScene(3);
  turned.camera.azimuth = -31.5;
  turned.camera.elevation = 22.25;
  LinkView view;
  view.lesson = 4;
  view.baseScene = lessonScene(3);
  const std::string link = pageLink("https://example.org/eggshade/", turned, view);
  EXPECT_LT(link.size(), 120u) << link;  // the address 29, the lesson 9, the scene ~70
  const std::size_t hash = link.find('#');
  const PageOptions opened = parsePageAddress(link.substr(29, hash - 29), link.substr(hash));
  EXPECT_EQ(opened.scene, turned);
  EXPECT_EQ(opened.lesson, 4);
  EXPECT_TRUE(opened.sceneGiven);
}

TEST(PageLink, ChangesFromABaseSceneComeBackWhole) {
  Scene base = defaultScene();
  base.lights.resize(1);
  base.lights[0].azimuth = 10;
  base.subdivisions = 8;
  Scene scene = base;
  scene.camera.distance = 30;
  EXPECT_EQ(compactSceneJson(scene, base), R"({"camera":{"distance":30}})");
  EXPECT_EQ(parseScene(expandSceneJson(compactSceneJson(scene, base), base), "test"), scene);
  // A light more than the base has: its changes from default light i mod 2.
  scene.lights.push_back(defaultLight(1));
  scene.lights[1].elevation = -10;
  EXPECT_EQ(compactSceneJson(scene, base), R"({"lights":[{},{"elevation":-10}],"camera":{"distance":30}})");
  EXPECT_EQ(parseScene(expandSceneJson(compactSceneJson(scene, base), base), "test"), scene);
  scene.lights.clear();
  EXPECT_EQ(parseScene(expandSceneJson(compactSceneJson(scene, base), base), "test"), scene);
  // What is not changes of that shape is left as it is, for the parser to say what is wrong.
  for (const char* text : {"[1]", "{\"lights\":3}", "{\"lights\":[2]}", "{"})
    EXPECT_EQ(expandSceneJson(text, base), text);
  // An unknown member stays, and the parser names it.
  EXPECT_THROW(parseScene(expandSceneJson(R"({"camera":{"zoom":2}})", base), "test"), SceneError);
}

TEST(PageLink, ABadCompressedSceneSaysWhatIsWrong) {
  EXPECT_NE(pageError("", "#scenez=" + encodeBase64Url("not deflate")).find("#scenez: not raw DEFLATE data"),
            std::string::npos);
  // A few bytes that would decompress to more than a scene file may have: refused, not allocated.
  const std::string huge = deflateRaw(std::string(kMaxLinkSceneBytes + 1, ' '));
  EXPECT_LT(huge.size(), 16000u);
  EXPECT_NE(pageError("", "#scenez=" + encodeBase64Url(huge)).find("bytes once decompressed"),
            std::string::npos);
  // The scene parser's own message, naming #scenez.
  EXPECT_EQ(pageError("", "#scenez=" + encodeBase64Url(deflateRaw(R"({"camera":{"fov":5}})"))),
            "eggshade: error: #scenez: camera.fov: must be a number of degrees 10-120 (got 5)");
}

TEST(PageLink, ALessonsLinkWritesTheViewsChangesFromTheLessonsOwn) {
  LinkView view;
  view.lesson = 4;
  view.baseline.left = SideShading::Analytic;
  view.comparison = view.baseline;
  const std::string same = pageLink("p", defaultScene(), view);
  EXPECT_EQ(same.substr(0, same.find('#')), "p?lesson=4");
  view.comparison.layout = Layout::Wipe;
  const std::string wipe = pageLink("p", defaultScene(), view);
  EXPECT_EQ(wipe.substr(0, wipe.find('#')), "p?lesson=4&layout=wipe");
  // Opened: only what the address gave goes over the lesson's own view.
  const PageOptions opened = parsePageAddress("?lesson=4&layout=wipe", "");
  ComparisonOptions lessons = view.baseline;
  applyGivenComparison(opened, lessons);
  EXPECT_EQ(lessons.layout, Layout::Wipe);
  EXPECT_EQ(lessons.left, SideShading::Analytic);
}

TEST(PageLink, TheFollowedAddressKeepsThePagesOwnParameters) {
  EXPECT_EQ(pageOwnParameters("?width=640&shading=flat&panel=0&utm_source=x&frame-budget=5"),
            "width=640&panel=0&frame-budget=5");
  EXPECT_EQ(pageOwnParameters(""), "");
  const std::string address = pageLink("p", defaultScene(), LinkView{}, "width=640");
  EXPECT_EQ(address.substr(0, address.find('#')), "p?width=640");
}

TEST(RawDeflate, RoundTripsAndRefusesWhatIsNot) {
  for (const std::string& text :
       {std::string(), std::string("{}"), std::string(5000, 'a'), sceneToJson(defaultScene())})
    EXPECT_EQ(inflateRaw(deflateRaw(text), text.size() + 1), text);
  EXPECT_THROW(inflateRaw(deflateRaw(std::string(100, 'x')), 99), std::invalid_argument);
  EXPECT_EQ(inflateRaw(deflateRaw(std::string(100, 'x')), 100), std::string(100, 'x'));
  EXPECT_THROW(inflateRaw("\xff\xff\xff", 100), std::invalid_argument);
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
