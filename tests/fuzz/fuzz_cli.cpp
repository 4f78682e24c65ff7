// libFuzzer target for the command line's numbers (docs/robustness.md): any text is an
// integer to parseDecimalInteger() exactly when it is an optional sign and ASCII digits within
// long long, with the value a reference reader gives; and through parseCommandLine() a --width,
// --height, --frames or --x value is accepted exactly when it is such an integer in range, with
// that value (CLI11's own base-0 conversion must never be what decides). The input's first
// bytes pick the option; the rest, split at NUL bytes, are the values and, at times, extra
// arguments, so the whole parser is exercised too.
#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/cli.hpp"
#include "app/cli/cli_numbers.hpp"

namespace {

// The rule, written independently: sign, digits, and the value in 128 bits.
std::optional<long long> reference(const std::string& text) {
  std::size_t at = 0;
  bool negative = false;
  if (at < text.size() && (text[at] == '+' || text[at] == '-')) negative = text[at++] == '-';
  if (at == text.size()) return std::nullopt;
  __int128 value = 0;
  for (; at < text.size(); ++at) {
    if (text[at] < '0' || text[at] > '9') return std::nullopt;
    value = value * 10 + (text[at] - '0');
    if (value > (static_cast<__int128>(1) << 64)) value = static_cast<__int128>(1) << 64;  // saturate
  }
  if (negative) value = -value;
  if (value > INT64_MAX || value < INT64_MIN) return std::nullopt;
  return static_cast<long long>(value);
}

[[noreturn]] void failure(const char* what, const std::string& text) {
  std::fprintf(stderr, "%s: \"", what);
  for (unsigned char c : text) std::fprintf(stderr, c >= 0x20 && c < 0x7f ? "%c" : "\\x%02x", c);
  std::fprintf(stderr, "\"\n");
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // parseCommandLine prints help on fd 1 and usage errors on std::cerr: neither is wanted here.
  const int null = ::open("/dev/null", O_WRONLY);
  if (null >= 0) ::dup2(null, STDOUT_FILENO);
  std::cerr.setstate(std::ios::badbit);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace eggshade;
  if (size == 0) return 0;
  const std::string input(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::vector<std::string> pieces(1);
  for (char c : input) {
    if (c == '\0')
      pieces.emplace_back();
    else
      pieces.back().push_back(c);
  }
  const std::string& value = pieces.front();

  const std::optional<long long> parsed = parseDecimalInteger(value), expected = reference(value);
  if (parsed != expected) failure("parseDecimalInteger disagrees with the rule", value);

  struct Option {
    const char* command;
    const char* flag;
    long long min, max;
  };
  static const Option options[] = {{"render", "--width", 1, 16384},
                                   {"render", "--height", 1, 16384},
                                   {"bench", "--frames", 1, 1000000},
                                   {"probe", "--x", 0, 1279}};
  const Option& option = options[data[0] % 4];
  std::vector<std::string> args = {"eggshade", option.command, option.flag, value};
  if (std::string(option.command) == "render") args.insert(args.end(), {"--output", "fuzz.png"});
  if (std::string(option.command) == "probe") args.insert(args.end(), {"--y", "0"});
  const bool extra = data[0] & 0x80;  // then the other pieces go on the command line as well
  if (extra)
    for (std::size_t k = 1; k < pieces.size() && k < 12; ++k) args.push_back(pieces[k]);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const ParseResult result = parseCommandLine(static_cast<int>(args.size()), argv.data());
  const bool inRange = expected && *expected >= option.min && *expected <= option.max;
  if (!extra && inRange != result.invocation.has_value())
    failure("the option's verdict breaks the rule", value);
  if (!result.invocation) return 0;
  if (!inRange) failure("an option value outside the rule was accepted", value);
  const Invocation& inv = *result.invocation;
  const long long got = data[0] % 4 == 0   ? inv.common.width
                        : data[0] % 4 == 1 ? inv.common.height
                        : data[0] % 4 == 2 ? inv.frames
                                           : inv.probeX;
  if (got != *expected) failure("the option's value is not the decimal one", value);
  return 0;
}
