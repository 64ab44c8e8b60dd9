// Mesh import: a closed mesh becomes a solid layer of voxels with its colours, a compacted SVO a
// scene file can hold; bad meshes are refused with the reason.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "polyvox/interchange/mesh_export.h"
#include "polyvox/interchange/mesh_import.h"
#include "polyvox/voxel_state/leaf_voxels.h"

namespace pv::interchange {
namespace {

// The twelve triangles of the cube [0, 1]^3, wound outward, one colour.
void cube(std::vector<glm::vec3>& p, std::vector<glm::vec4>& c, glm::vec4 colour) {
    const glm::vec3 v[8] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                            {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces)
        for (int t : {0, 2}) {
            p.push_back(v[f[0]]);
            p.push_back(v[f[t + 1 - (t ? 1 : 0)]]);
            p.push_back(v[f[t + 2 - (t ? 1 : 0)]]);
        }
    c.assign(p.size(), colour);
}

// Every leaf voxel of an imported layer (through a snapshot made of its compacted nodes).
std::vector<LeafVoxel> voxels_of(const ImportedLayer& imported) {
    VoxelStateSnapshot s;
    s.nodes = imported.layer.nodes;
    return leaf_voxels(s, 0, imported.layer.depth);
}

TEST(MeshImport, AClosedCubeBecomesASolidBlockOfItsColour) {
    std::vector<glm::vec3> p;
    std::vector<glm::vec4> c;
    cube(p, c, {1, 0, 0, 1});
    const ImportedLayer imported =
        voxelise_triangles(p, c, {.depth = 5, .name = "cube", .colour = {}, .progress = {}});
    EXPECT_EQ(imported.triangles, 12u);
    // The longest side spans 2^5 - 2 = 30 voxels: a 30^3 block, one voxel in from the grid's edge.
    EXPECT_EQ(imported.voxels, 27000u);
    EXPECT_NEAR(imported.layer.layer.voxel_size, 1.0f / 30.0f, 1e-6f);
    EXPECT_EQ(check_compacted(imported.layer.nodes, 5), "");
    EXPECT_LT(imported.layer.nodes.size(), 27000u / 3) << "the solid interior should collapse";
    const auto voxels = voxels_of(imported);
    ASSERT_EQ(voxels.size(), 27000u);
    for (const LeafVoxel& v : voxels) {
        ASSERT_GE(v.i, 1u);
        ASSERT_LE(v.i, 30u);
        ASSERT_EQ(v.rgba & 0xFFFFFFu, 0x0000FFu) << "red";
    }
}

TEST(MeshImport, AnExportedSphereComesBackAsTheSameBall) {
    // A ball of radius 10 voxels, exported as a mesh, imported at a depth that keeps its size.
    std::vector<LeafVoxel> ball;
    for (uint32_t k = 0; k < 32; ++k)
        for (uint32_t j = 0; j < 32; ++j)
            for (uint32_t i = 0; i < 32; ++i) {
                const float dx = float(i) + 0.5f - 16, dy = float(j) + 0.5f - 16, dz = float(k) + 0.5f - 16;
                if (dx * dx + dy * dy + dz * dz <= 100.0f) ball.push_back({i, j, k, 0xFF2080E0u, {0, 0, 0}});
            }
    const Mesh mesh = extract_surface(ball, nullptr);
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / ("polyvox_import_" + std::to_string(::getpid()) + ".ply");
    write_meshes(file.string(), {mesh});
    const ImportedLayer imported =
        voxelise_mesh_file(file.string(), {.depth = 5, .name = "", .colour = {}, .progress = {}});
    std::filesystem::remove(file);
    EXPECT_EQ(imported.layer.layer.name, file.stem().string());
    const double expected =
        4.0 / 3.0 * M_PI * 1000.0 * std::pow(30.0 / 20.0, 3);  // rescaled to 30 voxels across
    EXPECT_NEAR(double(imported.voxels), expected, 0.1 * expected);
    size_t coloured = 0;
    for (const LeafVoxel& v : voxels_of(imported))
        coloured += (v.rgba & 0xFFFFFFu) == 0x8020E0u || (v.rgba & 0xFFFFFFu) == 0x2080E0u;
    EXPECT_GT(double(coloured), 0.9 * double(imported.voxels)) << "the vertex colours come through";
}

TEST(MeshImport, RefusesWhatCannotBeVoxelised) {
    std::vector<glm::vec3> p;
    std::vector<glm::vec4> c;
    EXPECT_THROW(voxelise_triangles(p, c, {}), MeshImportError);
    cube(p, c, {1, 1, 1, 1});
    p[4].x = std::nanf("");
    try {
        voxelise_triangles(p, c, {});
        FAIL() << "a NaN vertex was accepted";
    } catch (const MeshImportError& e) {
        EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos) << e.what();
    }
    try {
        voxelise_mesh_file("/nonexistent/model.obj", {});
        FAIL() << "a missing file was accepted";
    } catch (const MeshImportError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/model.obj"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace pv::interchange
