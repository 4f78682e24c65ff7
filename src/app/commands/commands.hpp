// The subcommands: each returns the process exit status (0, 1; usage errors are the parser's).
#pragma once

#include "app/cli/cli.hpp"

namespace eggshade {

int runRender(const Invocation& invocation);
// render --animate (animation_command.cpp): the frames into a GIF or an APNG.
int runRenderAnimation(const Invocation& invocation);
int runBench(const Invocation& invocation);
int runProbe(const Invocation& invocation);
int runSlice(const Invocation& invocation);
int runMesh(const Invocation& invocation);
int runPrintScene();
int runView(const Invocation& invocation);

// Throws when `output` is the same file as one of the inputs the options name (docs/robustness.md,
// "Robustness rules"): the scene file, and the --shaders files read.
void refuseOutputOverInput(const std::string& output, const CommonOptions& options);

}  // namespace eggshade
