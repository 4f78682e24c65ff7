// CLI11 set-up: subcommands, their options and validators, help text, and exit codes.
#include "app/cli/cli.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/cli_options.hpp"
#include "app/cli/cli_text.hpp"
#include "app/state/build_info.hpp"
#include "app/state/controls.hpp"
#include "app/state/data_paths.hpp"
#include "app/state/lessons.hpp"
#include "app/state/messages.hpp"
#include "core/ascii_case.hpp"
#include "core/egg.hpp"
#include "core/equation.hpp"
#include "core/scene_rules.hpp"
#include "core/slice.hpp"
#include "core/standard_output.hpp"
#include "core/terminal_text.hpp"
#include "core/terms.hpp"

namespace eggshade {
namespace {

using namespace cli_options;

std::string controlsHelp() { return "Viewer controls:\n" + controlsText(80); }

constexpr const char* kExitStatus = "Exit status: 0 success, 2 usage error, 1 any other failure.";

// Where the example scenes were found (data_paths.hpp), for the program's and the viewer's help;
// the path alone on its line, so that --help stays within 80 columns but for a long path.
std::string exampleScenesHelp() {
  const std::string dir = exampleScenesDirectory().string();
  return "Example scenes: " +
         (dir.empty() ? std::string("none found (see FILES in man eggshade)")
                      : dir + "\n  (open one as eggshade FILE.json, or in the viewer's Scene section)");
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
  std::string progressiveFlag = "on";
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
    addEquation(to, inv.common);
    to.add_flag("--present", inv.present,
                "Start in presentation mode (F11): fullscreen, large type, the step's caption");
    std::vector<std::string> codes;
    for (const LanguageInfo& l : kLanguages) codes.push_back(l.code);
    to.add_option(
          "--lang", inv.language,
          "The interface's language: " + languageCodes(" | ") + " (default " + kLanguages[0].code + ")")
        ->check(kNonEmpty)
        ->check(CLI::IsMember(codes));
    to.add_option("--frames", inv.frames, "Draw K frames, then exit (with --screenshot)")
        ->transform(integerIn(1, 1000000));
    to.add_option("--progressive", progressiveFlag,
                  "on (default): while dragging, cheaper frames where a full one costs more than "
                  "--frame-budget, the full frame when the input rests; off: every frame full")
        ->check(kNonEmpty)
        ->check(CLI::IsMember({"on", "off"}))
        ->type_name("on|off");
    to.add_option("--frame-budget", inv.progressive.budgetMs,
                  "An interactive frame's goal in ms (5-1000, default 33)")
        ->transform(integerIn(5, 1000))
        ->type_name("MS");
    to.add_option("--timings", inv.timings,
                  "Per-phase medians and p95 to FILE (JSON) at exit, full, interactive and refined "
                  "frames apart; with --frames K the full frame K times (as during an orbit)")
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

  CLI::App* render = app.add_subcommand(
      "render", "Render the scene headless (EGL) into a PNG, or an animation into a GIF or APNG");
  addCommon(*render, inv.common, flags);
  addComparison(*render, inv.common, flags, "single");
  addEquation(*render, inv.common);
  render
      ->add_option("--output,-o", inv.output,
                   "Output PNG, or with --animate GIF or APNG (written atomically)")
      ->required()
      ->check(kNonEmpty)
      ->check(outputEndingIn({".png", ".gif"}, ".png (or .gif with --animate)"))
      ->type_name("OUT.png");
  AnimationFlags animation;
  addAnimation(*render, animation);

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

  CLI::App* slice = app.add_subcommand("slice",
                                       "The shaded values along a line for both sides and the reference, and "
                                       "the mesh edges it crosses, as JSON");
  addCommon(*slice, inv.common, flags);
  addComparison(*slice, inv.common, flags, "single");
  std::string sliceFrom, sliceTo;
  slice
      ->add_option(
          "--from", sliceFrom,
          "The line's start, a pixel from the top-left (default: the row of the brightest highlight)")
      ->check(kPixelPoint)
      ->type_name("X,Y");
  slice->add_option("--to", sliceTo, "The line's end (with --from)")->check(kPixelPoint)->type_name("X,Y");
  slice
      ->add_option("--channel", inv.sliceChannel,
                   joined(keysOf(kSliceChannelNames)) + ": what the plot shows (default luminance)")
      ->check(kNonEmpty)
      ->check(CLI::IsMember(keysOf(kSliceChannelNames)));
  slice->add_option("--output,-o", inv.output, "Also draw the plot into this PNG (written atomically)")
      ->check(kNonEmpty)
      ->check(outputEndingIn(".png"))
      ->type_name("OUT.png");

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
  for (CLI::App* sub : {render, bench, probe, slice, mesh, scene})
    sub->footer(std::string(kExitStatus) + "\n");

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
  if (slice->parsed()) {
    if (sliceFrom.empty() != sliceTo.empty()) {
      std::cerr << "eggshade: error: " << (sliceFrom.empty() ? "--to" : "--from")
                << ": the line needs both --from and --to, or neither (the row of the brightest highlight) "
                   "(see eggshade slice --help)\n";
      return {std::nullopt, 2};
    }
    if (!sliceFrom.empty())
      inv.sliceFrom = parsePixelPoint(sliceFrom), inv.sliceTo = parsePixelPoint(sliceTo);
    for (const auto& [name, point] : {std::pair{"--from", inv.sliceFrom}, std::pair{"--to", inv.sliceTo}})
      if (point && (point->x >= inv.common.width || point->y >= inv.common.height)) {
        std::cerr << "eggshade: error: " << name << " " << point->x << "," << point->y
                  << ": the pixel must lie in the " << inv.common.width << "x" << inv.common.height
                  << " image (x 0-" << inv.common.width - 1 << ", y 0-" << inv.common.height - 1
                  << ") (see eggshade slice --help)\n";
        return {std::nullopt, 2};
      }
  }
  if (render->parsed()) {
    if (const std::optional<std::string> error = finishAnimation(animation, inv)) {
      std::cerr << "eggshade: error: " << *error << " (see eggshade render --help)\n";
      return {std::nullopt, 2};
    }
  }
  if (render->parsed())
    inv.command = Command::Render;
  else if (bench->parsed())
    inv.command = Command::Bench, inv.frames = benchFrames;
  else if (probe->parsed())
    inv.command = Command::Probe;
  else if (slice->parsed())
    inv.command = Command::Slice;
  else if (mesh->parsed())
    inv.command = Command::Mesh;
  else if (app.got_subcommand("scene"))
    inv.command = Command::PrintScene;
  else
    inv.command = Command::View;
  // The viewer opens on the lesson itself, Gouraud beside Phong; the headless commands draw one egg.
  if (inv.command == Command::View && flags.layout.empty()) inv.common.comparison.layout = kViewLayout;
  inv.progressive.enabled = progressiveFlag == "on";
  if (inv.command == Command::View && inv.screenshot && inv.frames == 0) inv.frames = 1;
  return {inv, 0};
}

void applyEquationOption(const CommonOptions& o, Scene& scene) {
  if (o.equationPath) scene.equation = equationFromFile(*o.equationPath, scene.equation);
  const ComparisonOptions& c = o.comparison;
  const bool custom = c.layout != Layout::Single &&
                      (c.left.shading == SideShading::Custom || c.right.shading == SideShading::Custom);
  if (custom && scene.equation.empty())
    throw std::runtime_error(std::string(c.left.shading == SideShading::Custom ? "--left" : "--right") +
                             ": custom draws your equation, and there is none (give --equation FILE.glsl, "
                             "or a scene file with an \"equation\")");
}

void applyOverrides(const CommonOptions& o, Scene& scene) {
  if (o.shading) scene.shading = *o.shading;
  if (o.specular) scene.specularModel = *o.specular;
  if (o.subdivisions) scene.subdivisions = *o.subdivisions;
}

}  // namespace eggshade
