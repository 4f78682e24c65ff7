// The command line (docs/command-line.md), parsed into plain options (CLI11 does the parsing).
#pragma once

#include <optional>
#include <string>

#include "app/state/messages.hpp"
#include "core/frame_plan.hpp"
#include "core/scene.hpp"
#include "core/terms.hpp"

namespace eggshade {

enum class Command { View, Render, Bench, Probe, Mesh, PrintScene };

// Options every rendering command shares; unset ones leave the scene file's value.
struct CommonOptions {
  std::optional<std::string> scenePath;
  int width = 1280, height = 800;
  std::optional<Shading> shading;
  std::optional<SpecularModel> specular;
  std::optional<int> subdivisions;
  std::optional<int> samples;  // unset: 4, or fewer when the GL cannot
  std::optional<std::string> shaderDirectory;
  int termMask = kAllTerms;  // TermBits (--terms)
  // The comparison (view, render, probe): layout, the two sides, the difference view's gain.
  // The layout's default is the command's: side by side for `view` (and the page), one egg for
  // render, probe and bench (docs/command-line.md).
  Layout layout = Layout::Single;
  ComparisonSide left = SideShading::Gouraud, right = SideShading::Phong;
  int diffGain = kDefaultDiffGain;
};

struct Invocation {
  Command command = Command::View;
  CommonOptions common;
  std::string output;                           // render, mesh
  int frames = 0;                               // bench (default 200), view (0: run until closed)
  std::optional<std::string> screenshot;        // view
  std::optional<std::string> timings;           // view: per-phase frame times, JSON
  int meshSubdivisions = Scene{}.subdivisions;  // mesh
  int probeX = 0, probeY = 0;                   // probe: the pixel, from the top-left
  int lesson = 0;                               // view: the lesson to start in (1…), 0 none
  std::string language = kLanguages[0].code;    // view: --lang, one of kLanguages' codes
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

}  // namespace eggshade
