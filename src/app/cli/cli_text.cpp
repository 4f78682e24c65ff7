// Edit distance and the closest name for "did you mean" (a subcommand's, an option's), CLI11's
// list of unexpected arguments in the order typed, and the help's wrapping to 80 columns.
#include "app/cli/cli_text.hpp"

#include <algorithm>
#include <filesystem>
#include <utility>

#include "core/terminal_text.hpp"

namespace eggshade {
namespace {

std::string withoutDashes(const std::string& name) {
  const std::size_t start = name.find_first_not_of('-');
  return start == std::string::npos ? std::string() : name.substr(start);
}

// Display columns of UTF-8 text: every byte that does not continue a character.
std::size_t columnsOf(const std::string& text) {
  return static_cast<std::size_t>(std::count_if(
      text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

// Where a long line's continuation starts: after the leading spaces, a first field, then two or
// more spaces, the description's column ("  --scene FILE     Scene file", "  G / P / F   ...");
// otherwise the line's own indentation.
std::size_t continuationColumn(const std::string& line, std::size_t columns) {
  const std::size_t start = line.find_first_not_of(' ');
  if (start == std::string::npos) return 0;
  const std::size_t gap = line.find("  ", start);
  if (gap != std::string::npos) {
    const std::size_t text = line.find_first_not_of(' ', gap);
    if (text != std::string::npos && text < columns / 2) return text;
  }
  return start;
}

std::string wrapLine(const std::string& line, std::size_t columns) {
  if (columnsOf(line) <= columns) return line + "\n";
  const std::size_t indent = continuationColumn(line, columns);
  std::string out, rest = line;
  while (columnsOf(rest) > columns) {
    // The last space that ends the line within the limit, past the indentation, not after
    // "(default" (the default stays on its option's line).
    std::size_t cut = std::string::npos, seen = 0;
    for (std::size_t k = 0; k < rest.size(); ++k) {
      if ((static_cast<unsigned char>(rest[k]) & 0xC0) != 0x80) ++seen;  // columns up to k
      if (seen - 1 > columns) break;
      const bool afterDefault = k >= 8 && rest.compare(k - 8, 8, "(default") == 0;
      if (rest[k] == ' ' && k > indent && !afterDefault &&
          rest.find_first_not_of(' ', k) != std::string::npos)
        cut = k;
    }
    if (cut == std::string::npos) break;  // one word wider than the line: left as it is
    std::size_t end = cut;
    while (end > 0 && rest[end - 1] == ' ') --end;
    out += rest.substr(0, end) + "\n";
    rest = std::string(indent, ' ') + rest.substr(rest.find_first_not_of(' ', cut));
  }
  return out + rest + "\n";
}

}  // namespace

std::size_t editDistance(const std::string& a, const std::string& b) {
  // Optimal string alignment: the Levenshtein table plus neighbour swaps.
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

std::vector<std::string> closeNames(const std::string& typed, const std::vector<std::string>& candidates) {
  const std::string word = withoutDashes(typed);
  std::vector<std::pair<std::size_t, std::string>> close;
  for (const std::string& candidate : candidates) {
    const std::string name = withoutDashes(candidate);
    if (name.empty() || name == word) continue;
    const std::size_t distance = editDistance(word, name);
    if (distance <= std::max<std::size_t>(2, name.size() / 2) && distance < word.size())
      close.emplace_back(distance, candidate);
  }
  std::stable_sort(close.begin(), close.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> names;
  for (const auto& c : close) names.push_back(c.second);
  return names;
}

std::optional<std::string> closestName(const std::string& typed, const std::vector<std::string>& candidates) {
  const std::vector<std::string> names = closeNames(typed, candidates);
  return names.empty() ? std::nullopt : std::optional<std::string>(names.front());
}

std::optional<std::string> notASubcommand(const std::string& word,
                                          const std::vector<std::string>& subcommands) {
  std::error_code error;
  if (word.empty() || word[0] == '-' || word.find_first_of("./") != std::string::npos ||
      std::filesystem::exists(word, error) ||
      std::find(subcommands.begin(), subcommands.end(), word) != subcommands.end())
    return std::nullopt;
  if (const std::optional<std::string> close = closestName(word, subcommands))
    return terminalSafe(word) + ": no such subcommand or scene file; did you mean " + *close + "?";
  std::string all;
  for (const std::string& name : subcommands) all += (all.empty() ? "" : " | ") + name;
  return terminalSafe(word) + ": no such subcommand or scene file (subcommands: " + all + ")";
}

std::string inTypedOrder(const std::string& message, int argc, char** argv) {
  const std::size_t colon = message.rfind(": ");
  if (colon == std::string::npos) return message;
  std::vector<std::string> listed;
  for (std::size_t at = colon + 2; at <= message.size();) {
    const std::size_t space = std::min(message.find(' ', at), message.size());
    if (space > at) listed.push_back(message.substr(at, space - at));
    at = space + 1;
  }
  std::string ordered;
  for (int k = 1; k < argc; ++k)
    for (auto it = listed.begin(); it != listed.end(); ++it)
      if (*it == argv[k]) {
        ordered += (ordered.empty() ? "" : " ") + *it;
        listed.erase(it);
        break;
      }
  return listed.empty() ? message.substr(0, colon + 2) + ordered : message;
}

std::string wrapHelp(const std::string& text, std::size_t columns) {
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    out += wrapLine(text.substr(at, end - at), columns);
    at = end + 1;
  }
  if (!text.empty() && text.back() != '\n' && !out.empty()) out.pop_back();
  return out;
}

std::string optionSuggestion(const std::vector<std::string>& options,
                             const std::function<bool(const std::string&, const std::string&)>& takes,
                             int argc, char** argv) {
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    const std::string word = arg.substr(0, arg.find('='));
    if (word.rfind("--", 0) != 0 || std::find(options.begin(), options.end(), word) != options.end())
      continue;
    const std::vector<std::string> close = closeNames(word, options);
    if (close.empty()) continue;
    const std::string value = arg.find('=') != std::string::npos ? arg.substr(arg.find('=') + 1)
                              : k + 1 < argc                     ? std::string(argv[k + 1])
                                                                 : std::string();
    for (const std::string& name : close)
      if (takes(name, value)) return "; did you mean " + name + "?";
    // One edit is a typo of that name; two or more may be another option's too.
    const std::size_t best = editDistance(word.substr(2), close.front().substr(2));
    const bool alike =
        close.size() > 1 && best >= 2 && editDistance(word.substr(2), close[1].substr(2)) <= best + 1;
    return "; did you mean " + close.front() + (alike ? " or " + close[1] : "") + "?";
  }
  return {};
}

}  // namespace eggshade
