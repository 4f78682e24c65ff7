// A strict decimal reader: std::from_chars, which knows no base prefixes, spaces or signs, on the
// digits, with the sign handled here.
#include "app/cli/cli_numbers.hpp"

#include <charconv>

namespace eggshade {

std::optional<long long> parseDecimalInteger(std::string_view text) {
  bool negative = false;
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) {
    negative = text.front() == '-';
    text.remove_prefix(1);
  }
  if (text.empty()) return std::nullopt;
  for (char c : text)
    if (c < '0' || c > '9') return std::nullopt;
  // Parsed as unsigned so that the most negative long long, whose magnitude has no positive
  // long long, is read too.
  unsigned long long magnitude = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), magnitude);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  constexpr unsigned long long kMaxMagnitude = 9223372036854775807ULL;  // LLONG_MAX
  if (magnitude > kMaxMagnitude + (negative ? 1 : 0)) return std::nullopt;
  if (!negative) return static_cast<long long>(magnitude);
  return magnitude == kMaxMagnitude + 1 ? static_cast<long long>(-kMaxMagnitude - 1)
                                        : -static_cast<long long>(magnitude);
}

}  // namespace eggshade
