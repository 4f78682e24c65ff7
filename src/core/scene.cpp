// Defaults of the scene and the names of its enumerations.
#include "core/scene.hpp"

namespace eggshade {

bool operator==(const Material& a, const Material& b) {
  return a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular &&
         a.emission == b.emission && a.shininess == b.shininess;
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
  return shading == o.shading && specularModel == o.specularModel && srgb == o.srgb &&
         subdivisions == o.subdivisions && material == o.material && globalAmbient == o.globalAmbient &&
         lights == o.lights && camera == o.camera && background == o.background;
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

namespace {
const ShadingName& nameOf(Shading s) {
  for (const ShadingName& n : kShadingNames)
    if (n.shading == s) return n;
  return kShadingNames[0];  // unreachable: every enumerator has a row
}
}  // namespace

const char* toString(Shading s) { return nameOf(s).key; }
const char* displayName(Shading s) { return nameOf(s).name; }

const char* toString(SpecularModel m) {
  for (const SpecularModelName& n : kSpecularModelNames)
    if (n.model == m) return n.key;
  return kSpecularModelNames[0].key;
}

bool parseShading(const std::string& key, Shading& out) {
  for (const ShadingName& n : kShadingNames)
    if (key == n.key) return out = n.shading, true;
  return false;
}

bool parseSpecularModel(const std::string& key, SpecularModel& out) {
  for (const SpecularModelName& n : kSpecularModelNames)
    if (key == n.key) return out = n.model, true;
  return false;
}

}  // namespace eggshade
