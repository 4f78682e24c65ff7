// Lays the controls table out in aligned columns of plain text.
#include "app/controls.hpp"

#include <algorithm>
#include <cstring>
#include <iterator>

namespace eggshade {

std::string controlsText(int columns) {
  std::size_t inputWidth = 0, actionWidth = 0;
  for (const Control& c : kControls) {
    inputWidth = std::max(inputWidth, std::strlen(c.input));
    actionWidth = std::max(actionWidth, std::strlen(c.action));
  }
  const std::size_t count = std::size(kControls), rows = (count + columns - 1) / columns;
  std::string text;
  for (std::size_t row = 0; row < rows; ++row) {
    std::string line = " ";
    for (int column = 0; column < columns; ++column) {
      const std::size_t k = row + rows * static_cast<std::size_t>(column);
      if (k >= count) break;
      const Control& c = kControls[k];
      line += " " + std::string(c.input) + std::string(inputWidth - std::strlen(c.input) + 2, ' ') + c.action;
      if (column + 1 < columns) line += std::string(actionWidth - std::strlen(c.action) + 1, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    text += line + "\n";
  }
  return text;
}

}  // namespace eggshade
