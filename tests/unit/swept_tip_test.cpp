// The swept brush tip (swept_tip.h) against brute-force analytic checks in double precision, and
// pv::prepare_stroke's validation (tool_executer.h). Host only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "polyvox/gpu/swept_tip.h"
#include "polyvox/yggdrasil/tool_executer.h"

namespace pv {
namespace {

constexpr int kDepth = 6;

pv_stroke stroke_at(float x0, float y0, float z0, float x1, float y1, float z1, float diameter) {
    pv_stroke s = make_stroke(x0, y0, z0, x1, y1, z1, diameter);
    s.depth = kDepth;
    return s;
}

pv_stroke dab(float x, float y, float z, float diameter) { return stroke_at(x, y, z, x, y, z, diameter); }

pv_stroke prepared(pv_stroke s, WeightMode mode = WeightMode::kScalesTip) {
    prepare_stroke(s, mode);
    return s;
}

bool contains(const pv_stroke& s, double x, double y, double z) {
    return pv_swept_contains(&s, static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)) != 0;
}

// The tip in double precision, from the given fields only (not from what pv_stroke_prepare derived).
struct Tip {
    double p0[3], p1[3];
    double half[3];  // effective half extents
    double r[3][3];  // rotation, column c = image of tip axis c
    bool box;

    explicit Tip(const pv_stroke& given, WeightMode mode = WeightMode::kScalesTip) {
        const pv_quat& o = given.orientation;
        const double len =
            std::sqrt(double(o.x) * o.x + double(o.y) * o.y + double(o.z) * o.z + double(o.w) * o.w);
        const double x = o.x / len, y = o.y / len, z = o.z / len, w = o.w / len;
        r[0][0] = 1 - 2 * (y * y + z * z);
        r[0][1] = 2 * (x * y - z * w);
        r[0][2] = 2 * (x * z + y * w);
        r[1][0] = 2 * (x * y + z * w);
        r[1][1] = 1 - 2 * (x * x + z * z);
        r[1][2] = 2 * (y * z - x * w);
        r[2][0] = 2 * (x * z - y * w);
        r[2][1] = 2 * (y * z + x * w);
        r[2][2] = 1 - 2 * (x * x + y * y);
        const double weight = std::clamp(double(given.weight), 0.0, 1.0);
        for (int k = 0; k < 3; ++k) {
            p0[k] = given.p0[k];
            p1[k] = given.p1[k];
            half[k] = 0.5 * given.extent[k] * (mode == WeightMode::kScalesTip ? weight : 1.0);
        }
        box = given.shape == PV_TIP_BOX;
    }

    // Tip-space norm (Euclidean for the ellipsoid, Chebyshev for the box) of an SVO-space vector.
    double norm(const double d[3]) const {
        double out = 0.0;
        for (int a = 0; a < 3; ++a) {
            const double u = (r[0][a] * d[0] + r[1][a] * d[1] + r[2][a] * d[2]) / half[a];
            out = box ? std::max(out, std::fabs(u)) : out + u * u;
        }
        return box ? out : std::sqrt(out);
    }

    double norm_from(const double p[3], double t) const {
        double d[3];
        for (int k = 0; k < 3; ++k) d[k] = p[k] - (p0[k] + t * (p1[k] - p0[k]));
        return norm(d);
    }

