// surface.glsl — the GLSL twin of pv_surface_decode and pv_rgba8_channel
// (include/polyvox/gpu/surface.h); tests/render/shader_test.cpp (SurfaceDecodeAndConstantsMatchTheCHeaders) checks every byte pair.

bool surface_present(uvec3 s) { return s.x != 0u || s.y != 0u || s.z != 0u; }

// Unit normal from the two octahedral bytes (value v means (v - 128) / 127).
vec3 surface_normal(uvec3 s) {
    float x = (float(s.x) - 128.0) / 127.0, y = (float(s.y) - 128.0) / 127.0;
    float z = 1.0 - abs(x) - abs(y);
    if (z < 0.0) {
        float fx = (1.0 - abs(y)) * (x >= 0.0 ? 1.0 : -1.0);
        float fy = (1.0 - abs(x)) * (y >= 0.0 ? 1.0 : -1.0);
        x = fx;
        y = fy;
    }
    return vec3(x, y, z) / sqrt(x * x + y * y + z * z);
}

// The surface's offset from the voxel centre along the normal, in voxels (signed byte / 127).
float surface_offset(uvec3 s) {
    int b = int(s.z);
    return float(b >= 128 ? b - 256 : b) / 127.0 * PV_SURFACE_RANGE;
}

uvec3 surface_bytes(uint word0) { return uvec3((word0 >> 8) & 255u, (word0 >> 16) & 255u, word0 >> 24); }

vec4 unpack_colour(uint rgba) { return unpackUnorm4x8(rgba); }
