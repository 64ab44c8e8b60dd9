// Mesh export on the host: a voxelised sphere (with the surface bytes a painted sphere carries)
// gives a closed, outward-facing mesh near the true sphere with the painted colour; a box without
// surface bytes keeps its flat faces; Assimp reads back every file format written (one glTF node
// and mesh per layer with the layer's transform; world positions in the others; colours in each
// format's space) and the Khronos validator passes every glTF file.
#include <gtest/gtest.h>

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "gltf_validator.h"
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

namespace fs = std::filesystem;

// A fresh folder for one test's files, removed afterwards.
struct TempDir {
    explicit TempDir(const std::string& name) : path(fs::temp_directory_path() / ("polyvox_" + name)) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    fs::path path;
};

// A box of voxels [lo, hi) without surface bytes, of one colour: its mesh's corners lie exactly on
// the voxel grid.
std::vector<LeafVoxel> voxel_box(glm::uvec3 lo, glm::uvec3 hi, uint32_t rgba) {
    std::vector<LeafVoxel> out;
    for (uint32_t i = lo.x; i < hi.x; ++i)
        for (uint32_t j = lo.y; j < hi.y; ++j)
            for (uint32_t k = lo.z; k < hi.z; ++k) out.push_back({i, j, k, rgba, {0, 0, 0}});
    return out;
}

size_t total_faces(const aiScene& scene) {
    size_t faces = 0;
    for (unsigned i = 0; i < scene.mNumMeshes; ++i) faces += scene.mMeshes[i]->mNumFaces;
    return faces;
}

// The triangles' signed volume (divergence theorem): positive when they wind outward.
double signed_volume(const aiMesh& m) {
    double v = 0.0;
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
        const auto p = [&](int c) {
            const aiVector3D& q = m.mVertices[m.mFaces[f].mIndices[c]];
            return glm::dvec3(q.x, q.y, q.z);
        };
        v += glm::dot(p(0), glm::cross(p(1), p(2))) / 6.0;
    }
    return v;
}

TEST(SceneExport, AssimpReadsBackEveryFormat) {
    const Mesh m = extract_surface(voxel_sphere({8.0f, 8.0f, 8.0f}, 5.0f, 16), nullptr);
    const TempDir dir("scene_export_test");
    for (const char* name : {"sphere.glb", "sphere.gltf", "sphere.obj", "sphere.ply", "sphere.stl"}) {
        const std::string path = (dir.path / name).string();
        write_meshes(path, {m});
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(path, 0);
        ASSERT_NE(scene, nullptr) << name << ": " << importer.GetErrorString();
        ASSERT_GE(scene->mNumMeshes, 1u) << name;
        EXPECT_EQ(total_faces(*scene), m.triangles()) << name;
        const std::string ext = fs::path(name).extension().string();
        if (ext == ".glb" || ext == ".gltf") pv::test::expect_valid_gltf(path);
    }
    EXPECT_TRUE(fs::exists(dir.path / "sphere.bin")) << "the .gltf's buffer beside it";
    EXPECT_THROW(write_meshes((dir.path / "sphere.xyz").string(), {m}), MeshExportError);
}

// Painted sRGB bytes (230, 128, 64, 255). glTF's COLOR_0 is linear light: the IEC 61966-2-1
// decoding ((c + 0.055) / 1.055)^2.4, worked out by hand for these bytes. PLY keeps the bytes
// (230 stays 230: rounded, not truncated to 229), OBJ the sRGB values.
constexpr uint32_t kPainted = 0xFF4080E6u;
constexpr float kLinear[4] = {0.791298f, 0.215861f, 0.051269f, 1.0f};

