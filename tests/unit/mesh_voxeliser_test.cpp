// The direct voxeliser (src/interchange/mesh_import_voxeliser.cpp) against analytic expectations:
// a box's voxels counted by hand, rotated boxes voxel by voxel against a point-in-box test, a
// ball's volume against 4/3 pi r^3, a tree whose size follows the surface, not the volume; the
// fill rules on overlapping and nested boxes counted by hand; open edges counted by hand; a
// vertex-coloured cube's colours and nodes; and a ball's surface planes, exported again, against
// the analytic sphere.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <tuple>

#include <glm/gtc/quaternion.hpp>

#include "polyvox/interchange/mesh_export.h"
#include "polyvox/interchange/mesh_import.h"
#include "polyvox/voxel_state/leaf_voxels.h"

namespace pv::interchange {
namespace {

ImportOptions at_depth(uint32_t depth) {
    ImportOptions o;
    o.depth = depth;
    return o;
}

struct Soup {
    std::vector<glm::vec3> p;
    std::vector<glm::vec4> c;
    void tri(glm::vec3 a, glm::vec3 b, glm::vec3 d) {
        p.insert(p.end(), {a, b, d});
        c.insert(c.end(), 3, glm::vec4(1, 1, 1, 1));
    }
    void add(const Soup& s) {
        p.insert(p.end(), s.p.begin(), s.p.end());
        c.insert(c.end(), s.c.begin(), s.c.end());
    }
};

// The box centre +- half (rotated by q), twelve triangles wound outward.
Soup box(glm::vec3 centre, glm::vec3 half, glm::quat q = glm::quat(1, 0, 0, 0)) {
    glm::vec3 v[8];
    for (int i = 0; i < 8; ++i)
        v[i] = centre + q * (half * glm::vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    Soup s;
    for (const auto& f : faces) {
        s.tri(v[f[0]], v[f[1]], v[f[2]]);
        s.tri(v[f[0]], v[f[2]], v[f[3]]);
    }
    return s;
}

// A UV sphere of `rings` x `segments` quads (split into triangles), radius r at the origin.
Soup ball(float r, int rings, int segments) {
    Soup s;
    const auto at = [&](int i, int j) {
        // The seam and the poles are the same points each time, so the sphere is closed.
        const double th = M_PI * i / rings, ph = 2 * M_PI * (j % segments) / segments;
        const double s = i == 0 || i == rings ? 0.0 : std::sin(th);
        return glm::vec3(float(r * s * std::cos(ph)), float(r * s * std::sin(ph)), float(r * std::cos(th)));
    };
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const glm::vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if (i > 0) s.tri(a, b, d);
            if (i + 1 < rings) s.tri(b, c, d);
        }
    return s;
}

ImportedLayer voxelise(const Soup& s, uint32_t depth, FillRule fill = FillRule::kNonZero) {
    ImportOptions o = at_depth(depth);
    o.fill = fill;
    return voxelise_triangles(s.p, s.c, o);
}

// The box [lo, hi] in units of 1/62: a soup whose longest side is 62 of them fills a depth-6
// layer (62 voxels across), with grid coordinate = unit + 1, so a box with whole-unit corners
// holds exactly (hi - lo) voxel centres along each axis.
Soup unit_box(glm::vec3 lo, glm::vec3 hi) { return box((lo + hi) / 124.0f, (hi - lo) / 124.0f); }

std::vector<LeafVoxel> voxels_of(const ImportedLayer& imported) {
    VoxelStateSnapshot snapshot;
    snapshot.nodes = imported.layer.nodes;
    return leaf_voxels(snapshot, 0, imported.layer.depth);
}

TEST(MeshVoxeliser, ABoxFillsExactlyTheVoxelsWhoseCentresItHolds) {
    // 1 x 0.5 x 0.3 at depth 6: 62 voxels along x (the longest side spans 2^6 - 2), so y spans
    // grid 1..32 (centres 1.5..31.5: 31 voxels) and z spans 1..19.6 (centres 1.5..19.5: 19).
    const ImportedLayer imported = voxelise(box({0.5f, 0.25f, 0.15f}, {0.5f, 0.25f, 0.15f}), 6);
    EXPECT_EQ(imported.voxels, 62u * 31u * 19u);
    std::set<std::tuple<uint32_t, uint32_t, uint32_t>> filled;
    for (const LeafVoxel& v : voxels_of(imported)) filled.insert({v.i, v.j, v.k});
    ASSERT_EQ(filled.size(), 62u * 31u * 19u);
    for (uint32_t k = 1; k <= 19; ++k)
        for (uint32_t j = 1; j <= 31; ++j)
            for (uint32_t i = 1; i <= 62; ++i)
                ASSERT_TRUE(filled.count({i, j, k})) << i << " " << j << " " << k;
    EXPECT_EQ(check_compacted(imported.layer.nodes, 6), "");
}

TEST(MeshVoxeliser, RotatedBoxesMatchAPointInBoxTestVoxelByVoxel) {
    std::mt19937 rng(15);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int trial = 0; trial < 6; ++trial) {
        const glm::quat q = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
        const glm::vec3 half(0.3f + 0.2f * std::abs(u(rng)), 0.2f + 0.2f * std::abs(u(rng)),
                             0.1f + 0.3f * std::abs(u(rng)));
        const Soup s = box({u(rng), u(rng), u(rng)}, half, q);
        const ImportedLayer imported = voxelise(s, 6);
        const Layer& l = imported.layer.layer;
        std::set<std::tuple<uint32_t, uint32_t, uint32_t>> filled;
        for (const LeafVoxel& v : voxels_of(imported)) filled.insert({v.i, v.j, v.k});
        // The same box as half-spaces, in the layer's grid.
        glm::vec3 centre(0.0f);
        for (const glm::vec3& p : s.p) centre += p / float(s.p.size());
        size_t expected = 0, wrong = 0;
        for (uint32_t k = 0; k < 64; ++k)
            for (uint32_t j = 0; j < 64; ++j)
                for (uint32_t i = 0; i < 64; ++i) {
                    const glm::vec3 world = l.position + l.voxel_size * (glm::vec3(i, j, k) + 0.5f);
                    const glm::vec3 local = glm::inverse(q) * (world - centre);
                    const glm::vec3 margin = glm::abs(glm::abs(local) - half) / l.voxel_size;
                    if (std::min({margin.x, margin.y, margin.z}) < 1e-3f) continue;  // on a face: either
                    const bool inside = std::abs(local.x) < half.x && std::abs(local.y) < half.y &&
                                        std::abs(local.z) < half.z;
                    expected += inside;
                    wrong += inside != bool(filled.count({i, j, k}));
                }
        EXPECT_EQ(wrong, 0u) << "trial " << trial << " of " << expected << " voxels";
        EXPECT_GT(expected, 1000u);
        EXPECT_EQ(check_compacted(imported.layer.nodes, 6), "");
    }
}

TEST(MeshVoxeliser, ABallHasTheVolumeOfASphere) {
    const ImportedLayer imported = voxelise(ball(1.0f, 64, 128), 7);
    const double r = (128.0 - 2.0) / 2.0;  // voxels
    const double expected = 4.0 / 3.0 * M_PI * r * r * r;
    EXPECT_NEAR(double(imported.voxels), expected, 0.01 * expected);
    // The interior is whole: the voxels along each axis through the centre, to near the surface.
    std::set<std::tuple<uint32_t, uint32_t, uint32_t>> filled;
    for (const LeafVoxel& v : voxels_of(imported))
        if ((v.i == 64) + (v.j == 64) + (v.k == 64) >= 2) filled.insert({v.i, v.j, v.k});
    for (uint32_t t = 3; t < 125; ++t) {
        EXPECT_TRUE(filled.count({t, 64, 64})) << t;
        EXPECT_TRUE(filled.count({64, t, 64})) << t;
        EXPECT_TRUE(filled.count({64, 64, t})) << t;
    }
}

TEST(MeshVoxeliser, TheTreeIsNumberedAsASavedSceneIs) {
    const ImportedLayer imported = voxelise(ball(1.0f, 24, 48), 6);
    VoxelStateSnapshot snapshot;
    snapshot.nodes = imported.layer.nodes;
    const std::vector<pv_node> compacted = compact_svo(snapshot, 0, 6, "test");
    ASSERT_EQ(compacted.size(), imported.layer.nodes.size());
    EXPECT_EQ(std::memcmp(compacted.data(), imported.layer.nodes.data(), compacted.size() * sizeof(pv_node)),
              0);
}

// The cube's surface voxels at depth d: a (2^d - 2)^3 block less its interior.
double surface_voxels(uint32_t depth) {
    const double n = double((1u << depth) - 2);
    return n * n * n - (n - 2) * (n - 2) * (n - 2);
}

long peak_rss_kib() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

TEST(MeshVoxeliser, TheTreeAndTheMemoryFollowTheSurfaceNotTheVolume) {
    const Soup cube = box({0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f});
    // Depth 8: the voxel-by-voxel importer held 16 million voxels here (832 MB). Depths 7 and 8
    // keep this quick under AddressSanitizer, whose shadow memory and quarantine also need room
    // in the bound (the hostile corpus checks depth 10's memory on the release binary).
#if defined(__SANITIZE_ADDRESS__)
    constexpr double kSlackMib = 512.0;
#else
    constexpr double kSlackMib = 64.0;
#endif
    const ImportedLayer at7 = voxelise(cube, 7);
    const long before = peak_rss_kib();
    const ImportedLayer at8 = voxelise(cube, 8);
    const double grown_mib = double(peak_rss_kib() - before) / 1024.0;
    EXPECT_EQ(at8.voxels, 254ull * 254 * 254);
    const double nodes_mib = double(at8.layer.nodes.size() * sizeof(pv_node)) / double(1 << 20);
    EXPECT_LT(grown_mib, 2.0 * nodes_mib + kSlackMib) << "the nodes take " << nodes_mib << " MiB";
    // The leaves are the surface voxels (each with its normal) and the voxels beside them in the
    // same parents; above them a quarter as many per level; the interior collapsed.
    EXPECT_LT(double(at8.layer.nodes.size()), 1.8 * surface_voxels(8));
    EXPECT_GT(double(at8.layer.nodes.size()), surface_voxels(8));
    // One level deeper: four times the nodes (the surface), not eight (the volume).
    const double ratio = double(at8.layer.nodes.size()) / double(at7.layer.nodes.size());
    EXPECT_NEAR(ratio, 4.0, 0.3);
    EXPECT_EQ(check_compacted(at8.layer.nodes, 8), "");
}

TEST(MeshVoxeliser, ADepthThatDoesNotFitIsRefusedAtOnceSayingWhichWould) {
    // Refused from an estimate, before any node is made (the hostile corpus bounds its time).
    const Soup cube = box({0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f});
    try {
        voxelise(cube, 12);
        FAIL() << "depth 12 was accepted";
    } catch (const MeshImportError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("depth 12 needs about"), std::string::npos) << what;
        EXPECT_NE(what.find("use --depth 10 or less"), std::string::npos) << what;
    }
}

