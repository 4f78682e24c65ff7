// Writing output files so that a failed run never leaves a partial file or damages an old one.
#pragma once

#include <string>
#include <string_view>

namespace eggshade {

// Writes `bytes` to a temporary file beside `path` (same directory, so the rename cannot cross
// file systems), flushes and fsyncs it, renames it over `path` and fsyncs the directory. On any
// failure the temporary file is removed, `path` is untouched, and std::runtime_error says
// "PATH: what failed: strerror".
void writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace eggshade
