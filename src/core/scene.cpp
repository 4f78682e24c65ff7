// Defaults of the scene and the names of its enumerations.
#include "core/scene.hpp"

#include "core/name_table.hpp"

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

const char* toString(Shading s) { return rowOf(kShadingNames, s, &ShadingName::shading).key; }
const char* displayName(Shading s) { return rowOf(kShadingNames, s, &ShadingName::shading).name; }
const char* toString(SpecularModel m) { return rowOf(kSpecularModelNames, m, &SpecularModelName::model).key; }

bool parseShading(const std::string& key, Shading& out) {
  const ShadingName* row = rowWithKey(kShadingNames, key);
  return row && (out = row->shading, true);
}

bool parseSpecularModel(const std::string& key, SpecularModel& out) {
  const SpecularModelName* row = rowWithKey(kSpecularModelNames, key);
  return row && (out = row->model, true);
}

}  // namespace eggshade
