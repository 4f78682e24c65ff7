// Locations by name once, values by location every frame.
#include "gl/lighting_uniforms.hpp"

#include <cassert>
#include <glm/gtc/type_ptr.hpp>
#include <string>

namespace eggshade {

void setUniform(GLint location, int value) { glUniform1i(location, value); }
void setUniform(GLint location, float value) { glUniform1f(location, value); }
void setUniform(GLint location, const glm::vec3& value) { glUniform3fv(location, 1, glm::value_ptr(value)); }
void setUniform(GLint location, const glm::mat4& value) {
  glUniformMatrix4fv(location, 1, GL_FALSE, glm::value_ptr(value));
}

LightingUniforms::LightingUniforms(Program& program)
    : eye_(program.location("u_eye")),
      materialAmbient_(program.location("u_material.ambient")),
      materialDiffuse_(program.location("u_material.diffuse")),
      materialSpecular_(program.location("u_material.specular")),
      materialEmission_(program.location("u_material.emission")),
      materialShininess_(program.location("u_material.shininess")),
      globalAmbient_(program.location("u_globalAmbient")) {
  for (int i = 0; i < kMaxLights; ++i) {
    const std::string prefix = "u_lights[" + std::to_string(i) + "].";
    auto at = [&](const char* member) { return program.location((prefix + member).c_str()); };
    lights_[static_cast<std::size_t>(i)] = {at("position"), at("ambient"), at("diffuse"), at("specular"),
                                            at("attenuation")};
  }
}

void LightingUniforms::set(const LightingInputs& in, const glm::dvec3& eye) const {
  assert(in.lights.size() <= lights_.size());
  setUniform(eye_, glm::vec3(eye));
  const Material& m = in.material;
  setUniform(materialAmbient_, glm::vec3(m.ambient));
  setUniform(materialDiffuse_, glm::vec3(m.diffuse));
  setUniform(materialSpecular_, glm::vec3(m.specular));
  setUniform(materialEmission_, glm::vec3(m.emission));
  setUniform(materialShininess_, float(m.shininess));
  setUniform(globalAmbient_, glm::vec3(in.globalAmbient));
  for (std::size_t i = 0; i < in.lights.size(); ++i) {
    const Light& light = in.lights[i].light;
    const LightLocations& at = lights_[i];
    setUniform(at.position, glm::vec3(in.lights[i].position));
    setUniform(at.ambient, glm::vec3(light.ambient));
    setUniform(at.diffuse, glm::vec3(light.diffuse));
    setUniform(at.specular, glm::vec3(light.specular));
    setUniform(at.attenuation,
               glm::vec3(light.attenuation.constant, light.attenuation.linear, light.attenuation.quadratic));
  }
}

}  // namespace eggshade