TEST(SceneExport, GltfColoursAreLinearPlyAndObjKeepThePaintedValues) {
    const Mesh m = extract_surface(voxel_box({0, 0, 0}, {3, 2, 2}, kPainted), nullptr);
    const TempDir dir("scene_export_colours");
    for (const char* name : {"box.glb", "box.gltf"}) {
        const std::string path = (dir.path / name).string();
        write_meshes(path, {m});
        pv::test::expect_valid_gltf(path);
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(path, 0);
        ASSERT_NE(scene, nullptr) << name << ": " << importer.GetErrorString();
        const aiMesh& mesh = *scene->mMeshes[0];
        ASSERT_TRUE(mesh.HasVertexColors(0)) << name;
        for (unsigned v = 0; v < mesh.mNumVertices; ++v)
            for (int k = 0; k < 4; ++k)
                ASSERT_NEAR(mesh.mColors[0][v][k], kLinear[k], 1e-4f) << name << " vertex " << v;
        // glTF multiplies COLOR_0 by the base colour: white, or the colours would count twice.
        aiColor4D base;
        ASSERT_EQ(scene->mMaterials[mesh.mMaterialIndex]->Get(AI_MATKEY_BASE_COLOR, base), aiReturn_SUCCESS)
            << name;
        EXPECT_EQ(base, aiColor4D(1.0f, 1.0f, 1.0f, 1.0f)) << name;
    }

    write_meshes((dir.path / "box.ply").string(), {m});
    // The vertex lines after the header: x y z nx ny nz red green blue alpha.
    std::ifstream ply(dir.path / "box.ply");
    size_t vertices = 0;
    for (std::string line; std::getline(ply, line) && line != "end_header";)
        if (line.rfind("element vertex ", 0) == 0) vertices = std::stoul(line.substr(15));
    EXPECT_EQ(vertices, m.positions.size());
    for (size_t v = 0; v < vertices; ++v) {
        std::string line;
        ASSERT_TRUE(std::getline(ply, line));
        std::istringstream fields(line);
        const std::vector<std::string> f{std::istream_iterator<std::string>(fields), {}};
        ASSERT_EQ(f.size(), 10u) << line;
        EXPECT_EQ(f[6] + " " + f[7] + " " + f[8] + " " + f[9], "230 128 64 255") << line;
    }

    write_meshes((dir.path / "box.obj").string(), {m});
    Assimp::Importer importer;
    const aiScene* obj = importer.ReadFile((dir.path / "box.obj").string(), 0);
    ASSERT_NE(obj, nullptr) << importer.GetErrorString();
    ASSERT_TRUE(obj->mMeshes[0]->HasVertexColors(0));
    const aiColor4D c = obj->mMeshes[0]->mColors[0][0];
    EXPECT_NEAR(c.r, 230.0f / 255.0f, 1e-5f);
    EXPECT_NEAR(c.g, 128.0f / 255.0f, 1e-5f);
    EXPECT_NEAR(c.b, 64.0f / 255.0f, 1e-5f);
}

// The node Assimp read for a mesh named `name`, and the transform from it to the root.
const aiNode* find_node(const aiNode* n, const std::string& name, aiMatrix4x4& to_root) {
    const aiMatrix4x4 parent = to_root;
    to_root = parent * n->mTransformation;
    if (n->mNumMeshes == 1 && n->mName.C_Str() == name) return n;
    for (unsigned c = 0; c < n->mNumChildren; ++c) {
        aiMatrix4x4 m = to_root;
        if (const aiNode* found = find_node(n->mChildren[c], name, m)) {
            to_root = m;
            return found;
        }
    }
    to_root = parent;
    return nullptr;
}

// Two layers: "Body", moved, and "Arm", turned 90 degrees about y and moved, 2 cm voxels.
struct TwoLayers {
    Layer body, arm;
    std::vector<Mesh> meshes;
    TwoLayers() {
        body.name = "Body";
        body.position = {0.5f, 1.0f, -2.0f};
        body.voxel_size = 0.02f;
        arm.name = "Arm";
        arm.position = {-1.0f, 0.25f, 3.0f};
        arm.orientation = glm::quat(std::sqrt(0.5f), 0.0f, std::sqrt(0.5f), 0.0f);  // w, x, y, z
        arm.voxel_size = 0.02f;
        meshes = {extract_surface(voxel_box({0, 0, 0}, {4, 2, 3}, kPainted), &body),
                  extract_surface(voxel_box({2, 3, 1}, {6, 5, 4}, kPainted), &arm)};
    }
};

// A point of the layer's own frame (metres) as whole voxels within [lo, hi]: fails otherwise.
void expect_on_the_grid(glm::dvec3 local, double voxel, glm::dvec3 lo, glm::dvec3 hi,
                        const std::string& what) {
    const glm::dvec3 g = local / voxel;
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(g[a], std::round(g[a]), 1e-3) << what << " axis " << a;
        EXPECT_GE(g[a], lo[a] - 1e-3) << what << " axis " << a;
        EXPECT_LE(g[a], hi[a] + 1e-3) << what << " axis " << a;
    }
}

