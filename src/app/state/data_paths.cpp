// The search for the example scenes (data_paths.hpp): relative to the binary first, then XDG.
#include "app/state/data_paths.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <system_error>

#include "app/state/build_info.hpp"

namespace eggshade {
namespace fs = std::filesystem;

namespace {

bool isDirectory(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

}  // namespace

fs::path findExampleScenesDirectory(const fs::path& binary, const char* xdgDataDirs) {
  std::vector<fs::path> candidates;
  if (!binary.empty()) {
    const fs::path dir = binary.parent_path();
    candidates.push_back(dir / build_info::kDataDirFromBinary / "scenes");
    candidates.push_back(dir / "share" / "eggshade" / "scenes");
  }
  // XDG Base Directory Specification: unset or empty means /usr/local/share/:/usr/share/;
  // relative entries are invalid and ignored.
  const std::string xdg = xdgDataDirs && *xdgDataDirs ? xdgDataDirs : "/usr/local/share:/usr/share";
  for (std::size_t start = 0; start <= xdg.size();) {
    const std::size_t end = std::min(xdg.find(':', start), xdg.size());
    const fs::path entry = xdg.substr(start, end - start);
    if (entry.is_absolute()) candidates.push_back(entry / "eggshade" / "scenes");
    start = end + 1;
  }
  for (const fs::path& c : candidates) {
    const fs::path dir = c.lexically_normal();  // the binary's path has no symlinks: /proc/self/exe
    if (isDirectory(dir)) return dir;
  }
  return {};
}

fs::path exampleScenesDirectory() {
  std::error_code ec;
  const fs::path binary = fs::read_symlink("/proc/self/exe", ec);  // symlinks to it resolved
  return findExampleScenesDirectory(ec ? fs::path() : binary, std::getenv("XDG_DATA_DIRS"));
}

std::vector<fs::path> exampleScenes() { return sceneFilesIn(exampleScenesDirectory()); }

std::vector<fs::path> sceneFilesIn(const fs::path& dir) {
  std::vector<fs::path> scenes;
  if (dir.empty()) return scenes;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code typeError;
    if (it->path().extension() == ".json" && it->is_regular_file(typeError)) scenes.push_back(it->path());
  }
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

}  // namespace eggshade