TEST(MeshVoxeliser, AbsurdCoordinatesHaveTheirOwnMessage) {
    Soup huge = box({0, 0, 0}, {3e38f, 3e38f, 3e38f});
    try {
        voxelise(huge, 6);
        FAIL() << "a mesh spanning 6e38 was accepted";
    } catch (const MeshImportError& e) {
        EXPECT_NE(std::string(e.what()).find("overflow"), std::string::npos) << e.what();
    }
    Soup tiny = box({0, 0, 0}, {1e-12f, 1e-12f, 1e-12f});
    EXPECT_THROW(voxelise(tiny, 6), MeshImportError);
}

}  // namespace
}  // namespace pv::interchange

namespace pv::interchange {
namespace {

// ---- Fill rules -------------------------------------------------------------------------------

TEST(MeshVoxeliser, TwoOverlappingBoxesFillAsTheirUnion) {
    // 40 x 30 x 30 and 40 x 30 x 30 voxels, overlapping in 18 x 22 x 25: the union holds
    // 36000 + 36000 - 9900 voxels, the XOR 72000 - 2 x 9900.
    Soup two = unit_box({0, 0, 0}, {40, 30, 30});
    two.add(unit_box({22, 8, 5}, {62, 38, 35}));
    const ImportedLayer un = voxelise(two, 6);
    EXPECT_EQ(un.voxels, 62100u);
    EXPECT_EQ(voxels_of(un).size(), 62100u);
    EXPECT_EQ(un.open_edges, 0u);
    EXPECT_TRUE(un.warnings.empty());
    EXPECT_EQ(check_compacted(un.layer.nodes, 6), "");
    // A voxel of the overlap (units 30.5, 20.5, 20.5: grid 31, 21, 21) is filled.
    std::set<std::tuple<uint32_t, uint32_t, uint32_t>> filled;
    for (const LeafVoxel& v : voxels_of(un)) filled.insert({v.i, v.j, v.k});
    EXPECT_TRUE(filled.count({31, 21, 21}));
    // The even-odd rule, kept as an option, still gives the XOR: the overlap hollow.
    const ImportedLayer xr = voxelise(two, 6, FillRule::kEvenOdd);
    EXPECT_EQ(xr.voxels, 52200u);
    EXPECT_EQ(voxels_of(xr).size(), 52200u);
}

TEST(MeshVoxeliser, ABoxInsideABoxBothWoundOutwardIsSolid) {
    Soup nested = unit_box({0, 0, 0}, {62, 40, 40});
    nested.add(unit_box({10, 10, 10}, {30, 30, 30}));
    EXPECT_EQ(voxelise(nested, 6).voxels, 62u * 40 * 40);
    // Even-odd hollows the inner box out.
    EXPECT_EQ(voxelise(nested, 6, FillRule::kEvenOdd).voxels, 62u * 40 * 40 - 20u * 20 * 20);
}

TEST(MeshVoxeliser, ABoxWoundInsideOutStillFills) {
    Soup inside_out = unit_box({0, 0, 0}, {62, 20, 10});
    for (size_t t = 0; t < inside_out.p.size(); t += 3) std::swap(inside_out.p[t + 1], inside_out.p[t + 2]);
    const ImportedLayer imported = voxelise(inside_out, 6);
    EXPECT_EQ(imported.voxels, 62u * 20 * 10);
    EXPECT_EQ(imported.open_edges, 0u) << "wound one way, if the wrong one, it is closed";
}

// ---- Open meshes ------------------------------------------------------------------------------

TEST(MeshVoxeliser, OpenEdgesAreCountedAndWarnedOf) {
    // The box without its top face (its last two triangles of the +z face): the four edges of
    // the hole are each used once.
    Soup open = unit_box({0, 0, 0}, {62, 20, 10});
    // Faces in box(): -z, +z, -y, +y, -x, +x, two triangles each; drop +z (triangles 2 and 3).
    open.p.erase(open.p.begin() + 6, open.p.begin() + 12);
    open.c.erase(open.c.begin() + 6, open.c.begin() + 12);
    // Every column crosses the bottom alone: no span closes, nothing is filled, and the refusal
    // says why.
    try {
        voxelise(open, 6);
        FAIL() << "an open box filled something";
    } catch (const MeshImportError& e) {
        EXPECT_NE(std::string(e.what()).find("encloses no voxel: it is not closed (4 open edges"),
                  std::string::npos)
            << e.what();
    }
    // One triangle turned over: its three edges are each used twice the same way. The columns
    // through it never wind back to 0 and stay empty; the others fill.
    Soup flipped = unit_box({0, 0, 0}, {62, 20, 10});
    std::swap(flipped.p[1], flipped.p[2]);
    const ImportedLayer imported = voxelise(flipped, 6);
    EXPECT_EQ(imported.open_edges, 3u);
    ASSERT_EQ(imported.warnings.size(), 1u);
    const std::string& w = imported.warnings[0];
    EXPECT_NE(w.find("the mesh is not closed (3 open edges"), std::string::npos) << w;
    EXPECT_NE(w.find("winding rule along z"), std::string::npos) << w;
    EXPECT_NE(w.find("--fill evenodd"), std::string::npos) << w;
    EXPECT_GT(imported.voxels, 0u);
    EXPECT_LT(imported.voxels, 62u * 20 * 10);
    const ImportedLayer even = voxelise(flipped, 6, FillRule::kEvenOdd);
    EXPECT_EQ(even.open_edges, 3u);
    ASSERT_EQ(even.warnings.size(), 1u);
    EXPECT_NE(even.warnings[0].find("even-odd rule along z"), std::string::npos) << even.warnings[0];
    EXPECT_EQ(even.voxels, 62u * 20 * 10) << "even-odd does not mind the winding";
}

TEST(MeshVoxeliser, AClosedMeshHasNoOpenEdges) {
    const ImportedLayer imported = voxelise(ball(1.0f, 16, 32), 5);
    EXPECT_EQ(imported.open_edges, 0u);
    EXPECT_TRUE(imported.warnings.empty());
}

// ---- Colours ----------------------------------------------------------------------------------

// The cube [0, 1]^3 with each corner's colour its position (black at the origin, white opposite),
// as an OBJ with vertex colours ("v x y z r g b"), the file the issue reports at 18.3 M nodes.
std::string vertex_coloured_cube_obj() {
    std::string obj;
    for (int i = 0; i < 8; ++i) {
        const int x = i & 1, y = (i >> 1) & 1, z = (i >> 2) & 1;
        obj += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + " " +
               std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
    }
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
        obj += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " +
               std::to_string(f[2] + 1) + "\n";
        obj += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[2] + 1) + " " +
               std::to_string(f[3] + 1) + "\n";
    }
    return obj;
}

