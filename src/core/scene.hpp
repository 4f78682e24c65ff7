// The one plain-data scene: material, lights, camera and options. Edited by the panel, stored in
// scene files, read by the renderer as const&. Holds no GL handles.
#pragma once

#include <glm/vec3.hpp>
#include <map>
#include <string>
#include <vector>

namespace eggshade {

// Analytic: Phong with the egg's own normal at each fragment's point (eggNormalAt) instead of
// the interpolated vertex normal.
enum class Shading { Gouraud, Phong, Flat, Analytic };
enum class SpecularModel { Blinn, Phong };  // half-vector N·H, or reflection R·V

using Colour = glm::dvec3;  // linear RGB, each 0 to 1e6 (above 1 allowed; rules::kColourComponent)

// The least distance d the attenuation uses (shaders/lighting.glsl gets it as
// MIN_LIGHTING_DISTANCE): a light touching the surface (d → 0) with no constant term would be
// infinitely bright, and the renderer's floats overflow long before (docs/robustness.md).
inline constexpr double kMinLightingDistance = 1e-3;

struct Material {
  Colour ambient{1, 1, 1};
  Colour diffuse{1, 1, 1};
  Colour specular{1, 1, 1};
  Colour emission{0, 0, 0};
  double shininess = 20;
  bool operator==(const Material&) const = default;
};

struct Attenuation {
  double constant = 1.0;
  double linear = 0.05;
  double quadratic = 0.001;
  // 1 / (constant + linear·d + quadratic·d²), with d at least kMinLightingDistance.
  double factor(double distance) const {
    const double d = distance > kMinLightingDistance ? distance : kMinLightingDistance;
    return 1.0 / (constant + linear * d + quadratic * d * d);
  }
  bool operator==(const Attenuation&) const = default;
};

// A point light. Its position is given on a sphere about the origin (docs/conventions.md:
// azimuth 0, elevation 0 is on +z) and is fixed in world space.
struct Light {
  bool enabled = true;
  Colour ambient{0.1, 0.1, 0.1};
  Colour diffuse{1, 1, 1};
  Colour specular{1, 1, 1};
  double azimuth = 0;     // degrees
  double elevation = 30;  // degrees
  double distance = 10;   // from the origin
  Attenuation attenuation;
  bool operator==(const Light&) const = default;
};

struct Camera {
  double azimuth = 0;     // degrees
  double elevation = 15;  // degrees
  double distance = 25;   // from the origin
  double fov = 45;        // vertical, degrees
  bool operator==(const Camera&) const = default;
};

// The user's own lighting equation (docs/equation.md; core/equation.hpp checks it): the GLSL of
// the lightTerms() function and the uniforms it declares as sliders. An empty source is none:
// the shipped equation (shaders/equation.glsl) draws.
struct UserEquation {
  std::string source;
  std::map<std::string, double> values;  // a declared parameter's value, by its name
  bool empty() const { return source.empty(); }
  bool operator==(const UserEquation&) const = default;
};

// The ranges of every value are in core/scene_rules.hpp.
struct Scene {
  Shading shading = Shading::Phong;
  SpecularModel specularModel = SpecularModel::Blinn;  // the file's "specular"
  bool srgb = false;
  // Coarse enough that Gouraud's lost highlights show at first sight (docs/scene-files.md).
  int subdivisions = 20;
  Material material;
  Colour globalAmbient{0.2, 0.2, 0.2};  // the file's "ambient": lights every point, with no light
  std::vector<Light> lights;            // 0…kMaxLights
  Camera camera;
  Colour background{0.08, 0.08, 0.1};
  UserEquation equation;  // the file's "equation"; none by default
  // Exact, field by field (a saved scene loads back equal); defaulted, so a new field is compared
  // without being listed again, here and in the members' own comparisons.
  bool operator==(const Scene&) const = default;
};

// The most lights a scene may have: the scene files, the panel and the shaders' light array
// (src/gl/lighting_variant.cpp puts it into the GLSL) all take it from here.
inline constexpr int kMaxLights = 8;

// Default light i: the report's red light (even i) or blue light (odd i).
Light defaultLight(int index);
// The built-in default scene (docs/scene-files.md).
Scene defaultScene();

// The names of the shadings and specular models: `key` in scene files, on the command line and
// in probe JSON; `name` for labels over the egg; `label` for the panel's choices.
struct ShadingName {
  Shading shading;
  const char* key;
  const char* name;
  const char* label;
};
inline constexpr ShadingName kShadingNames[] = {
    {Shading::Gouraud, "gouraud", "Gouraud", "Gouraud (per vertex)"},
    {Shading::Phong, "phong", "Phong", "Phong (per fragment)"},
    {Shading::Flat, "flat", "Flat", "Flat (per face)"},
    {Shading::Analytic, "analytic", "Analytic", "Analytic (exact normal)"},
};
struct SpecularModelName {
  SpecularModel model;
  const char* key;
  const char* label;
};
inline constexpr SpecularModelName kSpecularModelNames[] = {
    {SpecularModel::Blinn, "blinn", "Blinn (half vector N.H)"},
    {SpecularModel::Phong, "phong", "Phong (reflection R.V)"},
};

const char* toString(Shading);        // the key: "gouraud"
const char* displayName(Shading);     // "Gouraud"
const char* toString(SpecularModel);  // the key: "blinn"
// Parse the keys; false when unknown.
bool parseShading(const std::string&, Shading&);
bool parseSpecularModel(const std::string&, SpecularModel&);

}  // namespace eggshade
