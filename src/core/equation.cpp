// The checks of a user's lighting equation before compiling, and its declared sliders.
#include "core/equation.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "core/file_input.hpp"
#include "core/terminal_text.hpp"

namespace eggshade {
namespace {

bool isIdentifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// One line split into its code (comments blanked) and the text of a `//` comment ending it.
struct SplitLine {
  std::string code, lineComment;
};

// Splits `line`, carrying whether a /* comment is still open across lines in `inBlock`.
SplitLine split(const std::string& line, bool& inBlock) {
  SplitLine out;
  for (std::size_t k = 0; k < line.size(); ++k) {
    if (inBlock) {
      if (line.compare(k, 2, "*/") == 0) inBlock = false, ++k;
      out.code += ' ';
    } else if (line.compare(k, 2, "/*") == 0) {
      inBlock = true, ++k;
      out.code += ' ';
    } else if (line.compare(k, 2, "//") == 0) {
      out.lineComment = line.substr(k + 2);
      break;
    } else {
      out.code += line[k];
    }
  }
  return out;
}

// Whether `word` stands in `code` as a whole identifier.
bool hasWord(const std::string& code, const std::string& word) {
  for (std::size_t at = code.find(word); at != std::string::npos; at = code.find(word, at + 1)) {
    const bool startsWord = at == 0 || !isIdentifierChar(code[at - 1]);
    const std::size_t end = at + word.size();
    if (startsWord && (end == code.size() || !isIdentifierChar(code[end]))) return true;
  }
  return false;
}

std::string trimmed(const std::string& s) {
  const std::size_t first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// A finite decimal number, the whole of `text`.
bool readNumber(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out) && std::fabs(out) <= kEquationParameterBound;
}

constexpr const char* kSliderForm = "uniform float NAME; // slider MIN MAX INITIAL";

// The slider a `uniform` line declares, or why it is not one.
std::string readParameter(const SplitLine& line, EquationParameter& parameter) {
  std::istringstream code(line.code);
  std::string uniform, type, name;
  code >> uniform >> type >> name;
  std::string rest;
  std::getline(code, rest);
  if (!name.empty() && name.back() == ';') name.pop_back(), rest = ";" + rest;
  if (uniform != "uniform" || type != "float" || trimmed(rest) != ";")
    return "a parameter is declared alone on its line as `" + std::string(kSliderForm) + "`";
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) ||
      name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") !=
          std::string::npos)
    return "`" + name + "` is not a GLSL name";
  if (name.size() > kMaxEquationParameterName)
    return "`" + name + "`: a parameter's name has at most " + std::to_string(kMaxEquationParameterName) +
           " characters";
  if (name.rfind("u_", 0) == 0 || name.rfind("gl_", 0) == 0)
    return "`" + name + "`: names starting with u_ or gl_ are eggshade's and GL's own";
  std::istringstream comment(line.lineComment);
  std::string slider, min, max, initial, extra;
  comment >> slider >> min >> max >> initial >> extra;
  if (slider != "slider" || initial.empty() || !extra.empty())
    return "`" + name + "` needs a slider comment: `" + kSliderForm + "`";
  parameter.name = name;
  if (!readNumber(min, parameter.min) || !readNumber(max, parameter.max) ||
      !readNumber(initial, parameter.initial))
    return "`" + name + "`: MIN, MAX and INITIAL are finite numbers within ±1e6";
  if (!(parameter.min < parameter.max) || parameter.initial < parameter.min ||
      parameter.initial > parameter.max)
    return "`" + name + "`: the slider needs MIN < MAX and INITIAL between them";
  return {};
}

}  // namespace

EquationCheck checkEquation(const std::string& source) {
  EquationCheck check;
  if (source.size() > kMaxEquationBytes) {
    check.problems.push_back({0, "the equation has " + std::to_string(source.size()) + " bytes, at most " +
                                     std::to_string(kMaxEquationBytes)});
    return check;
  }
  if (source.find('\0') != std::string::npos) {
    check.problems.push_back({0, "the equation holds a NUL byte"});
    return check;
  }
  std::istringstream lines(source);
  std::string text;
  bool inBlock = false;
  for (int number = 1; std::getline(lines, text); ++number) {
    const SplitLine line = split(text, inBlock);
    const std::string code = trimmed(line.code);
    if (!code.empty() && code[0] == '#') {
      std::string directive = trimmed(code.substr(1));
      directive = directive.substr(0, directive.find_first_of(" \t("));
      if (directive == "version" || directive == "extension" || directive == "line" || directive == "include")
        check.problems.push_back({number, "#" + directive +
                                              " is not allowed here: the equation is compiled inside "
                                              "lighting.glsl, which declares everything it can use"});
      continue;
    }
    if (!hasWord(code, "uniform")) continue;
    EquationParameter parameter;
    parameter.line = number;
    std::string problem = readParameter(line, parameter);
    for (const EquationParameter& earlier : check.parameters)
      if (problem.empty() && earlier.name == parameter.name)
        problem = "`" + parameter.name + "` is declared twice (line " + std::to_string(earlier.line) + ")";
    if (problem.empty() && check.parameters.size() == kMaxEquationParameters)
      problem = "at most " + std::to_string(kMaxEquationParameters) + " parameters";
    if (problem.empty())
      check.parameters.push_back(parameter);
    else
      check.problems.push_back({number, problem});
  }
  return check;
}

double parameterValue(const UserEquation& equation, const EquationParameter& parameter) {
  const auto found = equation.values.find(parameter.name);
  return found == equation.values.end() ? parameter.initial : found->second;
}

UserEquation withSource(const UserEquation& equation, const std::string& source) {
  UserEquation out;
  out.source = source;
  for (const EquationParameter& p : checkEquation(source).parameters) {
    const auto kept = equation.values.find(p.name);
    if (kept != equation.values.end() && kept->second >= p.min && kept->second <= p.max)
      out.values[p.name] = kept->second;
  }
  return out;
}

std::string describe(const EquationProblem& problem) {
  return problem.line > 0 ? "line " + std::to_string(problem.line) + ": " + problem.message : problem.message;
}

std::string describeIn(const std::string& file, const EquationProblem& problem) {
  return terminalSafe(file, kQuotedPathBytes) + (problem.line > 0 ? ":" + std::to_string(problem.line) : "") +
         ": " + terminalSafe(problem.message, 200);
}

UserEquation equationFromFile(const std::string& path, const UserEquation& equation) {
  std::string text;
  try {
    text = readRegularFile(
        path, kMaxEquationBytes,
        "is larger than " + std::to_string(kMaxEquationBytes) + " bytes, an equation's limit");
  } catch (const FileInputError& e) {
    throw std::runtime_error(terminalSafe(path, kQuotedPathBytes) + ": " + e.what());
  }
  const EquationCheck check = checkEquation(text);
  if (!check.problems.empty()) throw std::runtime_error(describeIn(path, check.problems.front()));
  return withSource(equation, text);
}

}  // namespace eggshade
