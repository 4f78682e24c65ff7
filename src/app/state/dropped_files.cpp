// Turning a dropped item (a text/uri-list line) into a local path, strictly.
#include "app/state/dropped_files.hpp"

#include <cctype>
#include <optional>

#include "app/state/messages.hpp"
#include "core/ascii_case.hpp"
#include "core/terminal_text.hpp"

namespace eggshade {
namespace {

// RFC 3986's scheme: a letter, then letters, digits, '+', '-', '.', then ':'.
std::optional<std::string> schemeOf(const std::string& item) {
  if (item.empty() || !std::isalpha(static_cast<unsigned char>(item[0]))) return std::nullopt;
  for (std::size_t k = 1; k < item.size(); ++k) {
    const char c = item[k];
    if (c == ':') return item.substr(0, k);
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.') return std::nullopt;
  }
  return std::nullopt;
}

// tr(english) with its "{}" replaced by `value`: the value is a name from the drop, never a
// printf format.
std::string trWith(const char* english, const std::string& value) {
  std::string text = tr(english);
  const std::size_t at = text.find("{}");
  if (at != std::string::npos) text.replace(at, 2, value);
  return text;
}

}  // namespace

std::variant<std::string, DropRefusal> localPathFromDrop(const std::string& item) {
  const auto refuse = [&](const std::string& why) {
    return DropRefusal{trWith("dropped {}:", terminalSafe(item, kQuotedPathBytes)) + " " + why};
  };
  if (!item.empty() && item.front() == '/') return item;  // a plain path, as it is
  const std::optional<std::string> scheme = schemeOf(item);
  if (!scheme)
    return refuse(tr("not a file on this computer (a relative name; drop a file from a file manager)"));
  if (asciiLowercase(*scheme) != "file")
    return refuse(
        trWith("not a file on this computer ({}: addresses cannot be opened; download the file and "
               "drop it from a file manager)",
               terminalSafe(*scheme)));
  std::string rest = item.substr(scheme->size() + 1);
  if (rest.rfind("//", 0) == 0) {  // file://HOST/path: only this computer
    const std::size_t slash = rest.find('/', 2);
    const std::string host = rest.substr(2, slash == std::string::npos ? std::string::npos : slash - 2);
    if (!host.empty() && asciiLowercase(host) != "localhost")
      return refuse(
          trWith("a file on another computer (host {}); only local files can be opened", terminalSafe(host)));
    rest = slash == std::string::npos ? std::string() : rest.substr(slash);
  }
  if (rest.empty() || rest.front() != '/') return refuse(tr("a file URI without an absolute path"));
  std::string path;
  for (std::size_t k = 0; k < rest.size(); ++k) {
    if (rest[k] != '%') {
      path += rest[k];
      continue;
    }
    const int high = k + 2 < rest.size() ? hexDigit(rest[k + 1]) : -1;
    const int low = k + 2 < rest.size() ? hexDigit(rest[k + 2]) : -1;
    if (high < 0 || low < 0)
      return refuse(tr("a malformed percent-escape (a % must be followed by two hex digits)"));
    if (high == 0 && low == 0) return refuse(tr("%00 (a NUL byte) cannot be part of a file name"));
    path += static_cast<char>(high * 16 + low);
    k += 2;
  }
  return path;
}

}  // namespace eggshade
