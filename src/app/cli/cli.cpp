// CLI11 set-up: subcommands, their options and validators, help text, and exit codes.
#include "app/cli/cli.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/cli_numbers.hpp"
#include "app/cli/cli_text.hpp"
#include "app/state/build_info.hpp"
#include "app/state/controls.hpp"
#include "app/state/data_paths.hpp"
#include "app/state/lessons.hpp"
#include "app/state/messages.hpp"
#include "core/ascii_case.hpp"
#include "core/egg.hpp"
#include "core/scene_rules.hpp"
#include "core/standard_output.hpp"
#include "core/terminal_text.hpp"
#include "core/terms.hpp"

namespace eggshade {
namespace {

constexpr int kMaxImageSide = 16384;

// The names of the choices, from their tables.
template <typename Names>
std::vector<std::string> keysOf(const Names& names) {
  std::vector<std::string> keys;
  for (const auto& n : names) keys.push_back(n.key);
  return keys;
}
std::vector<std::string> termNames() {
  std::vector<std::string> names;
  for (const TermChoice& choice : kTermChoices) names.push_back(choice.name);
  return names;
}
std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : " | ") + w;
  return text;
}

std::string controlsHelp() { return "Viewer controls:\n" + controlsText(80); }

// Integer options are validated here, not by CLI11, whose conversion reads "064" as octal and
// "0x40" as hex and skips leading spaces. A valid value is rewritten in canonical decimal before
// CLI11 converts it (these validators are added with transform(), which may change the text;
// check() would work on a copy), so that conversion can only agree. Every option, integer or
// not, rejects an empty value.
CLI::Validator decimal(long long min, long long max, bool even, const std::string& allowed) {
  return CLI::Validator(
      [=](std::string& value) -> std::string {
        const std::optional<long long> n = parseDecimalInteger(value);
        if (!n || *n < min || *n > max || (even && *n % 2 != 0))
          return "must be " + allowed + " (got " + (value.empty() ? "an empty value" : terminalSafe(value)) +
                 ")";
        value = std::to_string(*n);
        return {};
      },
      "");  // the option's help text states the range
}

const CLI::Validator kSubdivisions =
    decimal(kMinSubdivisions, kMaxSubdivisions, true, rules::kSubdivisionsAllowed);
// The range in the options' help, from the same constants as the rule's words
// (SceneRules.TheWordsNameTheBoundsTheRulesHold).
const std::string kSubdivisionsRange =
    std::to_string(kMinSubdivisions) + "-" + std::to_string(kMaxSubdivisions);

// An integer in [min, max], with a message that says so (CLI11's Range prints doubles).
CLI::Validator integerIn(long long min, long long max) {
  return decimal(min, max, false, "an integer " + std::to_string(min) + "-" + std::to_string(max));
}

// One of a few integers (MSAA sample counts).
CLI::Validator integerOneOf(std::vector<long long> values, const std::string& allowed) {
  return CLI::Validator(
      [=](std::string& value) -> std::string {
        const std::optional<long long> n = parseDecimalInteger(value);
        if (!n || std::find(values.begin(), values.end(), *n) == values.end())
          return "must be " + allowed + " (got " + (value.empty() ? "an empty value" : terminalSafe(value)) +
                 ")";
        value = std::to_string(*n);
        return {};
      },
      "");
}

// An output file named for what is written into it (docs/command-line.md): a PNG's name ends in
// .png, an OBJ's in .obj (either case), so `-o x.jpg` never gets PNG bytes under a JPEG's name.
CLI::Validator outputEndingIn(const std::string& extension) {
  return CLI::Validator(
      [extension](std::string& value) -> std::string {
        const std::string end = asciiLowercase(
            value.size() >= extension.size() ? value.substr(value.size() - extension.size()) : "");
        // The file's own name needs more than the extension: `.png` and `dir/.png` alike are a
        // hidden file with no name, never what was meant (docs/robustness.md).
        const std::size_t slash = value.find_last_of('/');
        const std::size_t nameLength = value.size() - (slash == std::string::npos ? 0 : slash + 1);
        if (end != extension || nameLength <= extension.size())
          return "must be a file name ending in " + extension + " (got " + terminalSafe(value) + ")";
        return {};
      },
      "");
}

