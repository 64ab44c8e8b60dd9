// light.glsl — the light model (docs/renderer.md): hemisphere ambient plus one Lambertian key
// light, two-sided so that a surface seen from behind (inside a hollow) is lit like its front.
// Constants: include/polyvox/render/trace_constants.h. Twin: shade() in src/render/reference_tracer.cpp.

// Painted colours are sRGB-encoded (include/polyvox/core/srgb.h): light is added up in linear
// light and the result encoded again for the display (the swapchains and PNGs take sRGB values).
vec3 srgb_to_linear(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}
vec3 linear_to_srgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}

// The displayed (sRGB) colour of a surface of sRGB colour `albedo`.
vec3 shade(vec3 albedo, vec3 n, vec3 dir, vec3 light, vec3 up) {
    if (dot(n, dir) > 0.0) n = -n;
    float hemi = 0.5 + 0.5 * dot(n, up);
    float ambient = PV_LIGHT_GROUND + (PV_LIGHT_SKY - PV_LIGHT_GROUND) * hemi;
    float key = PV_LIGHT_KEY * max(dot(n, light), 0.0);
    return linear_to_srgb(srgb_to_linear(albedo) * (ambient + key));
}
