// Integers on the command line: decimal only (docs/robustness.md), whatever CLI11 takes.
#pragma once

#include <optional>
#include <string_view>

namespace eggshade {

// The integer `text` spells in decimal (docs/robustness.md): an optional + or - and one
// or more ASCII digits, nothing else. Leading zeros are decimal ("064" is 64, not octal 52);
// "0x40", " 64", "64 ", "", "6_4", "1e2" are not integers; a value outside long long is
// nullopt too (the caller's range message then covers it).
std::optional<long long> parseDecimalInteger(std::string_view text);

}  // namespace eggshade
