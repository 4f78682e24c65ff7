// The recent-files list on disk: a format in which any file name round-trips (a newline in a
// name included), and an update that merges with what another viewer wrote in the meantime.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace eggshade {

// The first line of the list (version 2). An older list has no such line: one name a line, taken
// as it is (still read, so an update keeps its entries).
inline constexpr std::string_view kRecentFilesHeader = "eggshade recent files 2";

// The list as text: the header, then one name a line with `\` written `\\` and a newline `\n`.
// Names that can never be a path (empty, not absolute, containing a NUL byte) are left out.
std::string formatRecentFiles(const std::vector<std::string>& names);

// The names in `text`, at most `max`, in order, without duplicates: absolute, non-empty, no NUL.
// A line with an unknown escape (`\` followed by anything but `\` or `n`) is damaged and
// skipped; so is a line of an old list that does not start with '/'.
std::vector<std::string> parseRecentFiles(std::string_view text, std::size_t max);

// `newest` first, then `names` without it, at most `max`.
std::vector<std::string> withNewest(const std::string& newest, const std::vector<std::string>& names,
                                    std::size_t max);

// The list kept in `path`; empty when it is missing, unreadable, not a regular file or larger
// than kMaxRecentFilesBytes.
std::vector<std::string> readRecentFilesAt(const std::string& path, std::size_t max);

// Puts `newest` first in the list kept in `path`: re-reads the file just before (so what another
// viewer added since is kept; `current`, this viewer's list, is used only when there is no
// readable file), writes it atomically and returns the merged list. Best effort: a failed write
// leaves the file as it was and still returns the merged list.
std::vector<std::string> rememberRecentFileAt(const std::string& path, const std::string& newest,
                                              const std::vector<std::string>& current, std::size_t max);

// Eight names of PATH_MAX bytes, each byte escaped: a larger file is not ours (or is damaged).
inline constexpr std::size_t kMaxRecentFilesBytes = 128 * 1024;

}  // namespace eggshade
