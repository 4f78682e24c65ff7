// The user's lighting equation (docs/equation.md): the parameters its GLSL text declares for
// sliders, and the checks it passes before any GL compiler sees it. Pure C++: the renderer
// compiles it (gl/renderer.hpp), the scene file and the panel edit it (core/scene.hpp's
// UserEquation).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace eggshade {

// Bounds on what a user's equation may be (docs/robustness.md): the shipped one is about 1.4 KiB.
inline constexpr std::size_t kMaxEquationBytes = 16 * 1024;
inline constexpr std::size_t kMaxEquationParameters = 16;
inline constexpr std::size_t kMaxEquationParameterName = 32;
inline constexpr double kEquationParameterBound = 1e6;  // |min|, |max|: finite in the shaders' floats

// A parameter the equation declares, one line each:
//   uniform float roughness; // slider 0 1 0.5
// (minimum, maximum, initial value). The panel gives it a slider; the scene stores its value.
struct EquationParameter {
  std::string name;
  double min = 0, max = 1, initial = 0;
  int line = 0;  // 1-based, in the equation's text
};

// A mistake in the equation: at a line of its text (1-based), or of the text as a whole (0).
struct EquationProblem {
  int line = 0;
  std::string message;
  bool operator==(const EquationProblem&) const = default;
};

struct EquationCheck {
  std::vector<EquationParameter> parameters;
  std::vector<EquationProblem> problems;  // empty: the text may go to the compiler
};

// What `source` declares and what is wrong with it before compiling: more than kMaxEquationBytes,
// a NUL byte, a #version, #extension, #line or #include line (the equation is part of the
// shipped lighting.glsl, which already declares everything it can use), a uniform that is not a
// slider's declaration as above or whose numbers are not min < max, min <= initial <= max within
// ±kEquationParameterBound, a name of ours (u_…, gl_…) or one declared twice, more than
// kMaxEquationParameters.
EquationCheck checkEquation(const std::string& source);

// The value `equation` gives `parameter`: its stored one, else the declared initial value.
double parameterValue(const UserEquation& equation, const EquationParameter& parameter);

// `equation` with its stored values kept for the parameters `source` still declares (those
// still in range), the others dropped: what compiling a changed text keeps of its sliders.
UserEquation withSource(const UserEquation& equation, const std::string& source);

// "line 7: …" or the message alone for line 0.
std::string describe(const EquationProblem& problem);
// "FILE:7: …" (or "FILE: …" for line 0): the compiler's form, for a command line's one error line.
std::string describeIn(const std::string& file, const EquationProblem& problem);

// `equation` with the source read from the file at `path` (--equation FILE.glsl): its values kept
// as withSource() keeps them. Throws std::runtime_error naming the file (and the line) when it
// cannot be read, is larger than kMaxEquationBytes, or fails checkEquation.
UserEquation equationFromFile(const std::string& path, const UserEquation& equation);

}  // namespace eggshade