    // Brute force: the smallest tip-space distance over `samples` + 1 values of t, and the largest
    // amount by which the true minimum can lie below it.
    void sampled(const double p[3], int samples, double* min_norm, double* slack) const {
        double m = std::numeric_limits<double>::infinity();
        for (int n = 0; n <= samples; ++n) m = std::min(m, norm_from(p, double(n) / samples));
        double seg[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
        const double lipschitz = norm(seg);  // |norm(a) - norm(b)| <= norm(a - b), in either norm
        *min_norm = m;
        *slack = lipschitz / (2.0 * samples);
    }
};

// A random unit quaternion.
void random_quaternion(std::mt19937& rng, pv_quat& out) {
    float q[4];
    std::normal_distribution<float> g(0.0f, 1.0f);
    float len = 0.0f;
    do {
        len = 0.0f;
        for (int k = 0; k < 4; ++k) {
            q[k] = g(rng);
            len += q[k] * q[k];
        }
    } while (len < 1e-3f);
    len = std::sqrt(len);
    out = pv_quat{q[0] / len, q[1] / len, q[2] / len, q[3] / len};
}

// A random stroke inside a 64^3 grid: rotated, non-uniform extents, sometimes a dab.
pv_stroke random_stroke(std::mt19937& rng, unsigned shape) {
    std::uniform_real_distribution<float> pos(12.0f, 52.0f), ext(0.6f, 14.0f), dir(-12.0f, 12.0f), coin(0, 1);
    pv_stroke s = stroke_at(pos(rng), pos(rng), pos(rng), 0, 0, 0, 1);
    const bool is_dab = coin(rng) < 0.2f;
    for (int k = 0; k < 3; ++k) {
        s.p1[k] = is_dab ? s.p0[k] : s.p0[k] + dir(rng);
        s.extent[k] = ext(rng);
    }
    random_quaternion(rng, s.orientation);
    s.shape = shape;
    return s;
}

// A point near the swept tip: on the segment plus an offset up to 1.4 times the tip's reach.
void random_point_near(std::mt19937& rng, const Tip& tip, double p[3]) {
    std::uniform_real_distribution<double> unit(0.0, 1.0), off(-1.0, 1.0);
    const double t = unit(rng);
    double reach = std::max({tip.half[0], tip.half[1], tip.half[2]}) * (tip.box ? std::sqrt(3.0) : 1.0) * 1.4;
    for (int k = 0; k < 3; ++k) p[k] = tip.p0[k] + t * (tip.p1[k] - tip.p0[k]) + off(rng) * reach;
}

void check_against_sampled_sweep(unsigned shape) {
    std::mt19937 rng(shape == PV_TIP_BOX ? 1234u : 99u);
    int inside = 0, outside = 0, near_boundary = 0;
    for (int n = 0; n < 150; ++n) {
        const pv_stroke given = random_stroke(rng, shape);
        const pv_stroke s = prepared(given);
        const Tip tip(given);
        for (int m = 0; m < 200; ++m) {
            double p[3];
            random_point_near(rng, tip, p);
            // The sample itself must be a float, as the kernels see it.
            for (double& c : p) c = static_cast<float>(c);
            double min_norm, slack;
            tip.sampled(p, 2000, &min_norm, &slack);
            const bool got = contains(s, p[0], p[1], p[2]);
            constexpr double kTol = 1e-4;
            if (min_norm < 1.0 - kTol) {
                EXPECT_TRUE(got) << "stroke " << n << " point " << p[0] << ", " << p[1] << ", " << p[2]
                                 << " has tip-space distance " << min_norm;
                ++inside;
            } else if (min_norm - slack > 1.0 + kTol) {
                EXPECT_FALSE(got) << "stroke " << n << " point " << p[0] << ", " << p[1] << ", " << p[2]
                                  << " has tip-space distance >= " << min_norm - slack;
                ++outside;
            } else {
                ++near_boundary;
            }
        }
    }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(outside, 5000);
    EXPECT_LT(near_boundary, 300);
}

TEST(SweptTip, EllipsoidMatchesAFinelySampledSweep) { check_against_sampled_sweep(PV_TIP_ELLIPSOID); }

TEST(SweptTip, BoxMatchesAFinelySampledSweep) { check_against_sampled_sweep(PV_TIP_BOX); }

TEST(SweptTip, DabMatchesTheRotatedShapeExactly) {
    std::mt19937 rng(7);
    for (unsigned shape : {PV_TIP_ELLIPSOID, PV_TIP_BOX}) {
        int inside = 0, outside = 0;
        for (int n = 0; n < 100; ++n) {
            pv_stroke given = random_stroke(rng, shape);
            for (int k = 0; k < 3; ++k) given.p1[k] = given.p0[k];
            const pv_stroke s = prepared(given);
            const Tip tip(given);
            for (int m = 0; m < 300; ++m) {
                double p[3];
                random_point_near(rng, tip, p);
                for (double& c : p) c = static_cast<float>(c);
                const double v = tip.norm_from(p, 0.0);
                if (std::fabs(v - 1.0) < 1e-4) continue;
                EXPECT_EQ(contains(s, p[0], p[1], p[2]), v < 1.0) << "shape " << shape << " norm " << v;
                (v < 1.0 ? inside : outside)++;
            }
        }
        EXPECT_GT(inside, 400);
        EXPECT_GT(outside, 3000);
    }
}

TEST(SweptTip, AxisAlignedSphereAndBoxOnVoxelCentres) {
    // A sphere of radius 8 centred on a voxel centre: every quantity is exact, so the boundary
    // voxels (distance exactly 8) are inside.
    const pv_stroke sphere = prepared(dab(32.5f, 32.5f, 32.5f, 16.0f));
    EXPECT_TRUE(contains(sphere, 40.5, 32.5, 32.5));
    EXPECT_FALSE(contains(sphere, 41.5, 32.5, 32.5));
    EXPECT_TRUE(contains(sphere, 32.5, 32.5, 24.5));
    // A box 4 x 6 x 10 wide, axis aligned: half extents 2, 3, 5.
    pv_stroke b = dab(10.0f, 10.0f, 10.0f, 1.0f);
    b.shape = PV_TIP_BOX;
    b.extent[0] = 4.0f;
    b.extent[1] = 6.0f;
    b.extent[2] = 10.0f;
    const pv_stroke box = prepared(b);
    EXPECT_TRUE(contains(box, 11.99, 12.99, 14.99));
    EXPECT_TRUE(contains(box, 8.01, 7.01, 5.01));
    EXPECT_FALSE(contains(box, 12.01, 10.0, 10.0));
    EXPECT_FALSE(contains(box, 10.0, 13.01, 10.0));
    EXPECT_FALSE(contains(box, 10.0, 10.0, 4.99));
}

// Exactly, in integers on doubled coordinates (2 x + 1 for the centre of voxel x): is the centre
// of voxel (i, j, k) inside an axis-aligned tip of full extents `e` (integers) swept from `a` to
// `b` (doubled, integers), which differ along one axis at most? The surface counts as inside.
bool exact_inside(const int64_t a[3], const int64_t b[3], const int64_t e[3], bool box, int64_t i, int64_t j,
                  int64_t k) {
    const int64_t p[3] = {2 * i + 1, 2 * j + 1, 2 * k + 1};
    int64_t g[3];
    for (int c = 0; c < 3; ++c) {
        const int64_t lo = std::min(a[c], b[c]), hi = std::max(a[c], b[c]);
        g[c] = p[c] < lo ? lo - p[c] : p[c] > hi ? p[c] - hi : 0;  // to the nearest point of the segment
    }
    if (box) return g[0] <= e[0] && g[1] <= e[1] && g[2] <= e[2];  // doubled half extent = e
    // sum g_c^2 / e_c^2 <= 1, times the product of the e_c^2.
    const int64_t e2[3] = {e[0] * e[0], e[1] * e[1], e[2] * e[2]};
    return g[0] * g[0] * e2[1] * e2[2] + g[1] * g[1] * e2[0] * e2[2] + g[2] * g[2] * e2[0] * e2[1] <=
           e2[0] * e2[1] * e2[2];
}

TEST(SweptTip, ACentreOnTheSurfaceIsInsideForDabsSegmentsAndBothEnds) {
    // Axis-aligned tips whose positions (voxel centres) and extents are exact in binary, swept
    // along each axis both ways: many voxel centres lie exactly on the surface, on the sides and
    // on both end faces or caps, and every one of them is inside, as for a dab (issue 14).
    // Even extents put faces on voxel centres (ties); odd ones put them between centres.
    const int extents[][3] = {{6, 4, 4}, {4, 4, 4}, {5, 3, 7}, {10, 6, 12}, {2, 2, 2}, {6, 10, 14}};
    for (unsigned shape : {PV_TIP_BOX, PV_TIP_ELLIPSOID})
        for (const auto& ext : extents)
            for (int axis = 0; axis < 3; ++axis)
                for (int length : {0, 1, 2, 3, 4, 5, 7, 8, 12, -1, -4, -5}) {
                    pv_stroke given = stroke_at(24.5f, 24.5f, 24.5f, 24.5f, 24.5f, 24.5f, 1.0f);
                    given.p1[axis] += float(length);
                    given.shape = shape;
                    int64_t a[3], b[3], e[3];
                    for (int c = 0; c < 3; ++c) {
                        given.extent[c] = float(ext[c]);
                        a[c] = int64_t(2 * given.p0[c]);
                        b[c] = int64_t(2 * given.p1[c]);
                        e[c] = ext[c];
                    }
                    const pv_stroke s = prepared(given);
                    int wrong = 0;
                    for (int64_t i = 10; i < 40; ++i)
                        for (int64_t j = 10; j < 40; ++j)
                            for (int64_t k = 10; k < 40; ++k) {
                                const bool expected = exact_inside(a, b, e, shape == PV_TIP_BOX, i, j, k);
                                wrong += contains(s, double(i) + 0.5, double(j) + 0.5, double(k) + 0.5) !=
                                         expected;
                            }
                    EXPECT_EQ(wrong, 0)
                        << (shape == PV_TIP_BOX ? "box " : "ellipsoid ") << ext[0] << " x " << ext[1] << " x "
                        << ext[2] << ", length " << length << " along axis " << axis;
                }
}

TEST(SweptTip, TheEndFaceOfABoxSegmentIsInsideAsADabsFaceIs) {
    // The case: a 6 x 4 x 4 box (half extents 3, 2, 2; 1 / 3 is not exact in binary) from
    // (16.5, 16.5, 16.5) to (20.5, 16.5, 16.5). Its end faces are the planes x = 13.5 and x = 23.5.
    pv_stroke given = stroke_at(16.5f, 16.5f, 16.5f, 20.5f, 16.5f, 16.5f, 1.0f);
    given.shape = PV_TIP_BOX;
    given.extent[0] = 6.0f;
    given.extent[1] = given.extent[2] = 4.0f;
    const pv_stroke s = prepared(given);
    for (double y : {14.5, 16.5, 18.5})
        for (double z : {14.5, 18.5}) {
            EXPECT_TRUE(contains(s, 23.5, y, z)) << y << ", " << z;  // the end face
            EXPECT_TRUE(contains(s, 13.5, y, z)) << y << ", " << z;  // the start face
            EXPECT_FALSE(contains(s, 24.5, y, z)) << y << ", " << z;
            EXPECT_FALSE(contains(s, 12.5, y, z)) << y << ", " << z;
        }
    EXPECT_FALSE(contains(s, 20.5, 19.5, 16.5));
}

TEST(SweptTip, RotatedBoxSegmentIsACorrectlyOrientedSlab) {
    // A flat box tip (1 x 10 x 10), rotated 90 degrees about z, so its thin axis is SVO y.
    pv_stroke given = stroke_at(20.0f, 20.0f, 20.0f, 30.0f, 20.0f, 20.0f, 1.0f);
    given.shape = PV_TIP_BOX;
    given.extent[0] = 1.0f;
    given.extent[1] = 10.0f;
    given.extent[2] = 10.0f;
    const float h = std::sqrt(0.5f);
    given.orientation = pv_quat{0.0f, 0.0f, h, h};  // x, y, z, w
    const pv_stroke s = prepared(given);
    EXPECT_TRUE(contains(s, 25.0, 20.4, 24.9));
    EXPECT_FALSE(contains(s, 25.0, 20.6, 20.0));
    EXPECT_TRUE(contains(s, 15.1, 20.0, 20.0));  // the tip reaches 5 voxels back along x at t = 0
    EXPECT_FALSE(contains(s, 14.9, 20.0, 20.0));
    EXPECT_TRUE(contains(s, 34.9, 20.0, 15.1));
}

TEST(SweptTip, SubVoxelTipHoldsOnlyTheVoxelCentreItSitsOn) {
    const pv_stroke on_centre = prepared(dab(10.5f, 10.5f, 10.5f, 0.5f));
    const pv_stroke on_corner = prepared(dab(10.0f, 10.0f, 10.0f, 0.5f));
    int in_centre = 0, in_corner = 0;
    for (int i = 7; i < 14; ++i)
        for (int j = 7; j < 14; ++j)
            for (int k = 7; k < 14; ++k) {
                const bool c = contains(on_centre, i + 0.5, j + 0.5, k + 0.5);
                EXPECT_EQ(c, i == 10 && j == 10 && k == 10) << i << ", " << j << ", " << k;
                in_centre += c;
                in_corner += contains(on_corner, i + 0.5, j + 0.5, k + 0.5);
            }
    EXPECT_EQ(in_centre, 1);
    EXPECT_EQ(in_corner, 0);  // the nearest centre is sqrt(0.75) away, the tip only 0.25
}

TEST(SweptTip, WeightZeroContainsNothing) {
    pv_stroke given = stroke_at(20.0f, 20.0f, 20.0f, 30.0f, 22.0f, 21.0f, 8.0f);
    given.weight = 0.0f;
    for (unsigned shape : {PV_TIP_ELLIPSOID, PV_TIP_BOX}) {
        given.shape = shape;
        const pv_stroke s = prepared(given);
        EXPECT_FALSE(contains(s, 20.0, 20.0, 20.0));
        EXPECT_FALSE(contains(s, 25.0, 21.0, 20.5));
        EXPECT_FALSE(contains(s, 30.0, 22.0, 21.0));
        std::mt19937 rng(5);
        std::uniform_real_distribution<float> pos(10.0f, 40.0f);
        for (int n = 0; n < 2000; ++n) EXPECT_FALSE(contains(s, pos(rng), pos(rng), pos(rng)));
        for (uint32_t size = 1; size <= 64; size *= 2)
            for (uint32_t x = 0; x < 64; x += size)
                for (uint32_t y = 0; y < 64; y += size)
                    for (uint32_t z = 0; z < 64; z += size)
                        ASSERT_EQ(pv_swept_may_touch(&s, float(x), float(y), float(z), float(size), 0.5f), 0);
        // Used as strength, a weight of zero leaves the tip its size.
        const pv_stroke strength = prepared(given, WeightMode::kStrength);
        EXPECT_TRUE(contains(strength, 20.0, 20.0, 20.0));
        EXPECT_FLOAT_EQ(strength.weight, 0.0f);
    }
}

TEST(SweptTip, BoundsHoldEveryInsidePoint) {
    std::mt19937 rng(42);
    int inside = 0;
    for (int n = 0; n < 300; ++n) {
        const pv_stroke s = prepared(random_stroke(rng, n % 2 ? PV_TIP_BOX : PV_TIP_ELLIPSOID));
        float lo[3], hi[3];
        for (int k = 0; k < 3; ++k) {
            const float pad = 0.2f * (s.bounds_max[k] - s.bounds_min[k]) + 1.0f;
            lo[k] = s.bounds_min[k] - pad;
            hi[k] = s.bounds_max[k] + pad;
        }
        for (int m = 0; m < 1000; ++m) {
            float p[3];
            for (int k = 0; k < 3; ++k) p[k] = std::uniform_real_distribution<float>(lo[k], hi[k])(rng);
            if (!pv_swept_contains(&s, p[0], p[1], p[2])) continue;
            ++inside;
            for (int k = 0; k < 3; ++k) {
                EXPECT_GE(p[k], s.bounds_min[k]) << "stroke " << n << " axis " << k;
                EXPECT_LE(p[k], s.bounds_max[k]) << "stroke " << n << " axis " << k;
            }
        }
    }
    EXPECT_GT(inside, 20000);
}

TEST(SweptTip, BoundsOfAnAxisAlignedDabAreTight) {
    const pv_stroke s = prepared(dab(20.0f, 21.0f, 22.0f, 6.0f));
    EXPECT_FLOAT_EQ(s.bounds_min[0], 17.0f);
    EXPECT_FLOAT_EQ(s.bounds_max[0], 23.0f);
    EXPECT_FLOAT_EQ(s.bounds_min[1], 18.0f);
    EXPECT_FLOAT_EQ(s.bounds_max[2], 25.0f);
}

// Euclidean distance from p to the closed cube [x0, x0 + size]^3.
float distance_to_cube(const float p[3], const float x0[3], float size) {
    float d2 = 0.0f;
    for (int k = 0; k < 3; ++k) {
        const float d = std::max({x0[k] - p[k], 0.0f, p[k] - (x0[k] + size)});
        d2 += d * d;
    }
    return std::sqrt(d2);
}

// pv_swept_may_touch must say 1 for every cube that has an inside point within `margin` of it.
// (Within Euclidean distance `margin`: see MayTouchWithAMarginCoversTheCubeGrownAlongEachAxis.)
TEST(SweptTip, MayTouchNeverMissesACubeWithAnInsidePoint) {
    std::mt19937 rng(2024);
    int touched = 0, refused = 0;
    const float sizes[] = {1.0f, 2.0f, 4.0f, 8.0f, 16.0f, 32.0f};
    const float margins[] = {0.0f, 0.5f, 2.0f};
    for (int n = 0; n < 200; ++n) {
        const pv_stroke s = prepared(random_stroke(rng, n % 2 ? PV_TIP_BOX : PV_TIP_ELLIPSOID));
        for (int c = 0; c < 60; ++c) {
            const float size = sizes[rng() % 6];
            const float margin = margins[rng() % 3];
            // Cubes on the grid's lattice of their size, near the stroke.
            float x0[3];
            for (int k = 0; k < 3; ++k) {
                const float lo = s.bounds_min[k] - size - margin, hi = s.bounds_max[k] + margin;
                x0[k] = size * std::floor(std::uniform_real_distribution<float>(lo, hi)(rng) / size);
            }
            bool any_inside = false;
            for (int m = 0; m < 600 && !any_inside; ++m) {
                float p[3];
                for (int k = 0; k < 3; ++k)
                    p[k] = std::uniform_real_distribution<float>(x0[k] - margin, x0[k] + size + margin)(rng);
                if (distance_to_cube(p, x0, size) > margin) continue;
                any_inside = pv_swept_contains(&s, p[0], p[1], p[2]);
            }
            // The cube's corners too: the likeliest points to be inside for a cube at the tip's edge.
            for (int corner = 0; corner < 8 && !any_inside && margin == 0.0f; ++corner)
                any_inside = pv_swept_contains(&s, x0[0] + ((corner & 1) ? size : 0.0f),
                                               x0[1] + ((corner & 2) ? size : 0.0f),
                                               x0[2] + ((corner & 4) ? size : 0.0f));
            const int may = pv_swept_may_touch(&s, x0[0], x0[1], x0[2], size, margin);
            if (any_inside) {
                EXPECT_EQ(may, 1) << "stroke " << n << " cube " << x0[0] << ", " << x0[1] << ", " << x0[2]
                                  << " size " << size << " margin " << margin;
                ++touched;
            }
            refused += may == 0;
        }
    }
    EXPECT_GT(touched, 2000);
    EXPECT_GT(refused, 500);  // and it is not trivially "always 1"
}

// swept_tip.h documents the margin as growing the cube, and its bounds test grows each axis by
// `margin`, but its distance test adds `margin` to the cube's half diagonal once instead of
// sqrt(3) times, so a point near a corner of the grown cube can be missed. The concrete case: a
// dab of radius 1 at (20, 20, 20); the cube [22, 23)^3 grown by 2 is [20, 25)^3 and holds the inside
// point (20.3, 20.3, 20.3), yet pv_swept_may_touch says 0. Enable once the header grows the
// reach by (half + margin) * sqrt(3).
TEST(SweptTip, MayTouchWithAMarginCoversTheCubeGrownAlongEachAxis) {
    const pv_stroke s = prepared(dab(20.0f, 20.0f, 20.0f, 2.0f));
    ASSERT_TRUE(contains(s, 20.3, 20.3, 20.3));
    EXPECT_EQ(pv_swept_may_touch(&s, 22.0f, 22.0f, 22.0f, 1.0f, 2.0f), 1);
}

// The descent the Tool Executer makes: refuse cubes pv_swept_may_touch rules out, take cubes
// pv_swept_contains_cube holds whole, test voxel centres at the leaves. It must find exactly the
// voxels a scan of every centre finds.
void descend(const pv_stroke& s, uint32_t x, uint32_t y, uint32_t z, uint32_t size,
             std::vector<uint32_t>& out, uint64_t* collapsed) {
    if (!pv_swept_may_touch(&s, float(x), float(y), float(z), float(size), 0.0f)) return;
    const bool whole = size > 1 && pv_swept_contains_cube(&s, float(x), float(y), float(z), float(size));
    if (whole || size == 1) {
        if (whole) ++*collapsed;
        for (uint32_t i = x; i < x + size; ++i)
            for (uint32_t j = y; j < y + size; ++j)
                for (uint32_t k = z; k < z + size; ++k)
                    if (whole || pv_swept_contains(&s, float(i) + 0.5f, float(j) + 0.5f, float(k) + 0.5f))
                        out.push_back((i << 12) | (j << 6) | k);
        return;
    }
    const uint32_t h = size / 2;
    for (uint32_t c = 0; c < 8; ++c)
        descend(s, x + (c & 1) * h, y + ((c >> 1) & 1) * h, z + ((c >> 2) & 1) * h, h, out, collapsed);
}

TEST(SweptTip, ADescentWithMayTouchAndContainsCubeFindsExactlyTheInsideVoxels) {
    std::mt19937 rng(8);
    uint64_t collapsed = 0, total = 0;
    for (int n = 0; n < 60; ++n) {
        pv_stroke given = random_stroke(rng, n % 2 ? PV_TIP_BOX : PV_TIP_ELLIPSOID);
        if (n % 5 == 0) {  // some on voxel centres and half-integer extents, where ties are likeliest
            for (int k = 0; k < 3; ++k) {
                given.p0[k] = std::floor(given.p0[k]) + 0.5f;
                given.p1[k] = std::floor(given.p1[k]) + 0.5f;
                given.extent[k] = std::floor(given.extent[k]) + 1.0f;
            }
        }
        const pv_stroke s = prepared(given);
        std::vector<uint32_t> scan, found;
        for (uint32_t i = 0; i < 64; ++i)
            for (uint32_t j = 0; j < 64; ++j)
                for (uint32_t k = 0; k < 64; ++k)
                    if (pv_swept_contains(&s, float(i) + 0.5f, float(j) + 0.5f, float(k) + 0.5f))
                        scan.push_back((i << 12) | (j << 6) | k);
        descend(s, 0, 0, 0, 64, found, &collapsed);
        std::sort(found.begin(), found.end());
        EXPECT_EQ(found, scan) << "stroke " << n << ": scan " << scan.size() << ", descent " << found.size();
        total += scan.size();
    }
    EXPECT_GT(total, 50000u);
    EXPECT_GT(collapsed, 100u);
}

TEST(SweptTip, ContainsCubeMeansEverySampleOfTheCubeIsInside) {
    std::mt19937 rng(77);
    int whole = 0;
    for (int n = 0; n < 200; ++n) {
        const pv_stroke given = random_stroke(rng, n % 2 ? PV_TIP_BOX : PV_TIP_ELLIPSOID);
        const pv_stroke s = prepared(given);
        const Tip tip(given);
        for (int c = 0; c < 80; ++c) {
            const float size = float(1u << (rng() % 3));
            double p[3];
            random_point_near(rng, tip, p);
            const float x0 = std::floor(float(p[0])), y0 = std::floor(float(p[1])),
                        z0 = std::floor(float(p[2]));
            if (!pv_swept_contains_cube(&s, x0, y0, z0, size)) continue;
            ++whole;
            for (int m = 0; m < 300; ++m) {
                std::uniform_real_distribution<float> in(0.0f, size);
                const float x = x0 + in(rng), y = y0 + in(rng), z = z0 + in(rng);
                EXPECT_TRUE(pv_swept_contains(&s, x, y, z))
                    << "stroke " << n << " cube " << x0 << ", " << y0 << ", " << z0 << " size " << size;
            }
        }
    }
    EXPECT_GT(whole, 200);
}

TEST(SweptTip, SurfaceOfASphereDabIsRadial) {
    const float c[3] = {20.3f, 21.7f, 19.1f};
    const float r = 6.0f;
    const pv_stroke s = prepared(dab(c[0], c[1], c[2], 2.0f * r));
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> off(-2.0f * r, 2.0f * r);
    for (int n = 0; n < 2000; ++n) {
        const float p[3] = {c[0] + off(rng), c[1] + off(rng), c[2] + off(rng)};
        double d[3], len = 0.0;
        for (int k = 0; k < 3; ++k) {
            d[k] = double(p[k]) - c[k];
            len += d[k] * d[k];
        }
        len = std::sqrt(len);
        if (len < 1e-3) continue;
        float distance = 0.0f, normal[3];
        ASSERT_EQ(pv_swept_surface(&s, p[0], p[1], p[2], &distance, normal), 1);
        // Negative inside: distance = |x - c| - r.
        EXPECT_NEAR(distance, len - r, 1e-4) << p[0] << ", " << p[1] << ", " << p[2];
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(normal[k], d[k] / len, 1e-5);
        EXPECT_EQ(distance <= 0.0f, pv_swept_contains(&s, p[0], p[1], p[2]) != 0)
            << "distance " << distance << " at " << p[0] << ", " << p[1] << ", " << p[2];
    }
    float distance = 1.0f, normal[3] = {1, 1, 1};
    EXPECT_EQ(pv_swept_surface(&s, c[0], c[1], c[2], &distance, normal), 0);  // the centre: no normal
    EXPECT_FLOAT_EQ(distance, -r);
    EXPECT_EQ(normal[0], 0.0f);
}

TEST(SweptTip, SurfaceOfACapsuleAndOfACubeDab) {
    // Capsule of radius 3 from (10, 10, 10) to (20, 10, 10): distance to the segment minus 3.
    const pv_stroke capsule = prepared(stroke_at(10, 10, 10, 20, 10, 10, 6));
    float distance, normal[3];
    ASSERT_EQ(pv_swept_surface(&capsule, 15.0f, 14.0f, 10.0f, &distance, normal), 1);
    EXPECT_NEAR(distance, 1.0f, 1e-5);
    EXPECT_NEAR(normal[1], 1.0f, 1e-6);
    ASSERT_EQ(pv_swept_surface(&capsule, 5.0f, 10.0f, 10.0f, &distance, normal), 1);
    EXPECT_NEAR(distance, 2.0f, 1e-5);
    EXPECT_NEAR(normal[0], -1.0f, 1e-6);
    ASSERT_EQ(pv_swept_surface(&capsule, 12.0f, 10.0f, 11.0f, &distance, normal), 1);
    EXPECT_NEAR(distance, -2.0f, 1e-5);
    EXPECT_NEAR(normal[2], 1.0f, 1e-6);
    // Cube of half extent 4: inside, distance = max |d| - 4 along the nearest face's normal.
    pv_stroke b = dab(30, 30, 30, 8);
    b.shape = PV_TIP_BOX;
    const pv_stroke cube = prepared(b);
    ASSERT_EQ(pv_swept_surface(&cube, 31.0f, 29.0f, 33.0f, &distance, normal), 1);
    EXPECT_NEAR(distance, -1.0f, 1e-5);
    EXPECT_NEAR(normal[2], 1.0f, 1e-6);
    ASSERT_EQ(pv_swept_surface(&cube, 37.0f, 38.0f, 30.0f, &distance, normal), 1);  // outside an edge
    EXPECT_NEAR(distance, 5.0f, 1e-5);
    EXPECT_NEAR(normal[0], 0.6f, 1e-6);
    EXPECT_NEAR(normal[1], 0.8f, 1e-6);
}

// ---- prepare_stroke ------------------------------------------------------------------------

std::string error_of(pv_stroke s, WeightMode mode = WeightMode::kScalesTip) {
    try {
        prepare_stroke(s, mode);
    } catch (const StrokeError& e) {
        return e.what();
    }
    return "";
}

TEST(PvQuat, ConvertsFromAndToGlmByName) {
    // glm::quat's constructor takes (w, x, y, z); pv_quat's fields are named. 90 degrees about z:
    // w = cos 45, z = sin 45.
    const float h = std::sqrt(0.5f);
    const pv_quat q = to_pv_quat(glm::quat(h, 0.0f, 0.0f, h));
    EXPECT_EQ(q.x, 0.0f);
    EXPECT_EQ(q.y, 0.0f);
    EXPECT_EQ(q.z, h);
    EXPECT_EQ(q.w, h);
    const pv_quat identity = to_pv_quat(glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
    EXPECT_EQ(identity.w, 1.0f);
    EXPECT_EQ(identity.x, 0.0f);
    const glm::quat back = to_glm_quat(pv_quat{0.1f, 0.2f, 0.3f, 0.9f});
    EXPECT_EQ(back.x, 0.1f);
    EXPECT_EQ(back.y, 0.2f);
    EXPECT_EQ(back.z, 0.3f);
    EXPECT_EQ(back.w, 0.9f);
    // The matrix the tip is turned by: x -> y.
    float m[3][3];
    pv_quat_matrix(&q, m);
    EXPECT_NEAR(m[0][0], 0.0f, 1e-6f);
    EXPECT_NEAR(m[1][0], 1.0f, 1e-6f);
    EXPECT_NEAR(m[2][0], 0.0f, 1e-6f);
}

TEST(PrepareStroke, MakeStrokeDefaults) {
    const pv_stroke s = make_stroke(1, 2, 3, 4, 5, 6, 7);
    EXPECT_EQ(s.p0[0], 1.0f);
    EXPECT_EQ(s.p0[2], 3.0f);
    EXPECT_EQ(s.p1[1], 5.0f);
    EXPECT_EQ(s.p0[3], 0.0f);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(s.extent[k], 7.0f);
    EXPECT_EQ(s.orientation.w, 1.0f);
    EXPECT_EQ(s.orientation.x, 0.0f);
    EXPECT_EQ(s.orientation.y, 0.0f);
    EXPECT_EQ(s.orientation.z, 0.0f);
    for (float c : s.colour) EXPECT_EQ(c, 1.0f);
    EXPECT_EQ(s.weight, 1.0f);
    EXPECT_EQ(s.speed, 0.0f);
    EXPECT_EQ(s.phase, PV_PHASE_MIDDLE);
    EXPECT_EQ(s.shape, PV_TIP_ELLIPSOID);
    EXPECT_EQ(s.depth, 0u);
    EXPECT_EQ(s.params[0], 0.0f);
}

TEST(PrepareStroke, RefusesNonFiniteValuesNamingThem) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    pv_stroke s = stroke_at(nan, 1, 2, 3, 3, 3, 4);
    EXPECT_EQ(error_of(s), "stroke p0 is not finite (nan, 1, 2)");
    s = stroke_at(1, 1, 1, 1, inf, 2, 4);
    EXPECT_EQ(error_of(s), "stroke p1 is not finite (1, inf, 2)");
    s = stroke_at(1, 1, 1, 1, 1, 1, 4);
    s.extent[2] = -inf;
    EXPECT_EQ(error_of(s), "stroke extent is not finite (4, 4, -inf)");
    s = stroke_at(1, 1, 1, 1, 1, 1, 4);
    s.p0[3] = nan;  // unused, but checked
    EXPECT_EQ(error_of(s), "stroke p0 is not finite (1, 1, 1, nan)");
    s = stroke_at(1, 1, 1, 1, 1, 1, 4);
    s.orientation.y = nan;
    EXPECT_EQ(error_of(s), "stroke orientation quaternion (x, y, z, w) is not finite (0, nan, 0, 1)");
    s = stroke_at(1, 1, 1, 1, 1, 1, 4);
    s.colour[3] = inf;
    EXPECT_EQ(error_of(s), "stroke colour is not finite (1, 1, 1, inf)");
    s = stroke_at(1, 1, 1, 1, 1, 1, 4);
    s.weight = nan;
    EXPECT_EQ(error_of(s), "stroke weight is not finite (nan)");
    s = stroke_at(1, 1, 1, 1, 1, 1, 4);
    s.speed = inf;
    EXPECT_EQ(error_of(s), "stroke speed is not finite (inf)");
}

TEST(PrepareStroke, RefusesZeroAndNegativeExtents) {
    pv_stroke s = stroke_at(1, 1, 1, 1, 1, 1, 3);
    s.extent[0] = 0.0f;
    EXPECT_EQ(error_of(s), "stroke extent must be > 0 (got 0, 3, 3)");
    s.extent[0] = 3.0f;
    s.extent[1] = -2.5f;
    EXPECT_EQ(error_of(s), "stroke extent must be > 0 (got 3, -2.5, 3)");
}

TEST(PrepareStroke, RefusesQuaternionsFarFromUnitLength) {
    pv_stroke s = stroke_at(1, 1, 1, 1, 1, 1, 3);
    s.orientation.w = 0.0f;
    EXPECT_EQ(error_of(s).rfind(
                  "stroke orientation quaternion (x, y, z, w) (0, 0, 0, 0) is not near unit length", 0),
              0u)
        << error_of(s);
    s.orientation.w = 0.1f;
    EXPECT_EQ(error_of(s).rfind(
                  "stroke orientation quaternion (x, y, z, w) (0, 0, 0, 0.1) is not near unit length", 0),
              0u)
        << error_of(s);
    s.orientation.w = 2.5f;
    EXPECT_NE(error_of(s), "");
}

TEST(PrepareStroke, RefusesBadDepthAndShape) {
    pv_stroke s = stroke_at(1, 1, 1, 1, 1, 1, 3);
    s.depth = 25;
    EXPECT_EQ(error_of(s), "stroke depth 25 is outside 1..20");
    s.depth = 0;
    EXPECT_EQ(error_of(s), "stroke depth 0 is outside 1..20");
    s.depth = 20;
    EXPECT_EQ(error_of(s), "");
    s.shape = 7;
    EXPECT_EQ(error_of(s), "stroke shape 7 is neither PV_TIP_ELLIPSOID (0) nor PV_TIP_BOX (1)");
}

TEST(PrepareStroke, NormalisesTheQuaternionAndClampsWeightAndColour) {
    pv_stroke s = stroke_at(1, 1, 1, 1, 1, 1, 3);
    s.orientation = pv_quat{1.0f, 1.0f, 1.0f, 1.0f};  // length 2
    s.weight = 1.7f;
    s.colour[0] = 2.0f;
    s.colour[1] = -0.5f;
    prepare_stroke(s, WeightMode::kScalesTip);
    EXPECT_FLOAT_EQ(s.orientation.x, 0.5f);
    EXPECT_FLOAT_EQ(s.orientation.y, 0.5f);
    EXPECT_FLOAT_EQ(s.orientation.z, 0.5f);
    EXPECT_FLOAT_EQ(s.orientation.w, 0.5f);
    EXPECT_EQ(s.weight, 1.0f);
    EXPECT_EQ(s.colour[0], 1.0f);
    EXPECT_EQ(s.colour[1], 0.0f);
    EXPECT_FLOAT_EQ(s.scale[0], 1.5f);

    s = stroke_at(1, 1, 1, 1, 1, 1, 3);
    s.orientation.w = 2.0f;
    s.weight = -1.0f;
    prepare_stroke(s, WeightMode::kScalesTip);
    EXPECT_FLOAT_EQ(s.orientation.w, 1.0f);
    EXPECT_EQ(s.weight, 0.0f);
    EXPECT_EQ(s.scale[3], 0.0f);

    s = stroke_at(1, 1, 1, 1, 1, 1, 3);
    s.weight = 0.5f;
    pv_stroke strength = s;
    prepare_stroke(s, WeightMode::kScalesTip);
    prepare_stroke(strength, WeightMode::kStrength);
    EXPECT_FLOAT_EQ(s.scale[0], 0.75f);        // add/remove: the weight scales the tip
    EXPECT_FLOAT_EQ(strength.scale[0], 1.5f);  // paint/smooth: it does not
    EXPECT_FLOAT_EQ(strength.weight, 0.5f);
}

}  // namespace
}  // namespace pv
