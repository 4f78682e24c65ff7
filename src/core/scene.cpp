// Defaults of the scene and the names of its enumerations.
#include "core/scene.hpp"

namespace eggshade {

bool operator==(const Material& a, const Material& b) {
  return a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular &&
         a.emission == b.emission && a.shininess == b.shininess;
}
double Attenuation::factor(double distance) const {
  const double d = distance > limits::kMinLightingDistance ? distance : limits::kMinLightingDistance;
  return 1.0 / (constant + linear * d + quadratic * d * d);
}

bool operator==(const Attenuation& a, const Attenuation& b) {
  return a.constant == b.constant && a.linear == b.linear && a.quadratic == b.quadratic;
}
bool operator==(const Light& a, const Light& b) {
  return a.enabled == b.enabled && a.ambient == b.ambient && a.diffuse == b.diffuse &&
         a.specular == b.specular && a.azimuth == b.azimuth && a.elevation == b.elevation &&
         a.distance == b.distance && a.attenuation == b.attenuation;
}
bool operator==(const Camera& a, const Camera& b) {
  return a.azimuth == b.azimuth && a.elevation == b.elevation && a.distance == b.distance && a.fov == b.fov;
}

bool Scene::operator==(const Scene& o) const {
  return shading == o.shading && specular == o.specular && srgb == o.srgb && subdivisions == o.subdivisions &&
         material == o.material && ambient == o.ambient && lights == o.lights && camera == o.camera &&
         background == o.background;
}

Light defaultLight(int index) {
  Light light;
  const bool red = index % 2 == 0;
  light.diffuse = red ? Colour{1, 0, 0} : Colour{0, 0, 1};
  light.azimuth = red ? -45 : 45;
  return light;
}

Scene defaultScene() {
  Scene scene;
  scene.lights = {defaultLight(0), defaultLight(1)};
  return scene;
}

const char* toString(Shading s) {
  switch (s) {
    case Shading::Gouraud: return "gouraud";
    case Shading::Phong: return "phong";
    case Shading::Flat: return "flat";
  }
  return "?";
}

const char* toString(SpecularModel s) { return s == SpecularModel::Blinn ? "blinn" : "phong"; }

bool parseShading(const std::string& name, Shading& out) {
  for (Shading s : {Shading::Gouraud, Shading::Phong, Shading::Flat})
    if (name == toString(s)) return out = s, true;
  return false;
}

bool parseSpecularModel(const std::string& name, SpecularModel& out) {
  for (SpecularModel s : {SpecularModel::Blinn, SpecularModel::Phong})
    if (name == toString(s)) return out = s, true;
  return false;
}

}  // namespace eggshade
