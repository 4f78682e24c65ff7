// The one plain-data scene: material, lights, camera and options. Edited by the panel, stored in
// scene files, read by the renderer as const&. Holds no GL handles.
#pragma once

#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace eggshade {

enum class Shading { Gouraud, Phong, Flat };
enum class SpecularModel { Blinn, Phong };  // half-vector N·H, or reflection R·V

using Colour = glm::dvec3;  // linear RGB, each 0 to 1e6 (above 1 allowed; limits::kColourMax)

struct Material {
  Colour ambient{1, 1, 1};
  Colour diffuse{1, 1, 1};
  Colour specular{1, 1, 1};
  Colour emission{0, 0, 0};
  double shininess = 20;
};

struct Attenuation {
  double constant = 1.0;
  double linear = 0.05;
  double quadratic = 0.001;
  // 1 / (constant + linear·d + quadratic·d²), with d at least limits::kMinLightingDistance: a
  // light touching the surface (d → 0) with no constant term would be infinitely bright, and
  // the renderer's floats overflow long before (README, "Robustness rules").
  double factor(double distance) const;
};

struct Light {
  bool enabled = true;
  Colour ambient{0.1, 0.1, 0.1};
  Colour diffuse{1, 1, 1};
  Colour specular{1, 1, 1};
  double azimuth = 0;     // degrees, see CONTRACT 4 for the convention
  double elevation = 30;  // degrees, −90…90
  double distance = 10;   // from the origin, > 0
  Attenuation attenuation;
};

struct Camera {
  double azimuth = 0;     // degrees
  double elevation = 15;  // degrees, −89…89
  double distance = 25;   // 1…200
  double fov = 45;        // vertical, degrees, 10…120
};

struct Scene {
  Shading shading = Shading::Phong;
  SpecularModel specular = SpecularModel::Blinn;
  bool srgb = false;
  int subdivisions = 64;
  Material material;
  Colour ambient{0.2, 0.2, 0.2};  // global (scene) ambient
  std::vector<Light> lights;      // 0…kMaxLights
  Camera camera;
  Colour background{0.08, 0.08, 0.1};

  bool operator==(const Scene&) const;
  bool operator!=(const Scene& other) const { return !(*this == other); }
};

// Exact comparisons (a saved scene loads back equal). Declared here, once, for every user: a
// private copy per file would make std::vector<Light>'s comparison differ between files (an ODR
// violation that AddressSanitizer caught as endless recursion).
bool operator==(const Material&, const Material&);
bool operator==(const Attenuation&, const Attenuation&);
bool operator==(const Light&, const Light&);
bool operator==(const Camera&, const Camera&);

inline constexpr int kMaxLights = 8;

// Ranges of CONTRACT 3, shared by the scene validator, the CLI and the panel.
namespace limits {
inline constexpr double kShininessMin = 0, kShininessMax = 128;
inline constexpr double kCameraElevationMax = 89;
inline constexpr double kLightElevationMax = 90;
inline constexpr double kCameraDistanceMin = 1, kCameraDistanceMax = 200;
inline constexpr double kFovMin = 10, kFovMax = 120;
// What keeps every accepted scene finite in the renderer's 32-bit floats (README, "Robustness
// rules"): with colours at most 1e6, the attenuation at most 1 / (1e-12 · 1e-3²) = 1e18, and
// each term at most 1e18 · 1e6 · 1e6 = 1e30, the sum of 8 lights stays far below FLT_MAX
// (3.4e38); a light at most 1e6 away keeps d² finite too.
inline constexpr double kColourMax = 1e6;
inline constexpr double kLightDistanceMax = 1e6;
inline constexpr double kAttenuationMax = 1e6;           // each coefficient
inline constexpr double kAttenuationLargestMin = 1e-12;  // the largest of the three at least this
inline constexpr double kMinLightingDistance = 1e-3;     // d in the attenuation (shaders/lighting.glsl too)
}  // namespace limits

// Default light i: the report's red light (even i) or blue light (odd i).
Light defaultLight(int index);
// The built-in default scene (CONTRACT 3).
Scene defaultScene();

const char* toString(Shading);
const char* toString(SpecularModel);
// Parse the names used in scene files and on the command line; false when unknown.
bool parseShading(const std::string&, Shading&);
bool parseSpecularModel(const std::string&, SpecularModel&);

}  // namespace eggshade
