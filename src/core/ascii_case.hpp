// ASCII case folding for names and extensions (".PNG" is ".png") and hex digits (a %XX escape of
// an address or a dropped file:// URI), one definition for every caller.
#pragma once

#include <cctype>
#include <string>

namespace eggshade {

// `text` with A-Z as a-z; other bytes (UTF-8 included) as they are.
inline std::string asciiLowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// The value of one hex digit (0-9, a-f, A-F), or -1 for any other byte.
inline int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace eggshade
