uniform float wrap; // slider 0 1 0.5
// Wrapped diffuse: the light reaches past the terminator by `wrap`.
LightTerms lightTerms(vec3 N, vec3 L, vec3 V, Light light, Material material) {
    LightTerms terms;
    terms.ambient = light.ambient * material.ambient;
    terms.diffuse = max((dot(N, L) + wrap) / (1.0 + wrap), 0.0) * light.diffuse * material.diffuse;
    terms.specular = vec3(0.0);
    return terms;
}
