// Defaults of the scene and the names of its enumerations.
#include "core/scene.hpp"

namespace eggshade {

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