const CLI::Validator kNonEmpty(
    [](std::string& value) -> std::string { return value.empty() ? "must not be empty" : ""; }, "");

// A comparison side: a shading's key, optionally with "/" and a specular model's (the help text
// and the message say so in words: the twelve spellings would not fit a line).
const CLI::Validator kComparisonSide(
    [](std::string& value) -> std::string {
      ComparisonSide side;
      if (parseComparisonSide(value, side)) return {};
      std::string shadings;
      for (const SideShadingName& n : kSideShadingNames)
        shadings += (shadings.empty() ? "" : ", ") + std::string(n.key);
      return "must be one of " + shadings + ", optionally followed by /blinn or /phong (got " +
             (value.empty() ? "an empty value" : terminalSafe(value)) + ")";
    },
    "");

constexpr const char* kExitStatus = "Exit status: 0 success, 2 usage error, 1 any other failure.";

// Where the example scenes were found (data_paths.hpp), for the program's and the viewer's help;
// the path alone on its line, so that --help stays within 80 columns but for a long path.
std::string exampleScenesHelp() {
  const std::string dir = exampleScenesDirectory().string();
  return "Example scenes: " +
         (dir.empty() ? std::string("none found (see FILES in man eggshade)")
                      : dir + "\n  (open one as eggshade FILE.json, or in the viewer's Scene section)");
}

struct CommonFlags {
  std::string shading, specular, terms, layout, left, right;
};

void addCommon(CLI::App& app, CommonOptions& o, CommonFlags& f) {
  app.add_option("--scene", o.scenePath, "Scene file (JSON); default: the built-in scene")
      ->check(kNonEmpty)
      ->type_name("FILE");
  app.add_option("--width", o.width, "Image width in pixels, 1-16384 (default 1280)")
      ->transform(integerIn(1, kMaxImageSide))
      ->type_name("W");
  app.add_option("--height", o.height, "Image height in pixels, 1-16384 (default 800)")
      ->transform(integerIn(1, kMaxImageSide))
      ->type_name("H");
  app.add_option("--shading", f.shading, joined(keysOf(kShadingNames)))
      ->check(kNonEmpty)
      ->check(CLI::IsMember(keysOf(kShadingNames)));
  app.add_option("--specular", f.specular, "blinn (half vector) | phong (reflection vector)")
      ->check(kNonEmpty)
      ->check(CLI::IsMember(keysOf(kSpecularModelNames)));
  app.add_option("--subdivisions", o.subdivisions, "Egg subdivisions N, even, " + kSubdivisionsRange)
      ->transform(kSubdivisions);
  app.add_option("--samples", o.samples, "MSAA samples: 1 (off), 2, 4, 8 or 16 (default 4)")
      ->transform(integerOneOf({1, 2, 4, 8, 16}, "1, 2, 4, 8 or 16"));
  app.add_option("--shaders", o.shaderDirectory,
                 "Read the GLSL files from DIR instead of the embedded copies")
      ->check(kNonEmpty)
      ->check(CLI::Validator(CLI::ExistingDirectory).description(""))
      ->type_name("DIR");
  app.add_option("--terms", f.terms, joined(termNames()) + ": which part of the equation is drawn")
      ->check(kNonEmpty)
      ->check(CLI::IsMember(termNames()));
}

