// The uniforms of shaders/lighting.glsl, located once per program and set from LightingInputs:
// the GPU side of the equation reads exactly what the C++ side (core/lighting) reads. Which
// uniform carries which input is one table in lighting_uniforms.cpp.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "core/lighting.hpp"
#include "gl/gl.hpp"
#include "gl/program.hpp"

namespace eggshade {

// glUniform* for the program in use; a location of −1 (a uniform the program does not use) is
// ignored by GL itself.
void setUniform(GLint location, int value);
void setUniform(GLint location, float value);
void setUniform(GLint location, const glm::vec3& value);
void setUniform(GLint location, const glm::mat4& value);

class LightingUniforms {
 public:
  explicit LightingUniforms(Program& program);
  // For the program in use. `eye`: the camera's position, world space.
  void set(const LightingInputs& inputs, const glm::dvec3& eye) const;

 private:
  std::vector<GLint> scene_;   // one per row of the scene table
  std::vector<GLint> lights_;  // kMaxLights × the rows of the light table
};

}  // namespace eggshade
