// glLightModel, glMaterial and glLight calls for LightingInputs (compatibility context only).
#include "fixed_function_lighting.hpp"

#include <GL/gl.h>

namespace eggshade::testing {
namespace {

void colour4(GLenum face, GLenum parameter, const Colour& c, bool material) {
  const GLfloat v[4] = {float(c.x), float(c.y), float(c.z), 1.0f};
  material ? glMaterialfv(face, parameter, v) : glLightfv(face, parameter, v);
}

}  // namespace

void setFixedFunctionLighting(const LightingInputs& inputs) {
  glEnable(GL_LIGHTING);
  glShadeModel(GL_SMOOTH);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  const Colour& ambient = inputs.globalAmbient;
  const GLfloat globalAmbient[4] = {float(ambient.x), float(ambient.y), float(ambient.z), 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, globalAmbient);
  const Material& m = inputs.material;
  colour4(GL_FRONT_AND_BACK, GL_AMBIENT, m.ambient, true);
  colour4(GL_FRONT_AND_BACK, GL_DIFFUSE, m.diffuse, true);
  colour4(GL_FRONT_AND_BACK, GL_SPECULAR, m.specular, true);
  colour4(GL_FRONT_AND_BACK, GL_EMISSION, m.emission, true);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, float(m.shininess));
  for (int i = 0; i < kMaxLights; ++i) glDisable(GL_LIGHT0 + i);
  int slot = 0;
  for (const LitLight& lit : inputs.lights) {
    const Light& light = lit.light;
    const GLenum id = GL_LIGHT0 + slot++;
    glEnable(id);
    colour4(id, GL_AMBIENT, light.ambient, false);
    colour4(id, GL_DIFFUSE, light.diffuse, false);
    colour4(id, GL_SPECULAR, light.specular, false);
    const glm::dvec3& p = lit.position;
    const GLfloat position[4] = {float(p.x), float(p.y), float(p.z), 1.0f};  // w = 1: a point light
    glLightfv(id, GL_POSITION, position);
    glLightf(id, GL_CONSTANT_ATTENUATION, float(light.attenuation.constant));
    glLightf(id, GL_LINEAR_ATTENUATION, float(light.attenuation.linear));
    glLightf(id, GL_QUADRATIC_ATTENUATION, float(light.attenuation.quadratic));
    glLightf(id, GL_SPOT_CUTOFF, 180.0f);  // no spotlights
  }
}

}  // namespace eggshade::testing
