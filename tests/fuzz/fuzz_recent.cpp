// libFuzzer target for the recent-files list's reader (app/state/recent_files.hpp): any bytes parse to
// at most kMax names, each absolute, NUL-free and distinct, and writing them back and reading
// that gives the same names (the list is stable under a save). Independently, the input split at
// NUL bytes into names (each made absolute) must survive formatting and parsing unchanged: any
// byte sequence a path can hold round-trips.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "app/state/recent_files.hpp"

namespace {

constexpr std::size_t kMax = 8;

void require(bool condition) {
  if (!condition) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string> names = eggshade::parseRecentFiles(text, kMax);
  require(names.size() <= kMax);
  require(std::set<std::string>(names.begin(), names.end()).size() == names.size());
  for (const std::string& name : names)
    require(!name.empty() && name.front() == '/' && name.find('\0') == std::string::npos);
  require(eggshade::parseRecentFiles(eggshade::formatRecentFiles(names), kMax) == names);

  std::vector<std::string> paths;
  std::set<std::string> seen;
  for (std::size_t start = 0; start <= text.size() && paths.size() < kMax;) {
    const std::size_t end = std::min(text.find('\0', start), text.size());
    const std::string path = "/" + std::string(text.substr(start, end - start));
    if (seen.insert(path).second) paths.push_back(path);
    start = end + 1;
  }
  require(eggshade::parseRecentFiles(eggshade::formatRecentFiles(paths), kMax) == paths);
  return 0;
}
