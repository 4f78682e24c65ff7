// The command line's text for people: the closest name to a misspelled option or subcommand
// ("did you mean"), and the help wrapped to a terminal's 80 columns (docs/command-line.md).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace eggshade {

// Edits from `a` to `b`: insertions, deletions, substitutions and swaps of two neighbours.
std::size_t editDistance(const std::string& a, const std::string& b);

// The candidate closest to `typed` when it is close, as git suggests commands: at most 2 edits,
// or half the candidate's length, and fewer edits than `typed` has characters (leading dashes
// do not count). Nothing when none is close.
std::optional<std::string> closestName(const std::string& typed, const std::vector<std::string>& candidates);
// Every candidate that is close by that rule, the closest first (ties in the candidates' order).
std::vector<std::string> closeNames(const std::string& typed, const std::vector<std::string>& candidates);

// "; did you mean --shading?" for the first option typed (`argv`) that is not one of `options`
// (their "--" names) but close to one; empty when none is. A value after it picks the option
// that takes it (`takes(option, value)`: "--shade phong" is --shading, not --shaders); else the
// closest, and the next when nearly as close.
std::string optionSuggestion(const std::vector<std::string>& options,
                             const std::function<bool(const std::string&, const std::string&)>& takes,
                             int argc, char** argv);

// A first argument that is neither a subcommand nor a scene file but looks like a word typed as
// a subcommand ("eggshade rendr"): no dot, no slash, no such file. The usage error's text then
// (naming the closest subcommand, else all of them); nothing when the argument may be a file.
std::optional<std::string> notASubcommand(const std::string& word,
                                          const std::vector<std::string>& subcommands);

// "…: c b a" (CLI11's list of unexpected arguments, last first) as "…: a b c", in argv's order.
std::string inTypedOrder(const std::string& message, int argc, char** argv);

inline constexpr std::size_t kHelpColumns = 80;

// `text` with every line longer than `columns` broken at spaces; the continuation lines start
// under the line's text column (an option's or a key's description, else its indentation). A
// space after "(default" never breaks, so the default stays with its option's words.
std::string wrapHelp(const std::string& text, std::size_t columns = kHelpColumns);

}  // namespace eggshade
