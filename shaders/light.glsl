// light.glsl — the light model (docs/renderer.md): hemisphere ambient plus one Lambertian key
// light, two-sided so that a surface seen from behind (inside a hollow) is lit like its front.
// Constants: include/polyvox/render/trace_constants.h. Twin: shade() in src/render/reference_tracer.cpp.

vec3 shade(vec3 albedo, vec3 n, vec3 dir, vec3 light, vec3 up) {
    if (dot(n, dir) > 0.0) n = -n;
    float hemi = 0.5 + 0.5 * dot(n, up);
    float ambient = PV_LIGHT_GROUND + (PV_LIGHT_SKY - PV_LIGHT_GROUND) * hemi;
    float key = PV_LIGHT_KEY * max(dot(n, light), 0.0);
    return albedo * (ambient + key);
}
