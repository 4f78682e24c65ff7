// The error line of README "Command line" (exit status and messages).
#include "app/errors.hpp"

#include <iostream>

namespace eggshade {

void reportError(const std::string& text) {
  const std::size_t newline = text.find('\n');
  std::cerr << "eggshade: error: " << text.substr(0, newline) << "\n";
  if (newline != std::string::npos) std::cerr << text.substr(newline + 1) << "\n";
}

}  // namespace eggshade