// The comparison's options: view, render and probe (docs/command-line.md).
// `layoutDefault` names the command's default layout for its help.
void addComparison(CLI::App& app, CommonOptions& o, CommonFlags& f, const std::string& layoutDefault) {
  app.add_option("--layout", f.layout,
                 joined(keysOf(kLayoutNames)) +
                     ": one egg, two side by side, a wipe, or their difference (default " + layoutDefault +
                     ")")
      ->check(kNonEmpty)
      ->check(CLI::IsMember(keysOf(kLayoutNames)));
  // A side is a shading, optionally with its own specular model: "phong/blinn".
  const std::string sides = joined(keysOf(kSideShadingNames)) + ", optionally /blinn or /phong";
  app.add_option("--left", f.left, sides + " (default gouraud)")->check(kComparisonSide)->type_name("SIDE");
  app.add_option("--right", f.right, sides + " (default phong)")->check(kComparisonSide)->type_name("SIDE");
  app.add_option("--diff-gain", o.comparison.diffGain, "The difference view's gain, 1-32 (default 4)")
      ->transform(integerIn(kMinDiffGain, kMaxDiffGain))
      ->type_name("G");
}

void finishCommon(CommonOptions& o, const CommonFlags& f) {
  // The validators above have accepted only the tables' names.
  if (!f.shading.empty()) parseShading(f.shading, o.shading.emplace());
  if (!f.specular.empty()) parseSpecularModel(f.specular, o.specular.emplace());
  ComparisonOptions& c = o.comparison;
  if (!f.terms.empty()) c.terms = parseTerms(f.terms).value_or(kAllTerms);
  if (!f.layout.empty()) parseLayout(f.layout, c.layout);
  if (!f.left.empty()) parseComparisonSide(f.left, c.left);
  if (!f.right.empty()) parseComparisonSide(f.right, c.right);
}

// CLI11's messages may span lines; the contract wants one. They quote what was typed (an
// unknown flag, a value) unescaped, so the whole line goes through the terminal guard.
std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return terminalSafe(text, kMessageLineBytes);
}

std::vector<std::string> subcommandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  return names;
}

// Whether `option` of `app` takes `value` among its few choices (CLI11 shows them in the type
// name, "TEXT:{gouraud,phong,flat}").
bool takesValue(const CLI::App& app, const std::string& option, const std::string& value) {
  const CLI::Option* o = app.get_option_no_throw(option);
  if (!o || value.empty()) return false;
  const std::string type = o->get_type_name();
  const std::size_t open = type.find('{');
  return open != std::string::npos &&
         ("," + type.substr(open + 1, type.find('}') - open - 1) + ",").find("," + value + ",") !=
             std::string::npos;
}

// "; did you mean --shading?" for an unexpected option typed (app/cli/cli_text.hpp).
std::string suggestion(const CLI::App& app, int argc, char** argv) {
  std::vector<std::string> names;
  for (const CLI::Option* option : app.get_options())
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
  const auto takes = [&](const std::string& name, const std::string& value) {
    return takesValue(app, name, value);
  };
  return optionSuggestion(names, takes, argc, argv);
}