// The vertex-coloured cube imported through its OBJ file at `depth`.
ImportedLayer import_vertex_coloured_cube(uint32_t depth) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                       ("polyvox_coloured_cube_" + std::to_string(::getpid()) + ".obj");
    std::ofstream(file) << vertex_coloured_cube_obj();
    const ImportedLayer imported = voxelise_mesh_file(file.string(), at_depth(depth));
    std::filesystem::remove(file);
    return imported;
}

TEST(MeshVoxeliser, AVertexColouredCubeCollapsesIntoItsCornersColours) {
    // Before colours were quantised every voxel had its own interpolated colour and nothing
    // collapsed (polyvox import on this file): 2 299 969 nodes at depth 7; at depth 8 18.3
    // million (the issue), refused at the limit of 16.8 million after 13 s.
    EXPECT_LT(import_vertex_coloured_cube(7).layer.nodes.size(), 230'000u);
    const ImportedLayer imported = import_vertex_coloured_cube(8);
    EXPECT_EQ(imported.voxels, 254ull * 254 * 254);
    EXPECT_LT(imported.layer.nodes.size(), 1'830'000u);
    EXPECT_EQ(check_compacted(imported.layer.nodes, 8), "");
    // Every voxel has one of the eight corners' colours (each voxel lies in a SOLID node), and
    // each corner's colour is there.
    std::set<uint32_t> colours;
    for (const pv_node& n : imported.layer.nodes)
        if (n.meta == PV_META_SOLID) colours.insert(n.attr[PV_ATTR_COLOUR] & 0xFFFFFFu);
    std::set<uint32_t> corners;  // 0xBBGGRR
    for (int i = 0; i < 8; ++i)
        corners.insert((i & 1 ? 0xFFu : 0u) | (i & 2 ? 0xFF00u : 0u) | (i & 4 ? 0xFF0000u : 0u));
    EXPECT_EQ(colours, corners);
}

// The cube [0, 1]^3 as `n` slabs across x, red and blue in turn: the four long faces cut into
// strips, one colour each, the slabs' inner faces left out, so it is one closed surface.
Soup striped_cube(int n) {
    Soup s;
    for (int k = 0; k < n; ++k) {
        const float x0 = float(k) / float(n), x1 = float(k + 1) / float(n);
        glm::vec3 v[8];
        for (int i = 0; i < 8; ++i)
            v[i] = glm::vec3(i & 1 ? x1 : x0, i & 2 ? 1.0f : 0.0f, i & 4 ? 1.0f : 0.0f);
        std::vector<std::array<int, 4>> faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}};
        if (k == 0) faces.push_back({0, 4, 6, 2});
        if (k + 1 == n) faces.push_back({1, 3, 7, 5});
        for (const auto& f : faces) {
            s.tri(v[f[0]], v[f[1]], v[f[2]]);
            s.tri(v[f[0]], v[f[2]], v[f[3]]);
        }
        s.c.resize(s.p.size() - 6 * faces.size());
        s.c.resize(s.p.size(), k % 2 ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 0, 1, 1));
    }
    return s;
}

