// Everything eggshade prints on stdout goes through here, so that a failed write is an error.
#pragma once

#include <string_view>

namespace eggshade {

// Writes all of `text` to file descriptor 1, or throws std::runtime_error("standard output:
// write failed: REASON"): a full disk or /dev/full, a closed stdout (EBADF), a pipe whose
// reader left while SIGPIPE is ignored (EPIPE; with SIGPIPE's default the process just ends,
// as every Unix filter does). docs/robustness.md. Unbuffered: one call, one write(2)
// (or a few, for a pipe that takes it in parts), so nothing waits in a buffer for an exit that
// could no longer report it.
void writeStandardOutput(std::string_view text);

// Run first thing in main: a standard descriptor the process was started without (`>&-`) is
// given /dev/null opened read-only, so that the next file opened (a shader cache, a scene) cannot
// become "stdout" and receive the output, and a write to it still fails (EBADF) as it should.
void reserveClosedStandardDescriptors();

}  // namespace eggshade
