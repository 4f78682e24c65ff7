// The report's egg in GLSL, the twin of src/core/egg.cpp: the unit outward normal at (u, v)
// (eggNormal), the (u, v) of the surface at a point of the mesh (eggParameters) and the normal
// there (eggNormalAt): the analytic shading's normal (docs/conventions.md "The analytic normal").
// The same formulas as the C++; tests/gl/test_glsl_egg.cpp holds the twins equal.
#if !defined(EGG_CENTRE_SHIFT) || !defined(EGG_BISECTIONS)
#error egg.glsl needs EGG_CENTRE_SHIFT and EGG_BISECTIONS (core/egg.hpp, put in by src/gl/lighting_variant.cpp)
#endif

const float EGG_PI = 3.14159265358979;

// The report's r(u) = -90u^5+225u^4-270u^3+180u^2-45u (x = r cos(pi v), z = r sin(pi v)) and
// y(u) = 160u^4-320u^3+160u^2 with their derivatives, in Horner's form as egg.cpp has them.
float eggRadius(float u) {
    return (((-90.0 * u + 225.0) * u - 270.0) * u + 180.0) * u * u - 45.0 * u;
}
float eggHeight(float u) {
    return ((160.0 * u - 320.0) * u + 160.0) * u * u;
}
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

// The (u, v) of the surface point on the ray from the egg's centre through p; for a point on the
// surface, its own parameters. u in [0, 1/2] on the meridian (|r(u)|, y(u) - shift): the cross
// product of its direction with p's goes from -5 ring at u = 0 to +5 ring at u = 1/2, changing
// sign once (the egg is convex about its centre), and EGG_BISECTIONS halvings find it, as
// egg.cpp's do. The half is z's sign (u < 1/2 lies at z <= 0, u > 1/2 at z >= 0: the seam v = 1
// of one half is v = 0 of the other), v the angle about the axis.
vec2 eggParameters(vec3 p) {
    if (p.x == 0.0 && p.z == 0.0)
        return vec2(p.y > 0.0 ? 0.5 : 1.0, 0.0);  // on the axis (a pole): atan(0, 0) is undefined
    float ring = length(p.xz);
    float lo = 0.0, hi = 0.5;
    for (int k = 0; k < EGG_BISECTIONS; ++k) {
        float mid = 0.5 * (lo + hi);
        float side = (eggHeight(mid) - EGG_CENTRE_SHIFT) * ring + eggRadius(mid) * p.y;  // -|r| = r
        if (side < 0.0)
            lo = mid;
        else
            hi = mid;
    }
    float lower = 0.5 * (lo + hi);
    if (p.z > 0.0 || (p.z == 0.0 && p.x > 0.0))
        return vec2(1.0 - lower, atan(p.z, p.x) / EGG_PI);
    return vec2(lower, clamp(atan(-p.z, -p.x) / EGG_PI, 0.0, 1.0));
}

vec3 eggNormalAt(vec3 p) {
    return eggNormal(eggParameters(p));
}
