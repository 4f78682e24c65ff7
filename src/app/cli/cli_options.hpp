// The options several subcommands share and the validators of every option's value, for the
// subcommands' set-up in cli.cpp (private to app/cli).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/cli.hpp"

namespace eggshade::cli_options {

inline constexpr int kMaxImageSide = 16384;

// The names of the choices, from their tables.
template <typename Names>
std::vector<std::string> keysOf(const Names& names) {
  std::vector<std::string> keys;
  for (const auto& n : names) keys.push_back(n.key);
  return keys;
}
std::vector<std::string> termNames();
// "a | b | c".
std::string joined(const std::vector<std::string>& words);

// An integer in [min, max], decimal only, with a message that says so.
CLI::Validator integerIn(long long min, long long max);
// An output file named for what is written into it: its name ends in `extension` (any case).
CLI::Validator outputEndingIn(const std::string& extension);
// ... or in one of `extensions`, which `allowed` names in the message (".png or .gif").
CLI::Validator outputEndingIn(const std::vector<std::string>& extensions, const std::string& allowed);
extern const CLI::Validator kNonEmpty;
extern const CLI::Validator kSubdivisions;
extern const std::string kSubdivisionsRange;
// "X,Y": a pixel from the top-left, two decimal integers 0 to kMaxImageSide − 1.
extern const CLI::Validator kPixelPoint;
// The pixel a value kPixelPoint accepted names.
PixelPoint parsePixelPoint(const std::string& text);

// What the shared options leave to finishCommon: names, checked, turned into values there.
struct CommonFlags {
  std::string shading, specular, terms, layout, left, right;
};
// --scene, --width, --height, --shading, --specular, --subdivisions, --samples, --shaders, --terms.
void addCommon(CLI::App& app, CommonOptions& o, CommonFlags& f);
// --left and --right: the comparison's sides.
void addSides(CLI::App& app, CommonFlags& f);
// --layout (`layoutDefault` names the command's default for its help), the sides, --diff-gain.
void addComparison(CLI::App& app, CommonOptions& o, CommonFlags& f, const std::string& layoutDefault);
void finishCommon(CommonOptions& o, const CommonFlags& f);
// --equation FILE.glsl (view, render): the user's lighting equation (docs/equation.md).
void addEquation(CLI::App& app, CommonOptions& o);

// `render --animate KIND --frames K --fps F` (cli_animation.cpp): the options, and after the
// parse the animation they ask for, or the usage error's line (without "eggshade: error: ").
struct AnimationFlags {
  std::string kind;
  int frames = 0, fps = 0;  // 0: not given
};
void addAnimation(CLI::App& render, AnimationFlags& f);
std::optional<std::string> finishAnimation(const AnimationFlags& f, Invocation& inv);

}  // namespace eggshade::cli_options
