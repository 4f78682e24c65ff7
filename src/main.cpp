// eggshade's entry point: parse the command line, run the chosen command.
#include "app/cli/cli.hpp"
#include "app/commands/commands.hpp"
#include "core/standard_output.hpp"
#include "platform/allocator_policy.hpp"

int main(int argc, char** argv) {
  using namespace eggshade;
  reserveClosedStandardDescriptors();  // before anything opens a file that could take fd 1
  useReusingHeapPolicy();              // before any GL context, so that llvmpipe reuses its frame buffers
  const ParseResult parsed = parseCommandLine(argc, argv);
  if (!parsed.invocation) return parsed.exitCode;
  const Invocation& invocation = *parsed.invocation;
  switch (invocation.command) {
    case Command::Render: return runRender(invocation);
    case Command::Bench: return runBench(invocation);
    case Command::Probe: return runProbe(invocation);
    case Command::Slice: return runSlice(invocation);
    case Command::Mesh: return runMesh(invocation);
    case Command::PrintScene: return runPrintScene();
    case Command::View: return runView(invocation);
  }
  return 1;
}
