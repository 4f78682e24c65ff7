// The command line (docs/command-line.md), parsed into plain options (CLI11 does the parsing).
#pragma once

#include <optional>
#include <string>

#include "app/state/messages.hpp"
#include "core/animation.hpp"
#include "core/frame_plan.hpp"
#include "core/progressive.hpp"
#include "core/scene.hpp"
#include "core/terms.hpp"

namespace eggshade {

enum class Command { View, Render, Bench, Probe, Slice, Mesh, PrintScene };

// A pixel of an image, from the top-left.
struct PixelPoint {
  int x = 0, y = 0;
  bool operator==(const PixelPoint&) const = default;
};

// Options every rendering command shares; unset ones leave the scene file's value.
struct CommonOptions {
  std::optional<std::string> scenePath;
  int width = 1280, height = 800;
  std::optional<Shading> shading;
  std::optional<SpecularModel> specular;
  std::optional<int> subdivisions;
  std::optional<int> samples;  // unset: kDefaultSamples, or fewer when the GL cannot
  std::optional<std::string> shaderDirectory;
  std::optional<std::string> equationPath;  // view, render: --equation FILE.glsl
  // --terms and the comparison (view, render, probe): --layout, --left, --right, --diff-gain.
  // The layout's default is the command's: kViewLayout for `view` (and the page), one egg for
  // render, probe and bench (docs/command-line.md).
  ComparisonOptions comparison;
};

// The scene's multisampling without --samples (where the GL allows as many).
inline constexpr int kDefaultSamples = 4;
// The layout `eggshade view` and the page open in without --layout: Gouraud beside Phong.
inline constexpr Layout kViewLayout = Layout::Side;

// `render --animate`: what moves, over how many frames, how fast (docs/command-line.md, "Animations").
struct AnimationRequest {
  AnimationKind kind = AnimationKind::Turntable;
  int frames = 0;
  int fps = kDefaultAnimationFps;
};

struct Invocation {
  Command command = Command::View;
  CommonOptions common;
  std::string output;                           // render, mesh; slice: the plot (optional)
  std::optional<AnimationRequest> animation;    // render --animate: output is a .gif or an APNG
  int frames = 0;                               // bench (default 200), view (0: run until closed)
  std::optional<std::string> screenshot;        // view
  std::optional<std::string> timings;           // view: per-phase frame times, JSON
  ProgressiveSettings progressive;              // view: --progressive, --frame-budget
  int meshSubdivisions = Scene{}.subdivisions;  // mesh
  int probeX = 0, probeY = 0;                   // probe: the pixel, from the top-left
  // slice: the line (unset: the row of the reference's brightest pixel, across the first view) and
  // the plot's channel (a key of kSliceChannelNames)
  std::optional<PixelPoint> sliceFrom, sliceTo;
  std::string sliceChannel = "luminance";
  int lesson = 0;                             // view: the lesson to start in (1…), 0 none
  bool present = false;                       // view: --present, presentation mode from the start
  std::string language = kLanguages[0].code;  // view: --lang, one of kLanguages' codes
};

// Outcome of parsing: either an invocation to run, or an exit code after printing help, the
// version or a usage error (one line on stderr, exit 2).
struct ParseResult {
  std::optional<Invocation> invocation;
  int exitCode = 0;
};
ParseResult parseCommandLine(int argc, char** argv);

// Command-line options override the scene file, which overrides the defaults.
void applyOverrides(const CommonOptions& options, Scene& scene);
// --equation FILE.glsl read into `scene` (throws naming the file and line, core/equation.hpp),
// and a comparison side `custom` refused when the scene then has no equation to draw.
void applyEquationOption(const CommonOptions& options, Scene& scene);

}  // namespace eggshade
