// The direct voxeliser (src/interchange/mesh_import_voxeliser.cpp) against analytic expectations:
// a box's voxels counted by hand, rotated boxes voxel by voxel against a point-in-box test, a
// ball's volume against 4/3 pi r^3, and a tree whose size follows the surface, not the volume.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <tuple>

#include <glm/gtc/quaternion.hpp>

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
        const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
        return glm::vec3(float(r * std::sin(th) * std::cos(ph)), float(r * std::sin(th) * std::sin(ph)),
                         float(r * std::cos(th)));
    };
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const glm::vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if (i > 0) s.tri(a, b, d);
            if (i + 1 < rings) s.tri(b, c, d);
        }
    return s;
}

ImportedLayer voxelise(const Soup& s, uint32_t depth) {
    return voxelise_triangles(s.p, s.c, at_depth(depth));
}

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
