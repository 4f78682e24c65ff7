// The allowed values of every field of a scene and the words that say them (docs/scene-files.md):
// one set of rules for the scene-file reader, the command line and the panel, so a
// value is refused with the same message wherever it was typed.
#pragma once

#include <cmath>
#include <limits>
#include <string>

#include "core/scene.hpp"

namespace eggshade {

// A number's allowed range: [min, max], or (min, max] when `aboveMin`; NaN and infinities are
// never allowed. `allowed` completes "must be …".
struct NumberRule {
  double min, max;
  bool aboveMin;
  const char* allowed;
  bool allows(double x) const { return std::isfinite(x) && (aboveMin ? x > min : x >= min) && x <= max; }
};

namespace rules {
inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// What keeps every accepted scene finite in the renderer's 32-bit floats (docs/robustness.md):
// with colours at most 1e6, the attenuation at most 1 / (1e-12 · 1e-3²) = 1e18 (d is at
// least kMinLightingDistance, src/core/scene.hpp), and each term at most 1e18 · 1e6 · 1e6 = 1e30,
// the sum of 8 lights stays far below FLT_MAX (3.4e38); a light at most 1e6 away keeps d² finite.
inline constexpr double kColourMax = 1e6;
inline constexpr double kAttenuationLargestMin = 1e-12;  // the largest of the three at least this

inline constexpr NumberRule kColourComponent{
    0, kColourMax, false,
    "a finite number >= 0 and at most 1e6 (more overflows the renderer's 32-bit floats)"};
inline constexpr NumberRule kShininess{0, 128, false, "a number 0-128"};
inline constexpr NumberRule kAngle{-kUnbounded, kUnbounded, false, "a finite angle in degrees"};
inline constexpr NumberRule kLightElevation{-90, 90, false, "a number of degrees -90 to 90"};
inline constexpr NumberRule kCameraElevation{-89, 89, false, "a number of degrees -89 to 89"};
inline constexpr NumberRule kLightDistance{
    0, 1e6, true, "a finite number > 0 and at most 1e6 (farther overflows the renderer's 32-bit floats)"};
inline constexpr NumberRule kCameraDistance{1, 200, false, "a number 1-200"};
inline constexpr NumberRule kFov{10, 120, false, "a number of degrees 10-120"};
inline constexpr NumberRule kAttenuationCoefficient{
    0, 1e6, false, "a finite number >= 0 and at most 1e6 (the three not all zero)"};

inline constexpr const char* kColourAllowed = "three finite numbers >= 0 and at most 1e6, as [r, g, b]";
inline constexpr const char* kSubdivisionsAllowed = "an even integer 4-2048";
inline constexpr const char* kLightsAllowed = "an array of 0 to 8 lights";
inline constexpr const char* kAttenuationNotAllZero =
    "constant, linear and quadratic must not all be zero, nor all below 1e-12 (the light would be "
    "infinitely bright, or overflow the renderer's 32-bit floats)";
}  // namespace rules

// "one of \"gouraud\", \"phong\", \"flat\"" and "one of \"blinn\", \"phong\"", from the name tables.
std::string shadingsAllowed();
std::string specularModelsAllowed();

// The coefficients are each allowed and not all zero, nor all below kAttenuationLargestMin (an
// unattenuated light of infinite power, or one whose attenuation overflows float).
bool isValidAttenuation(const Attenuation& attenuation);

// "must be ALLOWED (got GOT)": the detail of every range error, after "FILE: FIELD: ".
std::string mustBe(const std::string& allowed, const std::string& got);

// A number as the scene file writes it: the shortest text that reads back as the same double,
// with ".0" on whole numbers (20.0), as JSON writers do.
std::string formatNumber(double x);
// The same for messages, without the ".0" (got 300; kept 20).
std::string formatValue(double x);

}  // namespace eggshade
