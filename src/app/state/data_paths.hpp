// Where eggshade's installed data are: the one answer to "where are the example scenes", for the
// command line's help, the viewer's Examples list and whatever else opens them (docs/install.md).
#pragma once

#include <filesystem>
#include <vector>

namespace eggshade {

// The directory of the example scenes, or empty when there is none. Searched in this order:
//   1. beside the running binary as installed: BINDIR/../share/eggshade/scenes (so an installed
//      tree works from any prefix, and keeps working when moved as a whole);
//   2. beside the binary in the build tree: build/share/eggshade/scenes (CMake links it to the
//      source's assets/scenes);
//   3. each directory of $XDG_DATA_DIRS (default /usr/local/share:/usr/share) + /eggshade/scenes,
//      for a binary copied away from its data.
std::filesystem::path exampleScenesDirectory();

// The example scenes (the *.json files of that directory), sorted by name; empty without one.
std::vector<std::filesystem::path> exampleScenes();

// The scene files (regular files named *.json) in `dir`, sorted by name; empty when `dir` is
// empty or cannot be read.
std::vector<std::filesystem::path> sceneFilesIn(const std::filesystem::path& dir);

// What exampleScenesDirectory() does, for a given binary and value of XDG_DATA_DIRS (nullptr:
// unset); for the tests.
std::filesystem::path findExampleScenesDirectory(const std::filesystem::path& binary,
                                                 const char* xdgDataDirs);

}  // namespace eggshade
