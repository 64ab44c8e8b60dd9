// Surface and colour encodings (surface.h): octahedral normals, plane offsets, RGBA8. Host only.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "polyvox/gpu/surface.h"

namespace pv {
namespace {

constexpr double kPi = 3.14159265358979323846;

double angle_degrees(const float a[3], const float b[3]) {
    double dot = 0.0, la = 0.0, lb = 0.0;
    for (int k = 0; k < 3; ++k) {
        dot += double(a[k]) * b[k];
        la += double(a[k]) * a[k];
        lb += double(b[k]) * b[k];
    }
    const double c = std::max(-1.0, std::min(1.0, dot / std::sqrt(la * lb)));
    return std::acos(c) * 180.0 / kPi;
}

// Directions covering the sphere: a Fibonacci lattice, the six axis poles, the eight octant
// diagonals, the equator's sign changes and random directions of the -z hemisphere.
std::vector<std::array<float, 3>> directions() {
    std::vector<std::array<float, 3>> out;
    const int n = 20000;
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z), phi = golden * i;
        out.push_back({float(r * std::cos(phi)), float(r * std::sin(phi)), float(z)});
    }
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : {1.0f, -1.0f}) {
            std::array<float, 3> d = {0.0f, 0.0f, 0.0f};
            d[axis] = sign;
            out.push_back(d);
        }
    const float h = 1.0f / std::sqrt(3.0f), e = std::sqrt(0.5f);
    for (int c = 0; c < 8; ++c) out.push_back({c & 1 ? -h : h, c & 2 ? -h : h, c & 4 ? -h : h});
    for (int c = 0; c < 4; ++c) out.push_back({c & 1 ? -e : e, c & 2 ? -e : e, 0.0f});
    std::mt19937 rng(11);
    std::normal_distribution<float> g(0.0f, 1.0f);
    for (int i = 0; i < 5000; ++i) {
        float v[3] = {g(rng), g(rng), -std::fabs(g(rng))};
        const float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        if (len < 1e-3f) continue;
        out.push_back({v[0] / len, v[1] / len, v[2] / len});
    }
    return out;
}

TEST(Surface, OctahedralNormalsRoundTripWithinOneAndAHalfDegrees) {
    double worst = 0.0;
    for (const auto& d : directions()) {
        pv_u8 bytes[3];
        pv_surface_encode(d.data(), 0.25f, bytes);
        ASSERT_TRUE(pv_surface_present(bytes)) << d[0] << ", " << d[1] << ", " << d[2];
        EXPECT_GE(bytes[0], 1);  // 0 is never an encoded normal component
        EXPECT_GE(bytes[1], 1);
        float n[3], offset = 0.0f;
        ASSERT_EQ(pv_surface_decode(bytes, n, &offset), 1);
        EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0f, 1e-5f);
        const double a = angle_degrees(d.data(), n);
        EXPECT_LT(a, 1.5) << "direction " << d[0] << ", " << d[1] << ", " << d[2] << " decodes to " << n[0]
                          << ", " << n[1] << ", " << n[2];
        worst = std::max(worst, a);
        // The hemisphere is kept (away from the equator, where quantisation may cross it).
        if (std::fabs(d[2]) > 0.05f) {
            EXPECT_EQ(d[2] < 0.0f, n[2] < 0.0f);
        }
    }
    RecordProperty("worst_angle_degrees", std::to_string(worst));
}

TEST(Surface, PolesAreExact) {
    const float up[3] = {0, 0, 1}, down[3] = {0, 0, -1}, x[3] = {1, 0, 0}, my[3] = {0, -1, 0};
    for (const float* d : {up, down, x, my}) {
        pv_u8 bytes[3];
        pv_surface_encode(d, 0.0f, bytes);
        float n[3], offset;
        ASSERT_EQ(pv_surface_decode(bytes, n, &offset), 1);
        for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(n[k], d[k]);
        EXPECT_EQ(offset, 0.0f);
    }
}

TEST(Surface, ZeroBytesMeanNoSurface) {
    const pv_u8 none[3] = {0, 0, 0};
    EXPECT_FALSE(pv_surface_present(none));
    float n[3] = {1, 1, 1}, offset = 5.0f;
    EXPECT_EQ(pv_surface_decode(none, n, &offset), 0);
    EXPECT_EQ(n[0], 0.0f);
    EXPECT_EQ(n[1], 0.0f);
    EXPECT_EQ(n[2], 0.0f);
    EXPECT_EQ(offset, 0.0f);
    // A unit normal with a zero offset still encodes as a present surface.
    const float d[3] = {0.0f, 0.0f, -1.0f};
    pv_u8 bytes[3];
    pv_surface_encode(d, 0.0f, bytes);
    EXPECT_TRUE(pv_surface_present(bytes));
    const pv_u8 offset_only[3] = {0, 0, 5};
    EXPECT_TRUE(pv_surface_present(offset_only));
}

