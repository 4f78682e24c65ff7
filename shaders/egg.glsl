// The report's egg in GLSL, the twin of src/core/egg.cpp: the unit outward normal at (u, v)
// (eggNormal), the (u, v) of the surface at a point of the mesh (eggParameters) and the normal
// there (eggNormalAt): the analytic shading's normal (docs/conventions.md "The analytic normal").
// The same formulas as the C++; tests/gl/test_glsl_egg.cpp holds the twins equal.
#ifndef EGG_CENTRE_SHIFT
#error egg.glsl needs EGG_CENTRE_SHIFT (kEggCentreShift, put in by src/gl/lighting_variant.cpp)
#endif

const float EGG_PI = 3.14159265358979;

// The derivatives of the report's r(u) = -90u^5+225u^4-270u^3+180u^2-45u (x = r cos(pi v),
// z = r sin(pi v)) and y(u) = 160u^4-320u^3+160u^2, in Horner's form as egg.cpp has them.
float eggRadiusDerivative(float u) {
    return (((-450.0 * u + 900.0) * u - 810.0) * u + 360.0) * u - 45.0;
}
float eggHeightDerivative(float u) {
    return ((640.0 * u - 960.0) * u + 320.0) * u;
}

// The report's p_u x p_v = pi r(u) (y' cos(pi v), -r', y' sin(pi v)) divided by -pi r(u):
// (-y' cos(pi v), r', -y' sin(pi v)) points outward on both halves and stays defined at the
// poles (r = 0, y' = 0: exactly -y at u = 0 and 1, +y at u = 1/2).
vec3 eggNormal(vec2 uv) {
    float dydu = eggHeightDerivative(uv.x);
    float angle = EGG_PI * uv.y;
    return normalize(vec3(-dydu * cos(angle), eggRadiusDerivative(uv.x), -dydu * sin(angle)));
}

// The (u, v) of the surface point at p's height and at its angle about the axis (y); for a
// point on the surface, its own parameters. y + shift = 160 q^2 with q = u(1-u), and the root
// u in [0, 1/2] of u^2 - u + q = 0 is 2q / (1 + sqrt(d)), d = 1 - 4q written without the
// difference of near-equal numbers at either pole. The half is z's sign (u < 1/2 lies at
// z <= 0, u > 1/2 at z >= 0: the seam v = 1 of one half is v = 0 of the other), v the angle.
vec2 eggParameters(vec3 p) {
    float y = clamp(p.y, -EGG_CENTRE_SHIFT, EGG_CENTRE_SHIFT);
    float q = sqrt((y + EGG_CENTRE_SHIFT) / 160.0);
    float d = (EGG_CENTRE_SHIFT - y) / (2.0 * EGG_CENTRE_SHIFT) / (1.0 + 4.0 * q);
    float lower = 2.0 * q / (1.0 + sqrt(d));
    if (p.x == 0.0 && p.z == 0.0)
        return vec2(1.0 - lower, 0.0);  // on the axis (a pole): atan(0, 0) is undefined in GLSL
    if (p.z > 0.0 || (p.z == 0.0 && p.x > 0.0))
        return vec2(1.0 - lower, atan(p.z, p.x) / EGG_PI);
    return vec2(lower, clamp(atan(-p.z, -p.x) / EGG_PI, 0.0, 1.0));
}

vec3 eggNormalAt(vec3 p) {
    return eggNormal(eggParameters(p));
}
