// Escaping as git's quoted paths and curl's messages do it: nothing the terminal would act on
// gets through, and nothing is cut in the middle of a character.
#include "core/terminal_text.hpp"

#include <cstdint>
#include <cstdio>
#include <vector>

namespace eggshade {
namespace {

// The length of the valid UTF-8 sequence at text[at] and its code point, or 0 when the bytes
// there are not one (RFC 3629: no overlongs, no surrogates, nothing above U+10FFFF).
std::size_t decodeUtf8(std::string_view text, std::size_t at, std::uint32_t& codePoint) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[at + k]); };
  const unsigned char lead = byte(0);
  if (lead < 0x80) {
    codePoint = lead;
    return 1;
  }
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xbf;  // the allowed range of the second byte
  if (lead >= 0xc2 && lead <= 0xdf) {
    length = 2;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    length = 3;
    if (lead == 0xe0) low = 0xa0;   // overlong below U+0800
    if (lead == 0xed) high = 0x9f;  // UTF-16 surrogates
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    length = 4;
    if (lead == 0xf0) low = 0x90;   // overlong below U+10000
    if (lead == 0xf4) high = 0x8f;  // above U+10FFFF
  } else {
    return 0;
  }
  if (at + length > text.size()) return 0;
  if (byte(1) < low || byte(1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k)
    if (byte(k) < 0x80 || byte(k) > 0xbf) return 0;
  codePoint = lead & (length == 2 ? 0x1f : length == 3 ? 0x0f : 0x07);
  for (std::size_t k = 1; k < length; ++k) codePoint = (codePoint << 6) | (byte(k) & 0x3f);
  return length;
}

// Code points that move the cursor, change how the terminal reads what follows, or reorder the
// line as displayed (the "Trojan Source" bidirectional controls).
bool mustEscape(std::uint32_t c) {
  return c < 0x20 || c == 0x7f || (c >= 0x80 && c <= 0x9f) || c == 0x061c || c == 0x200e || c == 0x200f ||
         c == 0x2028 || c == 0x2029 || (c >= 0x202a && c <= 0x202e) || (c >= 0x2066 && c <= 0x2069);
}

}  // namespace

std::string terminalSafe(std::string_view text, std::size_t maxBytes) {
  static constexpr std::string_view kCut = "...";
  std::string out;
  std::vector<std::size_t> boundaries;  // where each unit written so far begins
  std::size_t at = 0;
  while (at < text.size()) {
    std::uint32_t c = 0;
    const std::size_t length = decodeUtf8(text, at, c);
    char unit[16];
    std::size_t unitLength = 0;
    if (length == 0) {
      unitLength = static_cast<std::size_t>(
          std::snprintf(unit, sizeof unit, "\\x%02x", static_cast<unsigned char>(text[at])));
    } else if (!mustEscape(c)) {
      for (std::size_t k = 0; k < length; ++k) unit[k] = text[at + k];
      unitLength = length;
    } else if (c == '\n' || c == '\r' || c == '\t') {
      unit[0] = '\\';
      unit[1] = c == '\n' ? 'n' : c == '\r' ? 'r' : 't';
      unitLength = 2;
    } else if (c < 0x80) {
      unitLength =
          static_cast<std::size_t>(std::snprintf(unit, sizeof unit, "\\x%02x", static_cast<unsigned>(c)));
    } else {
      unitLength =
          static_cast<std::size_t>(std::snprintf(unit, sizeof unit, "\\u%04x", static_cast<unsigned>(c)));
    }
    if (out.size() + unitLength > maxBytes) {
      // Too long: drop whole units until the marker fits within the bound too.
      while (!boundaries.empty() && out.size() + kCut.size() > maxBytes) {
        out.resize(boundaries.back());
        boundaries.pop_back();
      }
      out += kCut;
      return out;
    }
    boundaries.push_back(out.size());
    out.append(unit, unitLength);
    at += length == 0 ? 1 : length;
  }
  return out;
}

}  // namespace eggshade
