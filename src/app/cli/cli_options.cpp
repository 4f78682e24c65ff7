// The options several subcommands share, and the validators of every option's value
// (docs/command-line.md): decimal integers in a stated range, names from the tables, outputs
// named for what they hold.
#include "app/cli/cli_options.hpp"

#include <algorithm>

#include "app/cli/cli_numbers.hpp"
#include "core/ascii_case.hpp"
#include "core/egg.hpp"
#include "core/scene_rules.hpp"
#include "core/terminal_text.hpp"
#include "core/terms.hpp"

namespace eggshade::cli_options {
namespace {

// Integer options are validated here, not by CLI11, whose conversion reads "064" as octal and
// "0x40" as hex and skips leading spaces. A valid value is rewritten in canonical decimal before
// CLI11 converts it (these validators are added with transform(), which may change the text;
// check() would work on a copy), so that conversion can only agree. Every option, integer or
// not, rejects an empty value.
CLI::Validator decimal(long long min, long long max, bool even, const std::string& allowed) {
  return CLI::Validator(
      [=](std::string& value) -> std::string {
        const std::optional<long long> n = parseDecimalInteger(value);
        if (!n || *n < min || *n > max || (even && *n % 2 != 0))
          return "must be " + allowed + " (got " + (value.empty() ? "an empty value" : terminalSafe(value)) +
                 ")";
        value = std::to_string(*n);
        return {};
      },
      "");  // the option's help text states the range
}

// One of a few integers (MSAA sample counts).
CLI::Validator integerOneOf(std::vector<long long> values, const std::string& allowed) {
  return CLI::Validator(
      [=](std::string& value) -> std::string {
        const std::optional<long long> n = parseDecimalInteger(value);
        if (!n || std::find(values.begin(), values.end(), *n) == values.end())
          return "must be " + allowed + " (got " + (value.empty() ? "an empty value" : terminalSafe(value)) +
                 ")";
        value = std::to_string(*n);
        return {};
      },
      "");
}

// A comparison side: a shading's key, optionally with "/" and a specular model's (the help text
// and the message say so in words: the twelve spellings would not fit a line).
const CLI::Validator kComparisonSide(
    [](std::string& value) -> std::string {
      ComparisonSide side;
      if (parseComparisonSide(value, side)) return {};
      std::string shadings;
      for (const SideShadingName& n : kSideShadingNames)
        shadings += (shadings.empty() ? "" : ", ") + std::string(n.key);
      return "must be one of " + shadings + ", optionally followed by /blinn or /phong (got " +
             (value.empty() ? "an empty value" : terminalSafe(value)) + ")";
    },
    "");

}  // namespace

std::vector<std::string> termNames() {
  std::vector<std::string> names;
  for (const TermChoice& choice : kTermChoices) names.push_back(choice.name);
  return names;
}
std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : " | ") + w;
  return text;
}

const CLI::Validator kSubdivisions =
    decimal(kMinSubdivisions, kMaxSubdivisions, true, rules::kSubdivisionsAllowed);
// The range in the options' help, from the same constants as the rule's words
// (SceneRules.TheWordsNameTheBoundsTheRulesHold).
const std::string kSubdivisionsRange =
    std::to_string(kMinSubdivisions) + "-" + std::to_string(kMaxSubdivisions);

// An integer in [min, max], with a message that says so (CLI11's Range prints doubles).
CLI::Validator integerIn(long long min, long long max) {
  return decimal(min, max, false, "an integer " + std::to_string(min) + "-" + std::to_string(max));
}

// An output file named for what is written into it (docs/command-line.md): a PNG's name ends in
// .png, an OBJ's in .obj (either case), so `-o x.jpg` never gets PNG bytes under a JPEG's name.
CLI::Validator outputEndingIn(const std::string& extension) { return outputEndingIn({extension}, extension); }

CLI::Validator outputEndingIn(const std::vector<std::string>& extensions, const std::string& allowed) {
  return CLI::Validator(
      [extensions, allowed](std::string& value) -> std::string {
        // The file's own name needs more than the extension: `.png` and `dir/.png` alike are a
        // hidden file with no name, never what was meant (docs/robustness.md).
        const std::size_t slash = value.find_last_of('/');
        const std::size_t nameLength = value.size() - (slash == std::string::npos ? 0 : slash + 1);
        for (const std::string& extension : extensions)
          if (nameLength > extension.size() &&
              asciiLowercase(value.substr(value.size() - extension.size())) == extension)
            return {};
        return "must be a file name ending in " + allowed + " (got " + terminalSafe(value) + ")";
      },
      "");
}

const CLI::Validator kNonEmpty(
    [](std::string& value) -> std::string { return value.empty() ? "must not be empty" : ""; }, "");

