// User text quoted in a message, made safe for a terminal: the one function every error uses.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace eggshade {

// How long a quoted piece may be, in bytes of the escaped text (the cut adds "...").
inline constexpr std::size_t kQuotedValueBytes = 64;    // keys, values, command-line arguments
inline constexpr std::size_t kQuotedPathBytes = 512;    // file and directory names
inline constexpr std::size_t kMessageLineBytes = 4096;  // a whole message line, the last guard

// `text` as it may be shown on a terminal (docs/robustness.md): printable ASCII and
// valid UTF-8 stay as they are; control characters (C0, DEL, C1), the Unicode line and paragraph
// separators and the bidirectional controls are written as \n, \r, \t, \xHH (C0 and DEL) or
// \uHHHH; each byte that is not part of valid UTF-8 (overlong, surrogate, beyond U+10FFFF,
// truncated) is written as \xHH. A backslash is kept as it is, so the function is idempotent:
// text that went through it once is unchanged by a second pass (messages are made of escaped
// pieces and guarded again as a whole). When the result would exceed `maxBytes` it is cut on a
// character boundary (never inside a UTF-8 sequence or an escape) and "..." is appended.
std::string terminalSafe(std::string_view text, std::size_t maxBytes = kQuotedValueBytes);

}  // namespace eggshade