TEST(SceneExport, GltfHasANodeAndAMeshPerLayerWithTheLayersTransform) {
    const TwoLayers scene_layers;
    const TempDir dir("scene_export_nodes");
    for (const char* name : {"layers.glb", "layers.gltf"}) {
        const std::string path = (dir.path / name).string();
        write_meshes(path, scene_layers.meshes);
        pv::test::expect_valid_gltf(path);
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(path, 0);
        ASSERT_NE(scene, nullptr) << name << ": " << importer.GetErrorString();
        ASSERT_EQ(scene->mNumMeshes, 2u) << name << ": one mesh per layer, not merged";
        for (const Layer* layer : {&scene_layers.body, &scene_layers.arm}) {
            aiMatrix4x4 to_root;
            const aiNode* node = find_node(scene->mRootNode, layer->name, to_root);
            ASSERT_NE(node, nullptr) << name << ": no node named " << layer->name;
            const aiMesh& mesh = *scene->mMeshes[node->mMeshes[0]];
            EXPECT_EQ(std::string(mesh.mName.C_Str()), layer->name) << name;
            // The node's transform is the layer's: its translation and rotation, no scale.
            aiVector3D scale, position;
            aiQuaternion rotation;
            to_root.Decompose(scale, rotation, position);
            for (int a = 0; a < 3; ++a) {
                EXPECT_NEAR(scale[a], 1.0f, 1e-5f) << name << " " << layer->name;
                EXPECT_NEAR(position[a], layer->position[a], 1e-6f) << name << " " << layer->name;
            }
            const float same =
                std::abs(rotation.w * layer->orientation.w + rotation.x * layer->orientation.x +
                         rotation.y * layer->orientation.y + rotation.z * layer->orientation.z);
            EXPECT_NEAR(same, 1.0f, 1e-5f) << name << " " << layer->name << ": the layer's rotation";
            // The mesh is in the layer's frame, in metres: its corners are on the voxel grid.
            const bool arm = layer == &scene_layers.arm;
            const glm::dvec3 lo = arm ? glm::dvec3(2, 3, 1) : glm::dvec3(0),
                             hi = arm ? glm::dvec3(6, 5, 4) : glm::dvec3(4, 2, 3);
            for (unsigned v = 0; v < mesh.mNumVertices; ++v)
                expect_on_the_grid({mesh.mVertices[v].x, mesh.mVertices[v].y, mesh.mVertices[v].z},
                                   layer->voxel_size, lo, hi, std::string(name) + " " + layer->name);
        }
    }
}

// PLY, OBJ and STL have no node transforms (Assimp's PLY and STL writers drop them): their
// positions are world metres (STL: millimetres, as slicers read it). Mapped back by hand — Body only moved;
// Arm's turn takes its (x, y, z) to (z, y, -x) — every vertex lies on its layer's voxel grid.
TEST(SceneExport, PlyObjAndStlGetWorldPositions) {
    const TwoLayers l;
    const TempDir dir("scene_export_world");
    for (const char* name : {"layers.ply", "layers.obj", "layers.stl"}) {
        const std::string path = (dir.path / name).string();
        write_meshes(path, l.meshes);
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(path, 0);
        ASSERT_NE(scene, nullptr) << name << ": " << importer.GetErrorString();
        EXPECT_EQ(total_faces(*scene), l.meshes[0].triangles() + l.meshes[1].triangles()) << name;
        size_t on_body = 0, on_arm = 0, vertices = 0;
        for (unsigned m = 0; m < scene->mNumMeshes; ++m)
            for (unsigned v = 0; v < scene->mMeshes[m]->mNumVertices; ++v) {
                const aiVector3D& w = scene->mMeshes[m]->mVertices[v];
                const double unit = std::string(name).ends_with(".stl") ? 1e-3 : 1.0;  // STL: mm
                const glm::dvec3 world = unit * glm::dvec3(w.x, w.y, w.z);
                const glm::dvec3 body = (world - glm::dvec3(l.body.position)) / 0.02;
                const glm::dvec3 d = (world - glm::dvec3(l.arm.position)) / 0.02;
                const glm::dvec3 arm(-d.z, d.y, d.x);
                const auto inside = [](glm::dvec3 g, glm::dvec3 lo, glm::dvec3 hi) {
                    for (int a = 0; a < 3; ++a)
                        if (std::abs(g[a] - std::round(g[a])) > 1e-3 || g[a] < lo[a] - 1e-3 ||
                            g[a] > hi[a] + 1e-3)
                            return false;
                    return true;
                };
                on_body += inside(body, glm::dvec3(0), glm::dvec3(4, 2, 3));
                on_arm += inside(arm, glm::dvec3(2, 3, 1), glm::dvec3(6, 5, 4));
                ++vertices;
            }
        EXPECT_EQ(on_body + on_arm, vertices) << name << ": every vertex on one of the layers' grids";
        EXPECT_GT(on_body, 0u) << name;
        EXPECT_GT(on_arm, 0u) << name;
    }
}