void addCommon(CLI::App& app, CommonOptions& o, CommonFlags& f) {
  app.add_option("--scene", o.scenePath, "Scene file (JSON); default: the built-in scene")
      ->check(kNonEmpty)
      ->type_name("FILE");
  app.add_option("--width", o.width, "Image width in pixels, 1-16384 (default 1280)")
      ->transform(integerIn(1, kMaxImageSide))
      ->type_name("W");
  app.add_option("--height", o.height, "Image height in pixels, 1-16384 (default 800)")
      ->transform(integerIn(1, kMaxImageSide))
      ->type_name("H");
  app.add_option("--shading", f.shading, joined(keysOf(kShadingNames)))
      ->check(kNonEmpty)
      ->check(CLI::IsMember(keysOf(kShadingNames)));
  app.add_option("--specular", f.specular, "blinn (half vector) | phong (reflection vector)")
      ->check(kNonEmpty)
      ->check(CLI::IsMember(keysOf(kSpecularModelNames)));
  app.add_option("--subdivisions", o.subdivisions, "Egg subdivisions N, even, " + kSubdivisionsRange)
      ->transform(kSubdivisions);
  app.add_option("--samples", o.samples, "MSAA samples: 1 (off), 2, 4, 8 or 16 (default 4)")
      ->transform(integerOneOf({1, 2, 4, 8, 16}, "1, 2, 4, 8 or 16"));
  app.add_option("--shaders", o.shaderDirectory,
                 "Read the GLSL files from DIR instead of the embedded copies")
      ->check(kNonEmpty)
      ->check(CLI::Validator(CLI::ExistingDirectory).description(""))
      ->type_name("DIR");
  app.add_option("--terms", f.terms, joined(termNames()) + ": which part of the equation is drawn")
      ->check(kNonEmpty)
      ->check(CLI::IsMember(termNames()));
}

void addSides(CLI::App& app, CommonFlags& f) {
  // A side is a shading, optionally with its own specular model: "phong/blinn".
  const std::string sides = joined(keysOf(kSideShadingNames)) + ", optionally /blinn or /phong";
  app.add_option("--left", f.left, sides + " (default gouraud)")->check(kComparisonSide)->type_name("SIDE");
  app.add_option("--right", f.right, sides + " (default phong)")->check(kComparisonSide)->type_name("SIDE");
}

void addComparison(CLI::App& app, CommonOptions& o, CommonFlags& f, const std::string& layoutDefault) {
  app.add_option("--layout", f.layout,
                 joined(keysOf(kLayoutNames)) +
                     ": one egg, two side by side, a wipe, or their difference (default " + layoutDefault +
                     ")")
      ->check(kNonEmpty)
      ->check(CLI::IsMember(keysOf(kLayoutNames)));
  addSides(app, f);
  app.add_option("--diff-gain", o.comparison.diffGain, "The difference view's gain, 1-32 (default 4)")
      ->transform(integerIn(kMinDiffGain, kMaxDiffGain))
      ->type_name("G");
}

void addEquation(CLI::App& app, CommonOptions& o) {
  app.add_option("--equation", o.equationPath,
                 "Your own lighting equation: GLSL of lightTerms() (docs/equation.md), drawn in every "
                 "shading and by the side custom")
      ->check(kNonEmpty)
      ->type_name("FILE.glsl");
}

void finishCommon(CommonOptions& o, const CommonFlags& f) {
  // The validators above have accepted only the tables' names.
  if (!f.shading.empty()) parseShading(f.shading, o.shading.emplace());
  if (!f.specular.empty()) parseSpecularModel(f.specular, o.specular.emplace());
  ComparisonOptions& c = o.comparison;
  if (!f.terms.empty()) c.terms = parseTerms(f.terms).value_or(kAllTerms);
  if (!f.layout.empty()) parseLayout(f.layout, c.layout);
  if (!f.left.empty()) parseComparisonSide(f.left, c.left);
  if (!f.right.empty()) parseComparisonSide(f.right, c.right);
}

const CLI::Validator kPixelPoint(
    [](std::string& value) -> std::string {
      const std::size_t comma = value.find(',');
      const auto coordinate = [&](std::string_view text) {
        const std::optional<long long> n = parseDecimalInteger(text);
        return n && *n >= 0 && *n < kMaxImageSide;
      };
      if (comma == std::string::npos || !coordinate(std::string_view(value).substr(0, comma)) ||
          !coordinate(std::string_view(value).substr(comma + 1)))
        return "must be X,Y: two integers 0-" + std::to_string(kMaxImageSide - 1) + " (got " +
               (value.empty() ? "an empty value" : terminalSafe(value)) + ")";
      return {};
    },
    "");

PixelPoint parsePixelPoint(const std::string& text) {
  const std::size_t comma = text.find(',');
  return {static_cast<int>(parseDecimalInteger(std::string_view(text).substr(0, comma)).value_or(0)),
          static_cast<int>(parseDecimalInteger(std::string_view(text).substr(comma + 1)).value_or(0))};
}

}  // namespace eggshade::cli_options