TEST(MeshVoxeliser, AStripedCubeKeepsItsStripesAndIsClosed) {
    // 2 stripes at depth 6: 62 voxels across, 31 each (the centres, at 0.5 .. 61.5 in units of
    // 1/62, never on the boundary at 31).
    const ImportedLayer imported = voxelise(striped_cube(2), 6);
    EXPECT_EQ(imported.open_edges, 0u);
    EXPECT_EQ(imported.voxels, 62u * 62 * 62);
    for (const LeafVoxel& v : voxels_of(imported)) {
        const double x = (double(v.i) + 0.5 - 1.0) / 62.0;  // the centre, in the cube's units
        const uint32_t expected = x > 0.5 ? 0x0000FFu : 0xFF0000u;
        ASSERT_EQ(v.rgba & 0xFFFFFFu, expected) << v.i << " " << v.j << " " << v.k;
    }
}

TEST(MeshVoxeliser, ATreeTooLargeForItsColoursIsRefusedSayingWhichDepthFits) {
    // 200 stripes at depth 9: the surface alone fits (6 x 510^2 faces, about 2.7 million nodes),
    // the 199 planes between the colours through the whole cube (510^2 faces each) do not.
    const Soup stripes = striped_cube(200);
    std::string what;
    try {
        voxelise(stripes, 9);
        FAIL() << "accepted";
    } catch (const MeshImportError& e) {
        what = e.what();
    }
    EXPECT_NE(what.find("depth 9 needs about"), std::string::npos) << what;
    EXPECT_NE(what.find("with the mesh's colours"), std::string::npos) << what;
    // The depth it names does fit.
    const size_t at = what.find("use --depth ");
    ASSERT_NE(at, std::string::npos) << what;
    const uint32_t fits = uint32_t(std::stoul(what.substr(at + 12)));
    EXPECT_LT(fits, 9u);
    const ImportedLayer imported = voxelise(stripes, fits);
    EXPECT_LE(imported.layer.nodes.size(), kMaxImportNodes);
}

