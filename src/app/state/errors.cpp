// The error line of docs/command-line.md (exit status and messages).
#include "app/state/errors.hpp"

#include <iostream>
#include <string_view>

#include "core/terminal_text.hpp"

namespace eggshade {

void reportError(const std::string& text) {
  // Every piece of user text in a message was escaped where it was quoted; the lines are guarded
  // once more as a whole (an idempotent pass), so nothing raw reaches the terminal whatever its
  // source (docs/robustness.md).
  const std::size_t newline = text.find('\n');
  std::cerr << "eggshade: error: "
            << terminalSafe(std::string_view(text).substr(0, newline), kMessageLineBytes) << "\n";
  for (std::size_t start = newline; start != std::string::npos;) {
    const std::size_t end = text.find('\n', start + 1);
    std::cerr << terminalSafe(std::string_view(text).substr(start + 1, end - start - 1), kMessageLineBytes)
              << "\n";
    start = end;
  }
}

void reportWarning(const std::string& text) {
  std::cerr << "eggshade: warning: " << terminalSafe(text, kMessageLineBytes) << "\n";
}

}  // namespace eggshade
