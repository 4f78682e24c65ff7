// One light's share of the colour at a point: the part of the lighting equation (docs/equation.md)
// that the viewer's "Your equation" editor starts from and `--equation FILE.glsl` replaces.
// N: the unit normal; L: the unit vector to the light; V: the unit vector to the eye (world
// space). Returns the light's ambient, diffuse and specular terms before its attenuation, which
// lighting.glsl applies, adding the material's emission and the global ambient.
LightTerms lightTerms(vec3 N, vec3 L, vec3 V, Light light, Material material) {
    LightTerms terms;
    float nDotL = dot(N, L);
    terms.ambient = light.ambient * material.ambient;
    terms.diffuse = max(nDotL, 0.0) * light.diffuse * material.diffuse;
#if SPECULAR_MODEL == 0
    float base = max(dot(N, directionOf(L + V)), 0.0);  // Blinn: N·H
#else
    float base = max(dot(reflect(-L, N), V), 0.0);  // Phong: R·V
#endif
    // GL defines x^0 = 1; GLSL leaves pow(0, 0) undefined, so shininess 0 is special.
    float spec = material.shininess == 0.0 ? 1.0 : pow(base, material.shininess);
    terms.specular = nDotL > 0.0 ? spec * light.specular * material.specular : vec3(0.0);
    return terms;
}