// ---- Surface planes ---------------------------------------------------------------------------

TEST(MeshVoxeliser, ABallExportedAgainLiesOnTheSphere) {
    // Radius 1 at depth 7: 126 voxels across, so the sphere's radius is 63 voxels. The UV sphere's
    // facets lie within 0.04 voxel of it.
    const ImportedLayer imported = voxelise(ball(1.0f, 96, 192), 7);
    SceneData scene;
    scene.layers.push_back(imported.layer);
    const std::vector<Mesh> meshes = scene_meshes(scene);
    ASSERT_EQ(meshes.size(), 1u);
    const Mesh& m = meshes[0];
    const double voxel = double(imported.layer.layer.voxel_size), radius = 1.0;
    ASSERT_NEAR(voxel, 2.0 / 126.0, 1e-6);
    double worst = 0.0;
    for (const glm::vec3& p : m.positions)
        worst = std::max(worst, std::abs(glm::length(glm::dvec3(p)) - radius));
    EXPECT_LT(worst / voxel, 0.2) << "voxels off the sphere at worst";
    // The volume by the divergence theorem: a sixth of the sum of p0 . (p1 x p2) over the triangles.
    double volume = 0.0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]),
            c(m.positions[m.indices[t + 2]]);
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    const double sphere = 4.0 / 3.0 * M_PI * radius * radius * radius;
    EXPECT_NEAR(volume, sphere, 0.01 * sphere);
}

}  // namespace
}  // namespace pv::interchange
