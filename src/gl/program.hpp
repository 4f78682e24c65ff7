// A linked GLSL program built from a vertex and a fragment file of a ShaderLibrary, and the
// locations of its uniforms, each resolved once by the typed uniform sets of its users. Free of GL
// headers: a location is a GLint (int), a program's name a GLuint (unsigned); gl/program.cpp checks.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "gl/objects.hpp"
#include "gl/shader_library.hpp"

namespace eggshade {

// A stage that did not compile: the message as before, and the compiler's own log, which a
// caller maps back to lines (the user's equation, docs/equation.md).
struct GlslCompileError : std::runtime_error {
  GlslCompileError(const std::string& message, std::string compilerLog)
      : std::runtime_error(message), log(std::move(compilerLog)) {}
  std::string log;
};

class Program {
 public:
  // Compiles and links; throws std::runtime_error with the file names and the compiler's log.
  // `defines` (#define lines) are put after #version in both stages.
  Program(const ShaderLibrary& library, const std::string& vertexFile, const std::string& fragmentFile,
          const std::string& label, const std::string& defines = {});
  Program(Program&&) = default;
  Program& operator=(Program&&) = default;

  void use() const;  // glUseProgram
  unsigned name() const { return name_.get(); }
  const std::string& label() const { return label_; }

  // The location of `uniform`, which the caller will set: −1 when the program has no active
  // uniform of that name (declared but unused, which GL then ignores when set). Call it once
  // per uniform, when the program is made: the typed uniform sets (gl/uniforms.hpp) do.
  int location(const char* uniform);
  // After every location was asked for: an active uniform nobody asked for would stay at its
  // default, silently; in a debug context (the tests, EGGSHADE_GL_DEBUG) that throws
  // std::runtime_error naming it.
  void checkEveryUniformIsSet() const;

 private:
  ProgramName name_;
  std::string label_;
  std::vector<std::string> activeUniforms_;  // as glGetActiveUniform names them
  std::vector<bool> claimed_;
};

// Compiles `file` of `library` alone as a vertex or fragment stage and discards it: the
// compiler's error (as Program throws it) when it fails, empty when it compiles. For checking that
// every shipped stage compiles for a context, whichever programs it has drawn with.
std::string stageCompileError(const ShaderLibrary& library, const std::string& file, bool vertex,
                              const std::string& defines = {});

}  // namespace eggshade