TEST(SceneExport, StlIsBinaryOutwardAndInMillimetres) {
    const TwoLayers layers;
    const Layer& body = layers.body;
    const Mesh m = extract_surface(voxel_box({0, 0, 0}, {4, 2, 3}, kPainted), &body);
    const TempDir dir("scene_export_stl");
    const fs::path path = dir.path / "box.stl";
    write_meshes(path.string(), {m});
    // Binary STL: an 80-byte header that is not "solid ...", the count, 50 bytes a triangle.
    std::ifstream in(path, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    ASSERT_GE(bytes.size(), 84u);
    EXPECT_NE(bytes.substr(0, 5), "solid");
    uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    EXPECT_EQ(count, m.triangles());
    EXPECT_EQ(bytes.size(), 84u + 50u * count);

    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path.string(), 0);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    ASSERT_EQ(scene->mNumMeshes, 1u);
    const aiMesh& mesh = *scene->mMeshes[0];
    // 4 x 2 x 3 voxels of 20 mm: 24 * 8000 mm^3, positive (outward), in world millimetres.
    EXPECT_NEAR(signed_volume(mesh), 24 * 8000.0, 1e-2);
    // Every facet normal points away from the box's centre.
    const glm::dvec3 centre = 1000.0 * (glm::dvec3(body.position) + 0.02 * glm::dvec3(2.0, 1.0, 1.5));
    ASSERT_TRUE(mesh.HasNormals());
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiVector3D& a = mesh.mVertices[mesh.mFaces[f].mIndices[0]];
        const aiVector3D& n = mesh.mNormals[mesh.mFaces[f].mIndices[0]];
        ASSERT_GT(glm::dot(glm::dvec3(n.x, n.y, n.z), glm::dvec3(a.x, a.y, a.z) - centre), 0.0)
            << "facet " << f;
    }
}

// The validator itself: the empty buffers array that export once wrote for an empty scene is an
// error it reports (so a passing export is not a validator that never fails).
TEST(SceneExport, TheGltfValidatorReportsAnInvalidFile) {
    const TempDir dir("scene_export_validator");
    const fs::path path = dir.path / "empty.gltf";
    std::ofstream(path) << R"({"asset": {"version": "2.0"}, "buffers": []})";
    std::string report;
    EXPECT_EQ(pv::test::run_gltf_validator(path.string(), report), 1) << report;
    EXPECT_NE(report.find("EMPTY_ENTITY"), std::string::npos) << report;
}

TEST(SceneExport, NothingToExportIsRefusedAndTheOldFileKept) {
    const TempDir dir("scene_export_nothing");
    for (const char* name : {"none.glb", "none.gltf", "none.obj", "none.ply", "none.stl"}) {
        const fs::path path = dir.path / name;
        std::ofstream(path) << "old";
        try {
            write_meshes(path.string(), {});
            ADD_FAILURE() << name << ": an empty list of meshes was written";
        } catch (const MeshExportError& e) {
            EXPECT_NE(std::string(e.what()).find(path.string() + ": nothing to export"), std::string::npos)
                << e.what();
        }
        std::ifstream in(path);
        EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "old") << name;
    }
    int entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path)) ++entries;
    EXPECT_EQ(entries, 5) << "no companion or temporary file";
}

}  // namespace
}  // namespace pv::interchange
