// Names and cycling of the term choices.
#include "core/terms.hpp"

#include <iterator>

namespace eggshade {

const char* termsName(int mask) {
  for (const TermChoice& choice : kTermChoices)
    if (choice.mask == mask) return choice.name;
  return "custom";
}

std::optional<int> parseTerms(std::string_view name) {
  for (const TermChoice& choice : kTermChoices)
    if (name == choice.name) return choice.mask;
  return std::nullopt;
}

int nextTerms(int mask) {
  const std::size_t count = std::size(kTermChoices);
  for (std::size_t k = 0; k < count; ++k)
    if (kTermChoices[k].mask == mask) return kTermChoices[(k + 1) % count].mask;
  return kAllTerms;
}

}  // namespace eggshade
