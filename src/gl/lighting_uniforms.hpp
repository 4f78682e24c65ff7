// The uniforms of shaders/lighting.glsl, located once per program and set from LightingInputs:
// the GPU side of the equation reads exactly what the C++ side (core/lighting) reads.
#pragma once

#include <array>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "core/lighting.hpp"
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
  struct LightLocations {
    GLint position, ambient, diffuse, specular, attenuation;
  };
  GLint eye_, materialAmbient_, materialDiffuse_, materialSpecular_, materialEmission_, materialShininess_,
      globalAmbient_;
  std::array<LightLocations, kMaxLights> lights_;
};

}  // namespace eggshade
