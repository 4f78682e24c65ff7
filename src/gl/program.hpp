// A linked GLSL program built from a vertex and a fragment file of a ShaderLibrary.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <unordered_map>

#include "gl/objects.hpp"
#include "gl/shader_library.hpp"

namespace eggshade {

class Program {
 public:
  // Compiles and links; throws std::runtime_error with the file names and the compiler's log.
  // `defines` (#define lines) are put after #version in both stages.
  Program(const ShaderLibrary& library, const std::string& vertexFile, const std::string& fragmentFile,
          const std::string& label, const std::string& defines = {});
  Program(Program&&) = default;
  Program& operator=(Program&&) = default;

  void use() const { glUseProgram(name_.get()); }
  GLuint name() const { return name_.get(); }
  // Uniform setters for the program in use; an unknown (or optimised away) name is ignored.
  void set(const char* uniform, int value) const;
  void set(const char* uniform, float value) const;
  void set(const char* uniform, const glm::vec3& value) const;
  void set(const char* uniform, const glm::mat3& value) const;
  void set(const char* uniform, const glm::mat4& value) const;

 private:
  GLint location(const char* uniform) const;
  ProgramName name_;
  mutable std::unordered_map<std::string, GLint> locations_;
};

}  // namespace eggshade
