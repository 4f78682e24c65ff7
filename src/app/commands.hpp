// The subcommands: each returns the process exit status (0, 1; usage errors are the parser's).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "app/cli.hpp"
#include "core/probe.hpp"

namespace eggshade {

int runRender(const Invocation& invocation);
int runBench(const Invocation& invocation);
int runProbe(const Invocation& invocation);
int runMesh(const Invocation& invocation);
int runPrintScene();
int runView(const Invocation& invocation);

// One JSON object in the format `eggshade probe` prints (README): `scene` as drawn (its shading
// and specular model name keys), `probe` empty for the background, `pixel` the 8-bit colour
// read at the pixel. The viewer's EGGSHADE_PROBE_LOG writes the same.
std::string probeJson(const Scene& scene, const std::optional<ProbeResult>& probe,
                      const std::array<int, 3>& pixel, int termMask = 7);

// Throws when `output` is the same file as one of the inputs the options name (README,
// "Robustness rules"): the scene file, and the --shaders files read.
void refuseOutputOverInput(const std::string& output, const CommonOptions& options);

// "eggshade: error: TEXT" on stderr, one line.
void reportError(const std::string& text);

}  // namespace eggshade
