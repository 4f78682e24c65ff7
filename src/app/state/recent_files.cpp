// The recent-files list's format (escaped names under a version line) and its merging update.
#include "app/state/recent_files.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/file_input.hpp"

namespace eggshade {
namespace {

bool isPathName(std::string_view name) {
  return !name.empty() && name.front() == '/' && name.find('\0') == std::string_view::npos;
}

// One line of a version-2 list back to the name; nullopt for a damaged escape.
std::optional<std::string> unescaped(std::string_view line) {
  std::string name;
  for (std::size_t k = 0; k < line.size(); ++k) {
    if (line[k] != '\\') {
      name += line[k];
      continue;
    }
    if (++k == line.size()) return std::nullopt;  // a trailing lone backslash
    if (line[k] == '\\')
      name += '\\';
    else if (line[k] == 'n')
      name += '\n';
    else
      return std::nullopt;
  }
  return name;
}

void addUnique(std::vector<std::string>& names, std::string name, std::size_t max) {
  if (names.size() < max && isPathName(name) && std::find(names.begin(), names.end(), name) == names.end())
    names.push_back(std::move(name));
}

}  // namespace

std::string formatRecentFiles(const std::vector<std::string>& names) {
  std::string text(kRecentFilesHeader);
  text += '\n';
  for (const std::string& name : names) {
    if (!isPathName(name)) continue;
    for (char c : name) {
      if (c == '\\')
        text += "\\\\";
      else if (c == '\n')
        text += "\\n";
      else
        text += c;
    }
    text += '\n';
  }
  return text;
}

std::vector<std::string> parseRecentFiles(std::string_view text, std::size_t max) {
  std::vector<std::string> lines;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    lines.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  std::vector<std::string> names;
  const bool escaped = !lines.empty() && lines.front() == kRecentFilesHeader;
  for (std::size_t k = escaped ? 1 : 0; k < lines.size(); ++k) {
    if (!escaped) {
      addUnique(names, lines[k], max);  // an old list: the line is the name
    } else if (std::optional<std::string> name = unescaped(lines[k])) {
      addUnique(names, std::move(*name), max);
    }
  }
  return names;
}

std::vector<std::string> withNewest(const std::string& newest, const std::vector<std::string>& names,
                                    std::size_t max) {
  std::vector<std::string> merged;
  addUnique(merged, newest, max);
  for (const std::string& name : names) addUnique(merged, name, max);
  return merged;
}

std::vector<std::string> readRecentFilesAt(const std::string& path, std::size_t max) {
  try {
    return parseRecentFiles(readRegularFile(path, kMaxRecentFilesBytes, "is larger than 128 KiB"), max);
  } catch (const FileInputError&) {
    return {};  // missing, unreadable, not a regular file or too large: no recent files
  }
}

std::vector<std::string> rememberRecentFileAt(const std::string& path, const std::string& newest,
                                              const std::vector<std::string>& current, std::size_t max) {
  std::error_code error;
  const bool onDisk = std::filesystem::is_regular_file(path, error);
  const std::vector<std::string> base = onDisk ? readRecentFilesAt(path, max) : current;
  std::vector<std::string> merged = withNewest(newest, base, max);
  try {
    writeFileAtomically(path, formatRecentFiles(merged));
  } catch (const std::exception&) {
    // The list is a convenience: a read-only config directory must not disturb the viewer.
  }
  return merged;
}

}  // namespace eggshade
