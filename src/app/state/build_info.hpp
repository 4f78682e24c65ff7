// What this build of eggshade is (version, commit) and where its data lie from the binary.
// The values are written at configure time by cmake/BuildInfo.cmake (docs/install.md).
#pragma once

#include <string>

namespace eggshade::build_info {

extern const char* const kVersion;     // the project's version, "0.1.0"
extern const char* const kCommit;      // 12 hex digits of the commit built; "" when not from a clone
extern const char* const kCommitDate;  // that commit's date (UTC), "YYYY-MM-DD"; "" likewise
// The installed data directory relative to the installed binary's directory ("../share/eggshade").
extern const char* const kDataDirFromBinary;

// One line for --version: "eggshade 0.1.0 (commit 27ed164d4a8b, 2026-12-15)", or
// "eggshade 0.1.0" for a build from a tarball.
inline std::string versionLine() {
  std::string line = std::string("eggshade ") + kVersion;
  if (*kCommit) line += std::string(" (commit ") + kCommit + ", " + kCommitDate + ")";
  return line;
}

}  // namespace eggshade::build_info
