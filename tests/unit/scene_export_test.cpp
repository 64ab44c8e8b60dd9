// Mesh export on the host: a voxelised sphere (with the surface bytes a painted sphere carries)
// gives a closed, outward-facing mesh near the true sphere with the painted colour; a box without
// surface bytes keeps its flat faces; Assimp reads back every file format written.
#include <gtest/gtest.h>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <filesystem>
#include <map>

#include "polyvox/gpu/surface.h"
#include "polyvox/interchange/mesh_export.h"

namespace pv::interchange {
namespace {

constexpr uint32_t kOrange = 0xFF1080F0u;

// Every voxel whose centre lies inside the sphere; boundary voxels carry the normal and the offset
// of the true surface from their centre, as the add tool stores them.
std::vector<LeafVoxel> voxel_sphere(glm::vec3 centre, float radius, uint32_t grid) {
    std::vector<LeafVoxel> out;
    for (uint32_t i = 0; i < grid; ++i)
        for (uint32_t j = 0; j < grid; ++j)
            for (uint32_t k = 0; k < grid; ++k) {
                const glm::vec3 p = glm::vec3(i, j, k) + 0.5f - centre;
                if (glm::length(p) > radius) continue;
                LeafVoxel v{i, j, k, kOrange, {0, 0, 0}};
                if (glm::length(p) > radius - 1.8f) {
                    const glm::vec3 n = glm::normalize(p);
                    pv_surface_encode(&n.x, radius - glm::length(p), v.surface);
                }
                out.push_back(v);
            }
    return out;
}

struct EdgeCheck {
    size_t boundary_or_nonmanifold = 0;  // undirected edges not used by exactly two triangles
    size_t misoriented = 0;              // directed edges used twice (inconsistent winding)
};

EdgeCheck check_edges(const Mesh& m) {
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (size_t t = 0; t < m.triangles(); ++t)
        for (int e = 0; e < 3; ++e) ++directed[{m.indices[3 * t + e], m.indices[3 * t + (e + 1) % 3]}];
    EdgeCheck c;
    for (const auto& [edge, count] : directed) {
        if (count != 1) ++c.misoriented;
        const auto back = directed.find({edge.second, edge.first});
        if (back == directed.end() || back->second != count) ++c.boundary_or_nonmanifold;
    }
    return c;
}

double signed_volume(const Mesh& m) {
    double v = 0.0;
    for (size_t t = 0; t < m.triangles(); ++t) {
        const glm::dvec3 a(m.positions[m.indices[3 * t]]), b(m.positions[m.indices[3 * t + 1]]),
            c(m.positions[m.indices[3 * t + 2]]);
        v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return v;
}

TEST(SceneExport, ASphereIsClosedNearTheSphereAndKeepsItsColour) {
    const glm::vec3 centre(16.0f, 16.3f, 15.8f);
    const float radius = 10.0f;
    const Mesh m = extract_surface(voxel_sphere(centre, radius, 32), nullptr);
    ASSERT_GT(m.triangles(), 1000u);
    const EdgeCheck edges = check_edges(m);
    EXPECT_EQ(edges.boundary_or_nonmanifold, 0u);
    EXPECT_EQ(edges.misoriented, 0u);
    const double volume = signed_volume(m), expected = 4.0 / 3.0 * 3.14159265 * radius * radius * radius;
    EXPECT_NEAR(volume, expected, 0.05 * expected) << "outward winding and the sphere's volume";
    float worst = 0.0f;
    for (const glm::vec3& p : m.positions)
        worst = std::max(worst, std::abs(glm::length(p - centre) - radius));
    EXPECT_LT(worst, 0.5f) << "vertices within half a voxel of the sphere";
    for (size_t v = 0; v < m.positions.size(); ++v) {
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(m.colours[v][k], pv_rgba8_channel(kOrange, k), 1e-5f);
        EXPECT_GT(glm::dot(m.normals[v], glm::normalize(m.positions[v] - centre)), 0.8f);
    }
    std::printf("sphere r=%.0f: %zu vertices, %zu triangles, worst distance %.3f voxels\n", radius,
                m.positions.size(), m.triangles(), worst);
}

TEST(SceneExport, ABoxWithoutSurfaceBytesKeepsFlatFacesInWorldCoordinates) {
    std::vector<LeafVoxel> box;
    for (uint32_t i = 2; i < 6; ++i)
        for (uint32_t j = 3; j < 5; ++j)
            for (uint32_t k = 1; k < 4; ++k) box.push_back({i, j, k, 0xFFFFFFFFu, {0, 0, 0}});
    Layer layer;
    layer.position = {1.0f, 2.0f, 3.0f};
    layer.voxel_size = 0.5f;
    const Mesh m = extract_surface(box, &layer);
    EXPECT_EQ(check_edges(m).boundary_or_nonmanifold, 0u);
    // 2 * (4*2 + 4*3 + 2*3) faces, two triangles each.
    EXPECT_EQ(m.triangles(), 2u * 2u * (8u + 12u + 6u));
    for (const glm::vec3& p : m.positions) {
        const glm::vec3 local = (p - layer.position) / layer.voxel_size;
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(local[a], std::round(local[a]), 1e-5f);
    }
    EXPECT_NEAR(signed_volume(m), 4 * 2 * 3 * 0.125, 1e-4);
}

TEST(SceneExport, AssimpReadsBackEveryFormat) {
    const Mesh m = extract_surface(voxel_sphere({8.0f, 8.0f, 8.0f}, 5.0f, 16), nullptr);
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "polyvox_scene_export_test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (const char* name : {"sphere.glb", "sphere.obj", "sphere.ply"}) {
        const std::string path = (dir / name).string();
        write_meshes(path, {m});
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(path, 0);
        ASSERT_NE(scene, nullptr) << name << ": " << importer.GetErrorString();
        ASSERT_GE(scene->mNumMeshes, 1u) << name;
        size_t faces = 0;
        for (unsigned i = 0; i < scene->mNumMeshes; ++i) faces += scene->mMeshes[i]->mNumFaces;
        EXPECT_EQ(faces, m.triangles()) << name;
        const aiMesh* mesh = scene->mMeshes[0];
        ASSERT_TRUE(mesh->HasVertexColors(0)) << name;  // OBJ: "v x y z r g b", which Assimp reads too
        EXPECT_NEAR(mesh->mColors[0][0].r, m.colours[0].r, 1e-3f) << name;
        EXPECT_NEAR(mesh->mColors[0][0].b, m.colours[0].b, 1e-3f) << name;
    }
    EXPECT_THROW(write_meshes((dir / "sphere.xyz").string(), {m}), MeshExportError);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pv::interchange
