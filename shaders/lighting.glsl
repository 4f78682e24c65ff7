// The lighting equation of CONTRACT 4, written once for the Gouraud, Phong and Flat programs.
// Its twin in C++ is src/core/lighting.cpp; tests/test_glsl_lighting.cpp keeps them in step.

#define MAX_LIGHTS 8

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

uniform Light u_lights[MAX_LIGHTS];  // the enabled lights, packed
uniform int u_lightCount;
uniform Material u_material;
uniform vec3 u_sceneAmbient;
uniform int u_specularModel;  // 0: Blinn (N·H), 1: Phong (R·V)
uniform int u_termMask;       // 1: ambient (with emission and global ambient), 2: diffuse, 4: specular
uniform bool u_srgb;

// The colour at world-space point P with unit normal N seen from `eye`, before clamping.
vec3 lightingUnclamped(vec3 P, vec3 N, vec3 eye) {
    vec3 ambientSum = u_material.emission + u_sceneAmbient * u_material.ambient;
    vec3 diffuseSum = vec3(0.0);
    vec3 specularSum = vec3(0.0);
    vec3 V = normalize(eye - P);
    for (int i = 0; i < u_lightCount; ++i) {
        vec3 toLight = u_lights[i].position - P;
        float d = length(toLight);
        vec3 L = toLight / d;
        vec3 k = u_lights[i].attenuation;
        float att = 1.0 / (k.x + k.y * d + k.z * d * d);
        float nDotL = dot(N, L);
        float base = u_specularModel == 0 ? max(dot(N, normalize(L + V)), 0.0)
                                          : max(dot(reflect(-L, N), V), 0.0);
        // GL defines x^0 = 1; GLSL leaves pow(0, 0) undefined, so shininess 0 is special.
        float spec = u_material.shininess == 0.0 ? 1.0 : pow(base, u_material.shininess);
        ambientSum += att * u_lights[i].ambient * u_material.ambient;
        diffuseSum += att * max(nDotL, 0.0) * u_lights[i].diffuse * u_material.diffuse;
        if (nDotL > 0.0)
            specularSum += att * spec * u_lights[i].specular * u_material.specular;
    }
    vec3 colour = vec3(0.0);
    if ((u_termMask & 1) != 0) colour += ambientSum;
    if ((u_termMask & 2) != 0) colour += diffuseSum;
    if ((u_termMask & 4) != 0) colour += specularSum;
    return colour;
}

// Clamping as the legacy pipeline does, then the sRGB transfer function when asked for.
vec3 encodeOutput(vec3 colour) {
    vec3 c = clamp(colour, 0.0, 1.0);
    if (u_srgb)
        c = mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
    return c;
}
