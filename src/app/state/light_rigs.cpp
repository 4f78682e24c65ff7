// The rigs' lights. The white ones are not attenuated (constant 1, linear and quadratic 0): the
// classic material table was made for lights without fall-off, and under the report's
// attenuation (0.625 at the egg's centre) every material looks a third darker than its values.
#include "app/state/light_rigs.hpp"

namespace eggshade {
namespace {

Light white(double diffuse, double specular, double ambient, double azimuth, double elevation) {
  Light l;
  l.ambient = Colour(ambient);
  l.diffuse = Colour(diffuse);
  l.specular = Colour(specular);
  l.azimuth = azimuth;
  l.elevation = elevation;
  l.attenuation = Attenuation{1, 0, 0};
  return l;
}

}  // namespace

const std::vector<LightRig>& lightRigs() {
  // Key from the upper left in front, as a photographer's; the fill from the other side, lower
  // and dimmer, with little highlight of its own; the rim from behind and above, for the outline.
  static const std::vector<LightRig> rigs = {
      {"red and blue (the report)",
       "The lab's two lights: red at the left, blue at the right (the default scene).",
       {defaultLight(0), defaultLight(1)}},
      {"white key and fill",
       "A white key light at the upper left and a dimmer fill at the right, without fall-off: a material's "
       "own colours.",
       {white(1.0, 1.0, 0.05, -40, 35), white(0.4, 0.15, 0, 55, 10)}},
      {"three-point",
       "Key (upper left), fill (right, dim) and a rim light from behind at the right that outlines the egg; "
       "without fall-off.",
       {white(1.0, 1.0, 0.05, -40, 35), white(0.35, 0.1, 0, 60, 5), white(0.8, 0.8, 0, 140, 30)}},
      {"one white light",
       "A single white light at the upper left without fall-off, as GL_LIGHT0 of a classic "
       "OpenGL program.",
       {white(1.0, 1.0, 0.1, -30, 30)}},
  };
  return rigs;
}

const LightRig* matchingRig(const std::vector<Light>& lights) {
  for (const LightRig& rig : lightRigs())
    if (rig.lights == lights) return &rig;
  return nullptr;
}

}  // namespace eggshade
