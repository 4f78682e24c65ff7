// Locations by name once, values by location every frame, both from the tables below.
#include "gl/lighting_uniforms.hpp"

#include <cassert>
#include <glm/gtc/type_ptr.hpp>
#include <iterator>
#include <string>

namespace eggshade {
namespace {

// The uniforms set once per draw: lighting.glsl's name, and the input it carries.
struct SceneUniform {
  const char* name;
  void (*set)(GLint location, const LightingInputs& in, const glm::dvec3& eye);
};
const SceneUniform kSceneUniforms[] = {
    {"u_eye", [](GLint at, const LightingInputs&, const glm::dvec3& eye) { setUniform(at, glm::vec3(eye)); }},
    {"u_material.ambient", [](GLint at, const LightingInputs& in,
                              const glm::dvec3&) { setUniform(at, glm::vec3(in.material.ambient)); }},
    {"u_material.diffuse", [](GLint at, const LightingInputs& in,
                              const glm::dvec3&) { setUniform(at, glm::vec3(in.material.diffuse)); }},
    {"u_material.specular", [](GLint at, const LightingInputs& in,
                               const glm::dvec3&) { setUniform(at, glm::vec3(in.material.specular)); }},
    {"u_material.emission", [](GLint at, const LightingInputs& in,
                               const glm::dvec3&) { setUniform(at, glm::vec3(in.material.emission)); }},
    {"u_material.shininess", [](GLint at, const LightingInputs& in,
                                const glm::dvec3&) { setUniform(at, float(in.material.shininess)); }},
    {"u_globalAmbient", [](GLint at, const LightingInputs& in,
                           const glm::dvec3&) { setUniform(at, glm::vec3(in.globalAmbient)); }},
};

// The members of each u_lights[i]: lighting.glsl's name, and the light's value for it.
struct LightUniform {
  const char* member;
  glm::vec3 (*value)(const LitLight& lit);
};
const LightUniform kLightUniforms[] = {
    {"position", [](const LitLight& lit) { return glm::vec3(lit.position); }},
    {"ambient", [](const LitLight& lit) { return glm::vec3(lit.light.ambient); }},
    {"diffuse", [](const LitLight& lit) { return glm::vec3(lit.light.diffuse); }},
    {"specular", [](const LitLight& lit) { return glm::vec3(lit.light.specular); }},
    {"attenuation",
     [](const LitLight& lit) {
       const Attenuation& a = lit.light.attenuation;
       return glm::vec3(a.constant, a.linear, a.quadratic);
     }},
};
constexpr std::size_t kPerLight = std::size(kLightUniforms);

}  // namespace

void setUniform(GLint location, int value) { glUniform1i(location, value); }
void setUniform(GLint location, float value) { glUniform1f(location, value); }
void setUniform(GLint location, const glm::vec3& value) { glUniform3fv(location, 1, glm::value_ptr(value)); }
void setUniform(GLint location, const glm::mat4& value) {
  glUniformMatrix4fv(location, 1, GL_FALSE, glm::value_ptr(value));
}

LightingUniforms::LightingUniforms(Program& program) {
  for (const SceneUniform& u : kSceneUniforms) scene_.push_back(program.location(u.name));
  for (int i = 0; i < kMaxLights; ++i)
    for (const LightUniform& u : kLightUniforms)
      lights_.push_back(program.location(("u_lights[" + std::to_string(i) + "]." + u.member).c_str()));
}

void LightingUniforms::set(const LightingInputs& in, const glm::dvec3& eye) const {
  assert(in.lights.size() <= static_cast<std::size_t>(kMaxLights));
  for (std::size_t k = 0; k < scene_.size(); ++k) kSceneUniforms[k].set(scene_[k], in, eye);
  for (std::size_t i = 0; i < in.lights.size(); ++i)
    for (std::size_t k = 0; k < kPerLight; ++k)
      setUniform(lights_[i * kPerLight + k], kLightUniforms[k].value(in.lights[i]));
}

}  // namespace eggshade
