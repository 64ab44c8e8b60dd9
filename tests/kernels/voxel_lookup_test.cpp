// The colour dropper on PoCL: sample_voxel (voxel_lookup.h) and Engine::colour_at against oracles
// that share none of their code — the leaf voxels of a host snapshot (leaf_voxels.h), this file's
// own walk of the snapshot for collapsed blocks, and world points placed by this file's own
// quaternion arithmetic (in doubles) around a painted sphere, a recoloured dab and a filled cube.
#include <algorithm>
#include <climits>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <tuple>

#include "polyvox/interchange/engine.h"
#include "polyvox/interchange/replay.h"
#include "polyvox/voxel_state/content_bounds.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "polyvox/voxel_state/voxel_lookup.h"
#include "support/test_runtime.h"

namespace pv::interchange {
namespace {

// ---- Placement, by hand: p_world = position + R (voxel_size * p_layer) --------------------------

struct Vec {
    double x, y, z;
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec operator*(double s, Vec a) { return {s * a.x, s * a.y, s * a.z}; }
double length(Vec a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }
Vec unit(Vec a) { return (1.0 / length(a)) * a; }
glm::vec3 to_glm(Vec a) { return glm::vec3(float(a.x), float(a.y), float(a.z)); }

// A unit quaternion, scalar first, read from glm::quat by name.
struct HandQuat {
    double w, x, y, z;
};

HandQuat hand_quat(const glm::quat& q) {
    const double n = std::sqrt(double(q.w) * q.w + double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z);
    return {q.w / n, q.x / n, q.y / n, q.z / n};
}

// v + 2 w (q x v) + 2 q x (q x v)
Vec rotate(const HandQuat& q, Vec v) {
    const Vec c{q.y * v.z - q.z * v.y, q.z * v.x - q.x * v.z, q.x * v.y - q.y * v.x};
    const Vec cc{q.y * c.z - q.z * c.y, q.z * c.x - q.x * c.z, q.x * c.y - q.y * c.x};
    return v + 2.0 * q.w * c + 2.0 * cc;
}

struct Placement {
    Vec position;
    HandQuat orientation;
    double voxel_size;
    Vec world(Vec p_layer) const { return position + rotate(orientation, voxel_size * p_layer); }
    Vec layer(Vec p_world) const {
        const HandQuat inverse{orientation.w, -orientation.x, -orientation.y, -orientation.z};
        return (1.0 / voxel_size) * rotate(inverse, p_world - position);
    }
};

// ---- Colours, by hand: RGBA8 with R in the lowest byte ------------------------------------------

// Each colour is given by its bytes, so that the brush's 0..1 floats round to them with no doubt.
struct Bytes {
    uint32_t r, g, b, a;
    glm::vec4 brush() const { return glm::vec4(float(r), float(g), float(b), float(a)) / 255.0f; }
    uint32_t rgba() const { return r | g << 8 | b << 16 | a << 24; }
};

glm::vec4 unpacked(uint32_t rgba) {
    glm::vec4 out;
    for (int k = 0; k < 4; ++k) out[k] = float((rgba >> (8 * k)) & 0xFFu) / 255.0f;
    return out;
}

// ---- The scene ----------------------------------------------------------------------------------

constexpr Bytes kSphereColour{204, 51, 26, 255};
constexpr Bytes kDabColour{26, 77, 229, 255};
constexpr Bytes kCubeColour{51, 230, 102, 255};
constexpr double kSphereRadius = 0.25;  // metres
constexpr double kDabRadius = 0.06;
constexpr uint32_t kSphereDepth = 7;  // 128 voxels of 1 cm a side

// The sphere's layer: turned and offset, so that world and layer axes differ.
const CreateLayer kSphereLayer{
    "sphere", {0.3f, -0.2f, 0.5f}, glm::normalize(glm::quat(0.9f, 0.2f, -0.3f, 0.25f)), 0.01f, kSphereDepth};

Placement placement(const CreateLayer& c) {
    return {{c.position.x, c.position.y, c.position.z}, hand_quat(c.orientation), c.voxel_size};
}

// The sphere's centre: the middle of voxel (64, 64, 64), so no voxel face passes through it.
Vec sphere_centre() { return placement(kSphereLayer).world({64.5, 64.5, 64.5}); }
// Where the dab is, on the sphere's surface.
Vec dab_direction() { return unit({1.0, 0.5, -0.3}); }
Vec dab_centre() { return sphere_centre() + kSphereRadius * dab_direction(); }

void dab(Engine& e, Vec at, double radius, Bytes colour, const char* tool,
         uint32_t shape = PV_TIP_ELLIPSOID) {
    PaintSegment prototype;
    prototype.layer = *e.selected();
    prototype.brush.tool = tool;
    prototype.brush.extent = glm::vec3(float(2.0 * radius));
    prototype.brush.shape = shape;
    prototype.brush.colour = colour.brush();
    for (const PaintSegment& s : stroke_segments({to_glm(at)}, prototype)) {
        const CommandResult r = e.run(s);
        ASSERT_TRUE(r.ok) << r.error;
        ASSERT_EQ(r.segments_applied, 1u);
    }
    ASSERT_FALSE(e.end_stroke().has_value());
}

std::unique_ptr<Engine> make_engine() {
    return std::make_unique<Engine>(test::runtime(),
                                    EngineDesc{.voxel_state = {.capacity_nodes = 1u << 18, .heap_sets = 16},
                                               .memory = {},
                                               .history_bytes = kDefaultHistoryBytes});
}

// A sphere of one colour with a dab of another on its surface, in a turned and offset layer.
std::unique_ptr<Engine> sphere_scene() {
    auto e = make_engine();
    EXPECT_TRUE(e->run(kSphereLayer).ok);
    dab(*e, sphere_centre(), kSphereRadius, kSphereColour, "add");
    dab(*e, dab_centre(), kDabRadius, kDabColour, "paint");
    return e;
}

// A cube layer of 16 voxels of 2 cm a side around the sphere's centre, painted full with a box.
constexpr double kCubeHalf = 0.16;
CreateLayer cube_layer() {
    const Vec corner = sphere_centre() - Vec{kCubeHalf, kCubeHalf, kCubeHalf};
    return CreateLayer{"cube", to_glm(corner), {1, 0, 0, 0}, 0.02f, 4};
}

void add_cube(Engine& e) {
    ASSERT_TRUE(e.run(cube_layer()).ok);
    dab(e, sphere_centre(), kCubeHalf + 0.04, kCubeColour, "add", PV_TIP_BOX);
}

// ---- The snapshot oracle ------------------------------------------------------------------------

using Key = std::tuple<int, int, int>;

std::map<Key, uint32_t> filled_voxels(Engine& e, SvoId svo) {
    std::map<Key, uint32_t> out;
    for (const LeafVoxel& v : leaf_voxels(e.state().snapshot(), e.state().root(svo), e.state().depth(svo)))
        out[{int(v.i), int(v.j), int(v.k)}] = v.rgba;
    return out;
}

void expect_matches(const std::optional<VoxelSample>& s, const std::map<Key, uint32_t>& oracle,
                    glm::ivec3 v) {
    ASSERT_TRUE(s.has_value()) << v.x << " " << v.y << " " << v.z;
    const auto found = oracle.find({v.x, v.y, v.z});
    ASSERT_EQ(s->filled, found != oracle.end()) << v.x << " " << v.y << " " << v.z;
    if (!s->filled) return;
    EXPECT_EQ(s->rgba, found->second) << v.x << " " << v.y << " " << v.z;
    EXPECT_EQ(s->colour, unpacked(found->second));
}

// SOLID nodes above the leaf level, found by this file's own walk of the snapshot.
struct Block {
    uint32_t node, level;
    glm::ivec3 origin;
    int size;
    uint32_t rgba;
};

void collapsed_blocks(const VoxelStateSnapshot& s, uint32_t n, uint32_t level, uint32_t depth,
                      glm::ivec3 origin, std::vector<Block>& out) {
    const pv_node& node = s.nodes.at(n);
    const int size = 1 << (depth - level);
    if (node.meta == PV_META_SOLID && level < depth)
        out.push_back({n, level, origin, size, node.attr[PV_ATTR_COLOUR]});
    for (int c = 0; c < 8; ++c)
        if (node.child[c] != PV_NONE)
            collapsed_blocks(s, node.child[c], level + 1, depth,
                             origin + (size / 2) * glm::ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1), out);
}

// ---- sample_voxel -------------------------------------------------------------------------------

TEST(VoxelLookup, SampleVoxelAgreesWithTheSnapshotsLeafVoxels) {
    auto engine = sphere_scene();
    Engine& e = *engine;
    const SvoId svo = e.layers().front().svo;
    const std::map<Key, uint32_t> oracle = filled_voxels(e, svo);
    size_t sphere = 0, recoloured = 0;
    for (const auto& [key, rgba] : oracle) {
        sphere += rgba == kSphereColour.rgba();
        recoloured += rgba == kDabColour.rgba();
    }
    ASSERT_GT(sphere, 10000u);
    ASSERT_GT(recoloured, 100u);
    EXPECT_EQ(sphere + recoloured, oracle.size()) << "only the two colours were painted";

    // Lines through the centre on every axis, random voxels anywhere, and random filled ones.
    std::vector<glm::ivec3> queries;
    for (int t = 0; t < 128; ++t)
        for (const glm::ivec3 v : {glm::ivec3(t, 64, 64), glm::ivec3(64, t, 64), glm::ivec3(64, 64, t)})
            queries.push_back(v);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> any(0, 127);
    for (int n = 0; n < 1500; ++n) queries.push_back({any(rng), any(rng), any(rng)});
    std::vector<Key> filled;
    for (const auto& [key, rgba] : oracle) filled.push_back(key);
    std::uniform_int_distribution<size_t> pick(0, filled.size() - 1);
    for (int n = 0; n < 800; ++n) {
        const auto [i, j, k] = filled[pick(rng)];
        queries.push_back({i, j, k});
    }
    // Every recoloured voxel, so the second colour is checked wherever it is.
    for (const auto& [key, rgba] : oracle)
        if (rgba == kDabColour.rgba())
            queries.push_back({std::get<0>(key), std::get<1>(key), std::get<2>(key)});

    for (const glm::ivec3 v : queries) expect_matches(sample_voxel(e.state(), svo, v), oracle, v);
    const std::vector<std::optional<VoxelSample>> batch = sample_voxels(e.state(), svo, queries);
    ASSERT_EQ(batch.size(), queries.size());
    for (size_t q = 0; q < queries.size(); ++q) expect_matches(batch[q], oracle, queries[q]);
}

TEST(VoxelLookup, ACollapsedBlockAnswersForEveryVoxelInsideIt) {
    auto engine = sphere_scene();
    Engine& e = *engine;
    const SvoId svo = e.layers().front().svo;
    std::vector<Block> blocks;
    collapsed_blocks(e.state().snapshot(), e.state().root(svo), 0, kSphereDepth, glm::ivec3(0), blocks);
    ASSERT_FALSE(blocks.empty()) << "the sphere's interior should hold collapsed SOLID nodes";
    std::sort(blocks.begin(), blocks.end(), [](const Block& a, const Block& b) { return a.size > b.size; });
    ASSERT_GE(blocks.front().size, 8) << "the sphere's interior should collapse to blocks of 8^3 or more";
    for (size_t b = 0; b < std::min<size_t>(blocks.size(), 3); ++b) {
        const Block& block = blocks[b];
        for (int i = 0; i < block.size; ++i)
            for (int j = 0; j < block.size; ++j)
                for (int k = 0; k < block.size; ++k) {
                    const glm::ivec3 v = block.origin + glm::ivec3(i, j, k);
                    const std::optional<VoxelSample> s = sample_voxel(e.state(), svo, v);
                    ASSERT_TRUE(s && s->filled) << v.x << " " << v.y << " " << v.z;
                    EXPECT_EQ(s->rgba, block.rgba);
                    EXPECT_EQ(s->node, block.node);
                    EXPECT_EQ(s->level, block.level);
                }
    }

    // A layer painted full: its root is one SOLID node, which answers for all 16^3 voxels.
    add_cube(e);
    const SvoId cube = e.layers().back().svo;
    const VoxelStateSnapshot snap = e.state().snapshot();
    const pv_node& root = snap.nodes.at(e.state().root(cube));
    ASSERT_EQ(root.meta, PV_META_SOLID);
    for (uint32_t c : root.child) ASSERT_EQ(c, PV_NONE);
    for (int i = 0; i < 16; ++i)
        for (int j = 0; j < 16; ++j)
            for (int k = 0; k < 16; ++k) {
                const std::optional<VoxelSample> s = sample_voxel(e.state(), cube, {i, j, k});
                ASSERT_TRUE(s && s->filled) << i << " " << j << " " << k;
                EXPECT_EQ(s->rgba, kCubeColour.rgba());
                EXPECT_EQ(s->colour, unpacked(kCubeColour.rgba()));
                EXPECT_EQ(s->level, 0u);
                EXPECT_EQ(s->node, e.state().root(cube));
            }
}

TEST(VoxelLookup, IndicesOutsideTheSvoGiveNothing) {
    auto engine = sphere_scene();
    Engine& e = *engine;
    const SvoId svo = e.layers().front().svo;
    const std::vector<glm::ivec3> outside{
        {-1, 0, 0},  {0, -1, 0},    {0, 0, -1},      {128, 0, 0},     {0, 128, 0},
        {0, 0, 128}, {64, 64, 200}, {INT_MIN, 0, 0}, {0, INT_MAX, 0}, {INT_MAX, INT_MAX, INT_MAX}};
    for (const glm::ivec3 v : outside) EXPECT_FALSE(sample_voxel(e.state(), svo, v).has_value()) << v.x;
    // The corners are inside (and empty); in a batch, each answer stays in its place.
    const std::vector<glm::ivec3> mixed{
        {0, 0, 0}, {-1, 0, 0}, {64, 64, 64}, {127, 127, 127}, {128, 127, 127}};
    const std::vector<std::optional<VoxelSample>> s = sample_voxels(e.state(), svo, mixed);
    ASSERT_EQ(s.size(), mixed.size());
    EXPECT_TRUE(s[0] && !s[0]->filled);
    EXPECT_FALSE(s[1]);
    EXPECT_TRUE(s[2] && s[2]->filled && s[2]->rgba == kSphereColour.rgba());
    EXPECT_TRUE(s[3] && !s[3]->filled);
    EXPECT_FALSE(s[4]);
    EXPECT_THROW(sample_voxel(e.state(), SvoId{}, {0, 0, 0}), std::invalid_argument);
    EXPECT_THROW(sample_voxel(e.state(), SvoId{svo.slot + 1}, {0, 0, 0}), std::invalid_argument);
}

// ---- Engine::colour_at --------------------------------------------------------------------------

TEST(ColourDropper, PointsInsideOutsideAndOnTheDab) {
    auto engine = sphere_scene();
    Engine& e = *engine;
    const LayerId sphere = e.layers().front().id;
    const Placement layer = placement(kSphereLayer);
    const Vec c = sphere_centre();

    const std::optional<DroppedColour> centre = e.colour_at(to_glm(c));
    ASSERT_TRUE(centre);
    EXPECT_EQ(centre->layer, sphere);
    EXPECT_EQ(centre->voxel, glm::ivec3(64));
    EXPECT_EQ(centre->rgba, kSphereColour.rgba());
    EXPECT_EQ(centre->colour, unpacked(kSphereColour.rgba()));

    // 5 cm from the dab's centre (its radius is 6 cm), 20 cm from the sphere's: the dab's colour.
    const std::optional<DroppedColour> on_dab = e.colour_at(to_glm(c + 0.2 * dab_direction()));
    ASSERT_TRUE(on_dab);
    EXPECT_EQ(on_dab->rgba, kDabColour.rgba());
    EXPECT_EQ(on_dab->colour, unpacked(kDabColour.rgba()));
    // The same depth on the far side: the sphere's.
    const std::optional<DroppedColour> far_side = e.colour_at(to_glm(c - 0.2 * dab_direction()));
    ASSERT_TRUE(far_side);
    EXPECT_EQ(far_side->rgba, kSphereColour.rgba());

    // Half a metre out along the layer's x axis is still inside the layer's cube, but empty; so
    // is a metre out in the dab's direction (or it is past the cube); ten metres up is far past.
    const Vec half_metre_out = layer.world({64.5 + 50.0, 64.5, 64.5});
    ASSERT_NEAR(length(half_metre_out - c), 0.5, 1e-6);
    EXPECT_FALSE(e.colour_at(to_glm(half_metre_out)));
    EXPECT_FALSE(e.colour_at(to_glm(c + 1.0 * dab_direction())));
    EXPECT_FALSE(e.colour_at(to_glm(c + Vec{0, 10, 0})));

    const float nan = std::nanf("");
    EXPECT_FALSE(e.colour_at({nan, 0, 0}));
    EXPECT_FALSE(e.colour_at({INFINITY, 0, 0}));
    EXPECT_FALSE(e.colour_at({1e30f, -1e30f, 1e30f}));
    auto empty = make_engine();
    EXPECT_FALSE(empty->colour_at(to_glm(c)));
}

// The oracle's answer for a point in layer coordinates: the voxel holding it when filled, else
// the filled one of its 26 neighbours nearest the point, within half a voxel. `clear` is false
// when the point is too close to a voxel face, the reach or a tie for float and double to agree.
struct Expected {
    std::optional<Key> voxel;
    bool clear = true;
};

Expected expected_at(const std::map<Key, uint32_t>& oracle, Vec p) {
    Expected out;
    constexpr double kMargin = 1e-3;
    for (double x : {p.x, p.y, p.z})
        if (std::abs(x - std::round(x)) < kMargin) out.clear = false;
    const int bi = int(std::floor(p.x)), bj = int(std::floor(p.y)), bk = int(std::floor(p.z));
    if (oracle.count({bi, bj, bk})) {
        out.voxel = Key{bi, bj, bk};
        return out;
    }
    double best = INFINITY, second = INFINITY;
    for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj)
            for (int dk = -1; dk <= 1; ++dk) {
                const Key v{bi + di, bj + dj, bk + dk};
                if (!oracle.count(v)) continue;
                const Vec lo{double(bi + di), double(bj + dj), double(bk + dk)};
                const Vec nearest{std::clamp(p.x, lo.x, lo.x + 1), std::clamp(p.y, lo.y, lo.y + 1),
                                  std::clamp(p.z, lo.z, lo.z + 1)};
                const double d = length(p - nearest);
                if (std::abs(d - 0.5) < kMargin) out.clear = false;
                if (d > 0.5) continue;
                if (d < best) {
                    second = best;
                    best = d;
                    out.voxel = v;
                } else if (d < second) {
                    second = d;
                }
            }
    if (second - best < kMargin) out.clear = false;
    return out;
}

TEST(ColourDropper, PointsJustOutsideTheSurfaceTakeTheNearestFilledVoxel) {
    auto engine = sphere_scene();
    Engine& e = *engine;
    const LayerId sphere = e.layers().front().id;
    const std::map<Key, uint32_t> oracle = filled_voxels(e, e.layers().front().svo);
    const Placement layer = placement(kSphereLayer);

    // A filled voxel whose +x neighbour is empty: a point 0.3 voxels past its face gets it.
    int faces = 0;
    for (const auto& [key, rgba] : oracle) {
        const auto [i, j, k] = key;
        if (oracle.count({i + 1, j, k}) || faces >= 40) continue;
        const Vec near = layer.world({i + 1.3, j + 0.5, k + 0.5});
        const Expected want = expected_at(oracle, layer.layer(near));
        ASSERT_TRUE(want.voxel && *want.voxel == key);
        const std::optional<DroppedColour> got = e.colour_at(to_glm(near));
        ASSERT_TRUE(got) << i << " " << j << " " << k;
        EXPECT_EQ(got->voxel, glm::ivec3(i, j, k));
        EXPECT_EQ(got->rgba, rgba);
        EXPECT_EQ(got->layer, sphere);
        ++faces;
    }
    ASSERT_EQ(faces, 40);

    // Random points on shells around the surface, from inside it to a voxel beyond it.
    std::mt19937 rng(11);
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> shell(kSphereRadius - 0.01, kSphereRadius + 0.012);
    const Vec c = sphere_centre();
    int inside = 0, neighbour = 0, nothing = 0;
    for (int n = 0; n < 600; ++n) {
        const Vec world = c + shell(rng) * unit({gauss(rng), gauss(rng), gauss(rng)});
        const Vec p = layer.layer(world);
        const Expected want = expected_at(oracle, p);
        if (!want.clear) continue;
        const std::optional<DroppedColour> got = e.colour_at(to_glm(world));
        ASSERT_EQ(got.has_value(), want.voxel.has_value()) << p.x << " " << p.y << " " << p.z;
        if (!want.voxel) {
            ++nothing;
            continue;
        }
        const auto [i, j, k] = *want.voxel;
        EXPECT_EQ(got->voxel, glm::ivec3(i, j, k)) << p.x << " " << p.y << " " << p.z;
        EXPECT_EQ(got->rgba, oracle.at(*want.voxel));
        (glm::ivec3(glm::floor(glm::dvec3(p.x, p.y, p.z))) == glm::ivec3(i, j, k) ? inside : neighbour) += 1;
    }
    EXPECT_GT(inside, 50);
    EXPECT_GT(neighbour, 20);
    EXPECT_GT(nothing, 20);
}

TEST(ColourDropper, TheSelectedLayerFirstThenTheOthersAndNeverAHiddenOne) {
    auto engine = sphere_scene();
    Engine& e = *engine;
    add_cube(e);
    const LayerId sphere = e.layers().front().id, cube = e.layers().back().id;
    ASSERT_EQ(e.selected(), cube);
    const glm::vec3 centre = to_glm(sphere_centre());

    auto at = [&](glm::vec3 p) { return e.colour_at(p); };
    ASSERT_TRUE(at(centre));
    EXPECT_EQ(at(centre)->layer, cube);
    EXPECT_EQ(at(centre)->rgba, kCubeColour.rgba());
    ASSERT_TRUE(e.run(SelectLayer{sphere}).ok);
    ASSERT_TRUE(at(centre));
    EXPECT_EQ(at(centre)->layer, sphere);
    EXPECT_EQ(at(centre)->rgba, kSphereColour.rgba());

    // In the cube's corner, more than half a voxel outside the sphere: the selected sphere has
    // nothing there, so the cube answers.
    const Vec corner_offset{0.155, 0.155, 0.155};
    ASSERT_GT(length(corner_offset), kSphereRadius + 0.0087 + 0.005 + 0.001);
    const glm::vec3 corner = to_glm(sphere_centre() + corner_offset);
    ASSERT_TRUE(at(corner));
    EXPECT_EQ(at(corner)->layer, cube);

    ASSERT_TRUE(e.run(SetLayerVisible{sphere, false}).ok);
    ASSERT_TRUE(at(centre));
    EXPECT_EQ(at(centre)->layer, cube);
    ASSERT_TRUE(e.run(SetLayerVisible{cube, false}).ok);
    EXPECT_FALSE(at(centre));
    ASSERT_TRUE(e.run(SetLayerVisible{sphere, true}).ok);
    ASSERT_TRUE(at(centre));
    EXPECT_EQ(at(centre)->layer, sphere);
}

// ---- content_bounds (what F frames) --------------------------------------------------------

TEST(ContentBounds, HoldsEveryPaintedVoxelWithinOneCellOfTheLevelItStopsAt) {
    auto e = sphere_scene();
    const Layer& l = e->layers().front();
    const uint32_t depth = e->state().depth(l.svo);
    // The exact box, from the leaf voxels of a snapshot.
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const auto& [key, rgba] : filled_voxels(*e, l.svo)) {
        const glm::vec3 v(float(std::get<0>(key)), float(std::get<1>(key)), float(std::get<2>(key)));
        lo = glm::min(lo, v);
        hi = glm::max(hi, v + 1.0f);
    }
    const auto box = content_bounds(e->state(), l.svo);
    ASSERT_TRUE(box.has_value());
    // It descends at most kContentBoundsLevels levels: its cells are at least this coarse.
    const float cell =
        float(1u << (depth > uint32_t(kContentBoundsLevels) ? depth - kContentBoundsLevels : 0u));
    for (int a = 0; a < 3; ++a) {
        EXPECT_LE(box->min[a], lo[a]) << "axis " << a;
        EXPECT_GE(box->max[a], hi[a]) << "axis " << a;
        EXPECT_GT(box->min[a], lo[a] - cell) << "axis " << a << ": coarser than one cell";
        EXPECT_LT(box->max[a], hi[a] + cell) << "axis " << a << ": coarser than one cell";
    }
}

TEST(ContentBounds, AnEmptyLayerHasNoBox) {
    auto e = make_engine();
    ASSERT_TRUE(e->run(kSphereLayer).ok);
    EXPECT_FALSE(content_bounds(e->state(), e->layers().front().svo).has_value());
}

}  // namespace
}  // namespace pv::interchange
