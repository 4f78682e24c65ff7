// ASCII case folding for names and extensions (".PNG" is ".png"), one definition for every caller.
#pragma once

#include <cctype>
#include <string>

namespace eggshade {

// `text` with A-Z as a-z; other bytes (UTF-8 included) as they are.
inline std::string asciiLowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace eggshade