TEST(Surface, OffsetsRoundTripToTheNearestStep) {
    const float n[3] = {0.0f, 1.0f, 0.0f};
    for (int i = -1000; i <= 1000; ++i) {
        const float o = float(i) / 1000.0f * PV_SURFACE_RANGE;
        pv_u8 bytes[3];
        pv_surface_encode(n, o, bytes);
        float decoded_n[3], offset;
        ASSERT_EQ(pv_surface_decode(bytes, decoded_n, &offset), 1);
        EXPECT_NEAR(offset, o, 0.5f / 127.0f * PV_SURFACE_RANGE + 1e-6f) << o;
    }
    pv_u8 bytes[3];
    float decoded_n[3], offset;
    pv_surface_encode(n, 7.0f, bytes);  // clamped to the range
    pv_surface_decode(bytes, decoded_n, &offset);
    EXPECT_FLOAT_EQ(offset, PV_SURFACE_RANGE);
    pv_surface_encode(n, -7.0f, bytes);
    pv_surface_decode(bytes, decoded_n, &offset);
    EXPECT_FLOAT_EQ(offset, -PV_SURFACE_RANGE);
    EXPECT_EQ(bytes[2], 129);  // -127 as a signed byte
}

TEST(Surface, SignedUnormBytes) {
    EXPECT_EQ(pv_unorm_to_u8_signed(-1.0f), 1);
    EXPECT_EQ(pv_unorm_to_u8_signed(0.0f), 128);
    EXPECT_EQ(pv_unorm_to_u8_signed(1.0f), 255);
    EXPECT_EQ(pv_unorm_to_u8_signed(-5.0f), 1);
    EXPECT_EQ(pv_unorm_to_u8_signed(5.0f), 255);
    for (int v = 1; v <= 255; ++v) EXPECT_EQ(pv_unorm_to_u8_signed(pv_u8_signed_to_unorm(pv_u8(v))), v);
}

TEST(Colour, PackRgba8) {
    const float red[4] = {1, 0, 0, 1};
    EXPECT_EQ(pv_pack_rgba8(red), 0xFF0000FFu);
    const float mixed[4] = {0.5f, 0.25f, 0.0f, 1.0f};
    EXPECT_EQ(pv_pack_rgba8(mixed), 0xFF004080u);  // 127.5 rounds up to 128, 63.75 to 64
    const float clamped[4] = {2.0f, -1.0f, 0.5f, 0.0f};
    EXPECT_EQ(pv_pack_rgba8(clamped), 0x008000FFu);
    const float white[4] = {1, 1, 1, 1};
    EXPECT_EQ(pv_pack_rgba8(white), 0xFFFFFFFFu);
    for (int k = 0; k < 4; ++k)
        EXPECT_FLOAT_EQ(pv_rgba8_channel(0xFF004080u, k), float((0xFF004080u >> (8 * k)) & 0xFF) / 255.0f);
    // Every 8-bit step survives unpack + pack.
    for (int v = 0; v < 256; ++v) {
        const float c[4] = {float(v) / 255.0f, 0, 0, 0};
        EXPECT_EQ(pv_pack_rgba8(c), uint32_t(v));
    }
}

TEST(Colour, BlendRgba8) {
    EXPECT_EQ(pv_blend_rgba8(0x00000000u, 0xFFFFFFFFu, 0.5f), 0x80808080u);
    EXPECT_EQ(pv_blend_rgba8(0x10203040u, 0x50607080u, 0.25f), 0x20304050u);
    EXPECT_EQ(pv_blend_rgba8(0x12345678u, 0x9ABCDEF0u, 0.0f), 0x12345678u);
    EXPECT_EQ(pv_blend_rgba8(0x12345678u, 0x9ABCDEF0u, 1.0f), 0x9ABCDEF0u);
    EXPECT_EQ(pv_blend_rgba8(0xFFFFFFFFu, 0x00000000u, 0.5f), 0x80808080u);  // 127.5 rounds up
    // Blending towards the same colour never moves it.
    for (uint32_t v : {0u, 0x01020304u, 0xFFFFFFFFu, 0x7F80817Eu})
        for (float w : {0.0f, 0.3f, 0.7f, 1.0f}) EXPECT_EQ(pv_blend_rgba8(v, v, w), v);
}

}  // namespace
}  // namespace pv
