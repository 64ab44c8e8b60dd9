// Issue 14 ("painted wrong"): a non-spherical tip must land turned as the artist held it, in any
// layer and in every mirror copy. Strokes go through the real Engine (layer_stroke, the Tool
// Executer on PoCL); the painted leaf voxels are then taken back to the world and measured with
// this file's own arithmetic: its own quaternion rotation, written from components, its own
// reflection and a Jacobi eigen solver. Expected directions are stated analytically ("90 degrees
// about z maps x to y"), never computed by the code under test (layer.cpp, layer_stroke.cpp, GLM).
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "polyvox/interchange/engine.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "support/test_runtime.h"

namespace pv::interchange {
namespace {

using V3 = std::array<double, 3>;

V3 add(V3 a, V3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 sub(V3 a, V3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 mul(double s, V3 a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(V3 a, V3 b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 unit(V3 a) { return mul(1.0 / std::sqrt(dot(a, a)), a); }

// A rotation as the test states it: `degrees` about `axis` (right-handed).
struct Turn {
    double w, x, y, z;
};

Turn turn(double degrees, V3 axis) {
    const double half = 0.5 * degrees * 3.14159265358979323846 / 180.0;
    const V3 a = unit(axis);
    return {std::cos(half), std::sin(half) * a[0], std::sin(half) * a[1], std::sin(half) * a[2]};
}

// v' = v + 2 w (q x v) + 2 q x (q x v), q = (x, y, z).
V3 rotate(const Turn& t, V3 v) {
    const V3 q{t.x, t.y, t.z};
    const V3 qv = cross(q, v);
    return add(add(v, mul(2.0 * t.w, qv)), mul(2.0, cross(q, qv)));
}

// The test's rotation as the Engine takes it. glm::quat's constructor is (w, x, y, z); the
// components are set by name so that neither that order nor GLM's memory layout matters here.
glm::quat to_glm(const Turn& t) {
    glm::quat q;
    q.w = float(t.w);
    q.x = float(t.x);
    q.y = float(t.y);
    q.z = float(t.z);
    return q;
}

glm::vec3 to_glm(V3 v) { return {float(v[0]), float(v[1]), float(v[2])}; }

// Eigenvectors of a symmetric 3x3 matrix by cyclic Jacobi rotations; returns the unit eigenvector
// of the largest eigenvalue.
V3 principal_axis(double a[3][3]) {
    double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int sweep = 0; sweep < 50; ++sweep) {
        const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        if (off < 1e-30) break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (std::fabs(a[p][q]) < 1e-300) continue;
                const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                const double t =
                    (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
                for (int k = 0; k < 3; ++k) {  // a = a J (columns p, q)
                    const double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 3; ++k) {  // a = J^T a (rows p, q)
                    const double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 3; ++k) {  // v = v J
                    const double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
    }
    int best = 0;
    for (int k = 1; k < 3; ++k)
        if (a[k][k] > a[best][best]) best = k;
    return unit({v[0][best], v[1][best], v[2][best]});
}

// A layer as the test placed it: p_world = position + rotation (voxel_size p_layer).
struct Placement {
    V3 position;
    Turn rotation;
    double voxel_size;
    uint32_t depth;
};

// The world centres of the painted leaf voxels, optionally only those with `keep(i, j, k)`.
template <typename Keep>
std::vector<V3> world_centres(Engine& engine, LayerId id, const Placement& p, Keep keep) {
    const Layer& layer = *engine.layer(id);
    std::vector<V3> out;
    for (const LeafVoxel& v : leaf_voxels(engine.state().snapshot(), engine.state().root(layer.svo),
                                          engine.state().depth(layer.svo))) {
        if (!keep(v.i, v.j, v.k)) continue;
        const V3 local{(v.i + 0.5) * p.voxel_size, (v.j + 0.5) * p.voxel_size, (v.k + 0.5) * p.voxel_size};
        out.push_back(add(p.position, rotate(p.rotation, local)));
    }
    return out;
}

std::vector<V3> world_centres(Engine& engine, LayerId id, const Placement& p) {
    return world_centres(engine, id, p, [](uint32_t, uint32_t, uint32_t) { return true; });
}

// What the voxels should be: a box or an ellipsoid of full extents `extent` along the world
// directions `axes` (unit, orthogonal), centred on `centre`.
struct Intended {
    V3 centre;
    std::array<V3, 3> axes;
    V3 extent;
    bool box;
};

// The voxels form the intended tip: all inside it, about its volume, spread along its own axes
// as its extents say, with their principal axis along its longest axis.
void expect_tip(const std::vector<V3>& centres, const Intended& tip, double voxel, const std::string& what) {
    SCOPED_TRACE(what);
    ASSERT_GT(centres.size(), 50u);
    V3 mean{0, 0, 0};
    for (const V3& c : centres) mean = add(mean, c);
    mean = mul(1.0 / double(centres.size()), mean);
    double cov[3][3] = {};
    V3 lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
    size_t outside = 0;
    for (const V3& c : centres) {
        const V3 d = sub(c, mean);
        for (int r = 0; r < 3; ++r)
            for (int s = 0; s < 3; ++s) cov[r][s] += d[r] * d[s];
        const V3 rel = sub(c, tip.centre);
        double norm = 0.0;
        for (int k = 0; k < 3; ++k) {
            const double u = dot(rel, tip.axes[k]);
            lo[k] = std::min(lo[k], u);
            hi[k] = std::max(hi[k], u);
            const double scaled = std::fabs(u) / (0.5 * tip.extent[k]);
            norm = tip.box ? std::max(norm, scaled) : norm + scaled * scaled;
        }
        if (norm > 1.0 + 1e-3) ++outside;
    }
    EXPECT_EQ(outside, 0u) << "voxel centres outside the intended tip";
    EXPECT_LT(std::sqrt(dot(sub(mean, tip.centre), sub(mean, tip.centre))), voxel)
        << "the tip's centre moved";
    const double volume = tip.extent[0] * tip.extent[1] * tip.extent[2] * (tip.box ? 1.0 : 3.14159265 / 6.0);
    const double expected = volume / (voxel * voxel * voxel);
    EXPECT_GT(double(centres.size()), 0.8 * expected);
    EXPECT_LT(double(centres.size()), 1.2 * expected);
    for (int k = 0; k < 3; ++k) {
        // Centres lie inside, so they spread at most the extent, and at least the extent less the
        // voxels' diagonal on either side.
        EXPECT_LE(hi[k] - lo[k], tip.extent[k] + 1e-6) << "along the tip's axis " << k;
        EXPECT_GE(hi[k] - lo[k], tip.extent[k] - 2.0 * std::sqrt(3.0) * voxel)
            << "along the tip's axis " << k;
    }
    int longest = 0;
    for (int k = 1; k < 3; ++k)
        if (tip.extent[k] > tip.extent[longest]) longest = k;
    const V3 axis = principal_axis(cov);
    EXPECT_GT(std::fabs(dot(axis, tip.axes[longest])), 0.995)
        << "principal axis (" << axis[0] << ", " << axis[1] << ", " << axis[2] << "), intended ("
        << tip.axes[longest][0] << ", " << tip.axes[longest][1] << ", " << tip.axes[longest][2] << ")";
}

Engine small_engine() {
    return Engine(
        test::runtime(),
        {.voxel_state = {.capacity_nodes = 1u << 18}, .memory = {}, .history_bytes = kDefaultHistoryBytes});
}

LayerId make_layer(Engine& engine, const Placement& p) {
    const CommandResult r = engine.run(
        CreateLayer{"layer", to_glm(p.position), to_glm(p.rotation), float(p.voxel_size), p.depth});
    EXPECT_TRUE(r.ok) << r.error;
    return engine.layers().back().id;
}

CommandResult dab(Engine& engine, LayerId layer, V3 at, V3 extent, uint32_t shape, const Turn& orientation) {
    PaintSegment s;
    s.layer = layer;
    s.brush.extent = to_glm(extent);
    s.brush.shape = shape;
    s.p0 = s.p1 = to_glm(at);
    s.orientation = to_glm(orientation);
    s.phase = PV_PHASE_BEGIN;
    return engine.run(s);
}

const V3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

TEST(TipOrientation, TheTestsOwnMathIsRight) {
    // 90 degrees about z maps x to y; 120 degrees about (1, 1, 1) maps x to y and y to z.
    const V3 a = rotate(turn(90, kZ), kX), b = rotate(turn(120, {1, 1, 1}), kY);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(a[k], kY[k], 1e-12);
        EXPECT_NEAR(b[k], kZ[k], 1e-12);
    }
    // diag(1, 9, 4) conjugated by that 120 degree turn has its largest eigenvector along the
    // image of y, which is z.
    const Turn t = turn(120, {1, 1, 1});
    const V3 e[3] = {rotate(t, kX), rotate(t, kY), rotate(t, kZ)};
    const double lambda[3] = {1, 9, 4};
    double m[3][3] = {};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) m[r][c] += lambda[k] * e[k][r] * e[k][c];
    EXPECT_NEAR(std::fabs(dot(principal_axis(m), kZ)), 1.0, 1e-9);
}

TEST(TipOrientation, IssueExampleABoxTurnedAboutZHasItsLongAxisAlongTheLayersJ) {
    // 0.20 x 0.04 x 0.06 m, turned 90 degrees about z: its x axis (the long one) maps to y, y to
    // -x, z stays. In an unrotated layer that is the layer's j axis.
    Engine engine = small_engine();
    const Placement layer{{0, 0, 0}, {1, 0, 0, 0}, 0.005, 7};
    const LayerId id = make_layer(engine, layer);
    const V3 at{0.32, 0.32, 0.32}, extent{0.20, 0.04, 0.06};
    const CommandResult r = dab(engine, id, at, extent, PV_TIP_BOX, turn(90, kZ));
    ASSERT_TRUE(r.ok) << r.error;
    const Layer& l = *engine.layer(id);
    uint32_t lo[3] = {~0u, ~0u, ~0u}, hi[3] = {0, 0, 0};
    for (const LeafVoxel& v : leaf_voxels(engine.state().snapshot(), engine.state().root(l.svo), 7)) {
        const uint32_t ijk[3] = {v.i, v.j, v.k};
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], ijk[k]), hi[k] = std::max(hi[k], ijk[k]);
    }
    // 0.20 m = 40 voxels along j, 0.04 m = 8 along i, 0.06 m = 12 along k.
    EXPECT_NEAR(double(hi[1] - lo[1] + 1), 40.0, 1.0) << "the long axis should run along j";
    EXPECT_NEAR(double(hi[0] - lo[0] + 1), 8.0, 1.0);
    EXPECT_NEAR(double(hi[2] - lo[2] + 1), 12.0, 1.0);
    expect_tip(world_centres(engine, id, layer), {at, {kY, mul(-1, kX), kZ}, extent, true}, layer.voxel_size,
               "box turned 90 about z");
}

TEST(TipOrientation, ARotatedTipInAnUnrotatedLayer) {
    Engine engine = small_engine();
    const Placement layer{{-0.1, 0.05, 0.0}, {1, 0, 0, 0}, 0.005, 7};
    const LayerId id = make_layer(engine, layer);
    // 90 degrees about x: x stays, y -> z, z -> -y.
    const V3 box_at{0.10, 0.20, 0.30}, box_extent{0.04, 0.18, 0.07};
    ASSERT_TRUE(dab(engine, id, box_at, box_extent, PV_TIP_BOX, turn(90, kX)).ok);
    expect_tip(world_centres(engine, id, layer, [](uint32_t, uint32_t j, uint32_t) { return j < 64; }),
               {box_at, {kX, kZ, mul(-1, kY)}, box_extent, true}, layer.voxel_size, "box turned 90 about x");
    // An arbitrary turn of an ellipsoid, far enough from the box not to touch it.
    const Turn q = turn(40, {1, 2, 3});
    const V3 at{0.30, 0.50, 0.30}, extent{0.17, 0.05, 0.09};
    ASSERT_TRUE(dab(engine, id, at, extent, PV_TIP_ELLIPSOID, q).ok);
    expect_tip(world_centres(engine, id, layer, [](uint32_t, uint32_t j, uint32_t) { return j >= 64; }),
               {at, {rotate(q, kX), rotate(q, kY), rotate(q, kZ)}, extent, false}, layer.voxel_size,
               "ellipsoid turned 40 about (1, 2, 3)");
}

TEST(TipOrientation, AnUnrotatedTipInARotatedLayer) {
    // The layer turned 90 degrees about y: the tip (identity in the world) must keep its long axis
    // along world x, which is the layer's k axis reversed (90 about y maps z to x).
    Engine engine = small_engine();
    const Placement layer{{0.0, 0.0, 0.64}, turn(90, kY), 0.005, 7};
    const LayerId id = make_layer(engine, layer);
    const V3 at = add(layer.position, rotate(layer.rotation, {0.32, 0.32, 0.32}));
    const V3 extent{0.20, 0.04, 0.06};
    ASSERT_TRUE(dab(engine, id, at, extent, PV_TIP_BOX, {1, 0, 0, 0}).ok);
    expect_tip(world_centres(engine, id, layer), {at, {kX, kY, kZ}, extent, true}, layer.voxel_size,
               "box in a layer turned 90 about y");

    // An arbitrarily turned layer and an arbitrarily turned ellipsoid.
    Engine other = small_engine();
    const Placement turned{{0.2, -0.1, 0.3}, turn(-65, {0.3, -1, 0.6}), 0.005, 7};
    const LayerId t = make_layer(other, turned);
    const V3 centre = add(turned.position, rotate(turned.rotation, {0.32, 0.32, 0.32}));
    const Turn q = turn(25, {-2, 1, 0.5});
    const V3 e{0.05, 0.19, 0.08};
    ASSERT_TRUE(dab(other, t, centre, e, PV_TIP_ELLIPSOID, q).ok);
    expect_tip(world_centres(other, t, turned),
               {centre, {rotate(q, kX), rotate(q, kY), rotate(q, kZ)}, e, false}, turned.voxel_size,
               "ellipsoid in an arbitrarily turned layer");
}

// p reflected across the plane through `point` with unit normal `n`; a direction reflected.
V3 reflect_point(V3 p, V3 point, V3 n) { return sub(p, mul(2.0 * dot(sub(p, point), n), n)); }
V3 reflect_direction(V3 d, V3 n) { return sub(d, mul(2.0 * dot(d, n), n)); }

TEST(TipOrientation, AMirrorCopyIsTheReflectionOfTheTip) {
    for (const Placement& layer : {Placement{{0, 0, 0}, {1, 0, 0, 0}, 0.005, 7},
                                   Placement{{0.1, 0.2, -0.3}, turn(50, {1, -1, 2}), 0.005, 7}}) {
        SCOPED_TRACE(layer.rotation.w == 1 ? "unrotated layer" : "rotated layer");
        Engine engine = small_engine();
        const LayerId id = make_layer(engine, layer);
        // The plane i = 64 of the layer, in the world.
        ASSERT_TRUE(engine.run(SetMirror{id, MirrorPlane{{64, 0, 0}, {1, 0, 0}}}).ok);
        const V3 plane_point = add(layer.position, rotate(layer.rotation, {64 * layer.voxel_size, 0, 0}));
        const V3 plane_normal = rotate(layer.rotation, kX);
        // A box turned 30 degrees about the layer's k axis (then with the layer), left of the plane.
        const Turn q = turn(30, rotate(layer.rotation, kZ));
        const V3 at = add(layer.position, rotate(layer.rotation, {0.16, 0.32, 0.32}));
        const V3 extent{0.20, 0.04, 0.06};
        const CommandResult r = dab(engine, id, at, extent, PV_TIP_BOX, q);
        ASSERT_TRUE(r.ok) << r.error;
        EXPECT_EQ(r.segments_applied, 2u);
        const std::array<V3, 3> axes{rotate(q, kX), rotate(q, kY), rotate(q, kZ)};
        expect_tip(world_centres(engine, id, layer, [](uint32_t i, uint32_t, uint32_t) { return i < 64; }),
                   {at, axes, extent, true}, layer.voxel_size, "the stroke itself");
        const Intended mirrored{
            reflect_point(at, plane_point, plane_normal),
            {reflect_direction(axes[0], plane_normal), reflect_direction(axes[1], plane_normal),
             reflect_direction(axes[2], plane_normal)},
            extent,
            true};
        expect_tip(world_centres(engine, id, layer, [](uint32_t i, uint32_t, uint32_t) { return i >= 64; }),
                   mirrored, layer.voxel_size, "its mirror copy");
    }
}

}  // namespace
}  // namespace pv::interchange