// Help and the version on stdout; exit 0, or 1 with one error line when the write fails.
int printed(const std::string& text) {
  try {
    writeStandardOutput(text);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "eggshade: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

ParseResult parseCommandLine(int argc, char** argv) {
  CLI::App app{"eggshade " EGGSHADE_VERSION
               " - Gouraud and Phong shading of the lab's Bezier egg, live and headless.\n"
               "Without a subcommand: the interactive viewer, which also takes the view options\n"
               "(eggshade --scene F is eggshade view --scene F).",
               "eggshade"};
  app.set_version_flag("--version", build_info::versionLine());
  app.footer(controlsHelp() + "\n" + kExitStatus +
             "\nScene files: docs/scene-files.md (eggshade scene prints the defaults).\n"
             "Conventions (coordinates, the lighting equation): docs/conventions.md.\n");
  app.require_subcommand(0, 1);

  Invocation inv;
  CommonFlags flags;
  // `eggshade FILE.json`: what a file manager's "Open with" and the desktop entry's %f run.
  std::string sceneArgument;
  app.add_option("file", sceneArgument, "A scene file to open in the viewer (the same as --scene FILE)")
      ->type_name("FILE.json");
  // The viewer's options, for `view` and for the program itself: options without a subcommand
  // open the viewer (docs/command-line.md).
  const auto addViewOptions = [&](CLI::App& to) {
    addCommon(to, inv.common, flags);
    addComparison(to, inv.common, flags, "side");
    to.add_option("--lesson", inv.lesson, "Start in lesson K (1-" + std::to_string(lessonCount()) + ")")
        ->transform(integerIn(1, lessonCount()))
        ->type_name("K");
    std::vector<std::string> codes;
    for (const LanguageInfo& l : kLanguages) codes.push_back(l.code);
    to.add_option(
          "--lang", inv.language,
          "The interface's language: " + languageCodes(" | ") + " (default " + kLanguages[0].code + ")")
        ->check(kNonEmpty)
        ->check(CLI::IsMember(codes));
    to.add_option("--frames", inv.frames, "Draw K frames, then exit (with --screenshot)")
        ->transform(integerIn(1, 1000000));
    to.add_option("--timings", inv.timings,
                  "With --frames K: the full frame K times (scene included, as during an orbit); "
                  "per-phase medians and p95 to FILE (JSON)")
        ->check(kNonEmpty)
        ->type_name("FILE");
    to.add_option("--screenshot", inv.screenshot, "After the frames, save the window's image to OUT.png")
        ->check(kNonEmpty)
        ->check(outputEndingIn(".png"))
        ->type_name("OUT.png");
  };
  addViewOptions(app);
  CLI::App* view = app.add_subcommand("view", "The interactive viewer (window + panel)");
  addViewOptions(*view);
  view->footer(controlsHelp() + "\n" + kExitStatus + "\n");

  CLI::App* render = app.add_subcommand("render", "Render the scene headless (EGL) into a PNG");
  addCommon(*render, inv.common, flags);
  addComparison(*render, inv.common, flags, "single");
  render->add_option("--output,-o", inv.output, "Output PNG (written atomically)")
      ->required()
      ->check(kNonEmpty)
      ->check(outputEndingIn(".png"))
      ->type_name("OUT.png");

  CLI::App* bench = app.add_subcommand("bench", "Time K headless frames; prints one JSON object");
  addCommon(*bench, inv.common, flags);
  inv.frames = 0;
  int benchFrames = 200;
  bench->add_option("--frames", benchFrames, "Frames to draw (default 200)")
      ->transform(integerIn(1, 1000000));

  CLI::App* probe = app.add_subcommand(
      "probe", "Explain one pixel of the render: the lighting terms and the specular lobe there, as JSON");
  addCommon(*probe, inv.common, flags);
  addComparison(*probe, inv.common, flags, "single");
  probe->add_option("--x", inv.probeX, "Pixel column, from the left (0 to width-1)")
      ->required()
      ->transform(integerIn(0, kMaxImageSide - 1))
      ->type_name("X");
  probe->add_option("--y", inv.probeY, "Pixel row, from the top (0 to height-1)")
      ->required()
      ->transform(integerIn(0, kMaxImageSide - 1))
      ->type_name("Y");

  CLI::App* mesh = app.add_subcommand("mesh", "Write the egg mesh as a Wavefront OBJ file");
  mesh->add_option("--subdivisions", inv.meshSubdivisions,
                   "Egg subdivisions N, even, " + kSubdivisionsRange + " (default " +
                       std::to_string(Scene{}.subdivisions) + ")")
      ->transform(kSubdivisions);
  mesh->add_option("--output,-o", inv.output, "Output OBJ (written atomically)")
      ->required()
      ->check(kNonEmpty)
      ->check(outputEndingIn(".obj"))
      ->type_name("OUT.obj");

  CLI::App* scene = app.add_subcommand("scene", "Print the default scene file (JSON) to stdout");
  // Subcommands inherit the program's footer; only the viewer's help needs its controls.
  for (CLI::App* sub : {render, bench, probe, mesh, scene}) sub->footer(std::string(kExitStatus) + "\n");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    // Help of the subcommand that was asked about, or of the whole program.
    CLI::App* asked = &app;
    for (CLI::App* sub : app.get_subcommands()) asked = sub;
    // Wrapped to 80 columns, but the example scenes' folder: a path is as long as it is, and it
    // stays on the line that names it.
    const bool viewer = asked == &app || asked == view;
    return {std::nullopt, printed(wrapHelp(asked->help()) + (viewer ? exampleScenesHelp() + "\n" : ""))};
  } catch (const CLI::CallForVersion&) {
    return {std::nullopt, printed(build_info::versionLine() + "\n")};
  } catch (const CLI::ParseError& e) {
    std::string message = oneLine(e.what());
    CLI::App* in = &app;
    for (CLI::App* sub : app.get_subcommands()) in = sub;
    const std::optional<std::string> mistyped =
        argc > 1 && in == &app ? notASubcommand(argv[1], subcommandNames(app)) : std::nullopt;
    // CLI11 lists unexpected arguments last to first: they are named in the order typed.
    if (mistyped)
      message = *mistyped;
    else if (dynamic_cast<const CLI::ExtrasError*>(&e))
      message = inTypedOrder(message, argc, argv) + suggestion(*in, argc, argv);
    std::string where;
    if (in != &app) where = " " + in->get_name();
    std::cerr << "eggshade: error: " << message << " (see eggshade" << where << " --help)\n";
    return {std::nullopt, 2};
  }

  // The program's own options are the viewer's: before a subcommand they would be ignored.
  if (!app.get_subcommands().empty())
    for (const CLI::Option* option : app.get_options())
      if (option->count() > 0) {
        const std::string sub = app.get_subcommands().front()->get_name();
        std::cerr << "eggshade: error: " << option->get_name()
                  << ": options go after the subcommand (eggshade " << sub << " " << option->get_name()
                  << " ...) (see eggshade " << sub << " --help)\n";
        return {std::nullopt, 2};
      }
  if (!sceneArgument.empty()) {
    if (const std::optional<std::string> mistyped = notASubcommand(sceneArgument, subcommandNames(app))) {
      std::cerr << "eggshade: error: " << *mistyped << " (see eggshade --help)\n";
      return {std::nullopt, 2};
    }
    if (inv.common.scenePath) {
      std::cerr << "eggshade: error: " << terminalSafe(sceneArgument)
                << ": a scene file and --scene: give the scene once (see eggshade --help)\n";
      return {std::nullopt, 2};
    }
    inv.common.scenePath = sceneArgument;
  }
  finishCommon(inv.common, flags);
  if (probe->parsed() && (inv.probeX >= inv.common.width || inv.probeY >= inv.common.height)) {
    std::cerr << "eggshade: error: --x " << inv.probeX << " --y " << inv.probeY
              << ": the pixel must lie in the " << inv.common.width << "x" << inv.common.height
              << " image (x 0-" << inv.common.width - 1 << ", y 0-" << inv.common.height - 1
              << ") (see eggshade probe --help)\n";
    return {std::nullopt, 2};
  }
  if (render->parsed())
    inv.command = Command::Render;
  else if (bench->parsed())
    inv.command = Command::Bench, inv.frames = benchFrames;
  else if (probe->parsed())
    inv.command = Command::Probe;
  else if (mesh->parsed())
    inv.command = Command::Mesh;
  else if (app.got_subcommand("scene"))
    inv.command = Command::PrintScene;
  else
    inv.command = Command::View;
  // The viewer opens on the lesson itself, Gouraud beside Phong; the headless commands draw one egg.
  if (inv.command == Command::View && flags.layout.empty()) inv.common.comparison.layout = kViewLayout;
  if (inv.command == Command::View && inv.timings && inv.frames == 0) {
    std::cerr
        << "eggshade: error: --timings: needs --frames K, the frames to time (see eggshade view --help)\n";
    return {std::nullopt, 2};
  }
  if (inv.command == Command::View && inv.screenshot && inv.frames == 0) inv.frames = 1;
  return {inv, 0};
}

void applyOverrides(const CommonOptions& o, Scene& scene) {
  if (o.shading) scene.shading = *o.shading;
  if (o.specular) scene.specularModel = *o.specular;
  if (o.subdivisions) scene.subdivisions = *o.subdivisions;
}

}  // namespace eggshade
