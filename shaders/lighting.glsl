// The lighting equation (docs/conventions.md), written once for the Gouraud, Phong, Flat and
// Analytic programs; each light's terms are equation.glsl's (what a user's equation replaces). Its twin in C++ is src/core/lighting.cpp; both read the same inputs
// (LightingInputs), and tests/gl/test_glsl_lighting.cpp keeps them in step.

// The light count, the specular model, the terms drawn and the sRGB encoding are compile-time
// constants (#defines that src/gl/lighting_variant.cpp puts after #version), and so are the size
// of the light array, the scene's limit, and MIN_LIGHTING_DISTANCE, the least d the attenuation
// uses (kMinLightingDistance in src/core/scene.hpp): the renderer builds one program per
// combination in use.
// With them the light loop has a constant bound and constant array indices, and no term is
// decided per fragment, which is what a software rasteriser pays for most.
// (One line: GLSL before 4.20 has no line continuation.)
#if !defined(MAX_LIGHTS) || !defined(LIGHT_COUNT) || !defined(SPECULAR_MODEL) || !defined(TERM_MASK) || !defined(SRGB_OUTPUT) || !defined(MIN_LIGHTING_DISTANCE)
#error lighting.glsl needs the LightingVariant defines of src/gl/lighting_variant.hpp
#endif

// v / |v|, or 0 for a zero vector (a light at the point, the eye at the point, L = -V), where
// normalize() is undefined; the C++ twin's directionOf() does the same.
vec3 directionOf(vec3 v) {
    float len = length(v);
    return len > 0.0 ? v / len : vec3(0.0);
}

struct Light {
    vec3 position;     // world space
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    vec3 attenuation;  // constant, linear, quadratic
};

struct Material {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    vec3 emission;
    float shininess;
};

uniform Light u_lights[MAX_LIGHTS];  // the lights drawn, packed: LIGHT_COUNT of them
uniform Material u_material;
uniform vec3 u_globalAmbient;
uniform vec3 u_eye;  // the camera, world space: what the programs pass as `eye`
// SPECULAR_MODEL 0: Blinn (N·H), 1: Phong (R·V). TERM_MASK: 1 ambient (with emission and the
// global ambient), 2 diffuse, 4 specular. SRGB_OUTPUT 1: encodeOutput applies sRGB's curve.

// What one light adds at a point, before its attenuation (equation.glsl writes it).
struct LightTerms {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};

#include "equation.glsl"

// The colour at world-space point P with unit normal N seen from `eye`, before clamping.
vec3 lightingUnclamped(vec3 P, vec3 N, vec3 eye) {
    vec3 ambientSum = u_material.emission + u_globalAmbient * u_material.ambient;
    vec3 diffuseSum = vec3(0.0);
    vec3 specularSum = vec3(0.0);
    vec3 V = directionOf(eye - P);
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        vec3 toLight = u_lights[i].position - P;
        // With d at least MIN_LIGHTING_DISTANCE and the scene's ranges (src/core/scene_rules.hpp),
        // every accepted value stays finite in float (docs/robustness.md).
        float d = max(length(toLight), MIN_LIGHTING_DISTANCE);
        vec3 k = u_lights[i].attenuation;
        float att = 1.0 / (k.x + k.y * d + k.z * d * d);
        LightTerms terms = lightTerms(N, directionOf(toLight), V, u_lights[i], u_material);
        ambientSum += att * terms.ambient;
        diffuseSum += att * terms.diffuse;
        specularSum += att * terms.specular;
    }
    vec3 colour = vec3(0.0);
#if (TERM_MASK & 1) != 0
    colour += ambientSum;
#endif
#if (TERM_MASK & 2) != 0
    colour += diffuseSum;
#endif
#if (TERM_MASK & 4) != 0
    colour += specularSum;
#endif
    return colour;
}

// Clamping as the legacy pipeline does, then the sRGB transfer function when asked for.
vec3 encodeOutput(vec3 colour) {
    vec3 c = clamp(colour, 0.0, 1.0);
#if SRGB_OUTPUT
    c = mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
#endif
    return c;
}
