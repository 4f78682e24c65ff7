// Writing output files so that a failed run never leaves a partial file or damages an old one.
#pragma once

#include <string>
#include <string_view>

namespace eggshade {

// Writes `bytes` to a temporary file beside `path` (same directory, so the rename cannot cross
// file systems), flushes and fsyncs it, renames it over `path` and fsyncs the directory. On any
// failure the temporary file is removed, `path` is untouched, and std::runtime_error says
// "PATH: what failed: strerror". What is already at `path` decides (docs/robustness.md):
// a regular file is replaced keeping its permission bits and, where allowed, its owner, unless
// it has other hard links (refused); a symbolic link is followed and its target replaced; a
// character device or a FIFO is written in place (no rename, so not atomic); anything else (a
// directory, a socket, a block device) is refused. The temporary name fits in NAME_MAX however
// long the target's name is, and is removed if SIGINT, SIGTERM, SIGHUP or SIGXFSZ ends the
// process during the write (core/signal_cleanup.hpp).
void writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace eggshade
