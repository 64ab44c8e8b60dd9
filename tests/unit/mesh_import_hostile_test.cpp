// Hostile mesh files through the importer in-process (the command-line corpus is
// tests/hostile/cases_import.py): every one a MeshImportError naming the file and the place, in
// bounded time, never a crash or an unbounded allocation.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>

#include "polyvox/interchange/mesh_import.h"

namespace pv::interchange {
namespace {

ImportOptions at_depth(uint32_t depth) {
    ImportOptions o;
    o.depth = depth;
    return o;
}

const char* kCubeObj =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
    "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";

std::string cube_ply(const std::string& faces) {
    return "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 6\nproperty list uchar int vertex_indices\nend_header\n"
           "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n" +
           faces;
}

// The message of the MeshImportError `import` throws ("" and a failure when it throws none).
template <typename F>
std::string refusal(const F& import) {
    try {
        import();
    } catch (const MeshImportError& e) {
        return e.what();
    }
    ADD_FAILURE() << "accepted";
    return "";
}

std::string from_bytes(const std::string& bytes, const std::string& name) {
    return refusal([&] { voxelise_mesh_bytes(bytes, name, at_depth(5)); });
}

TEST(MeshImportHostile, GoodFilesOfEveryFormatImport) {
    EXPECT_EQ(voxelise_mesh_bytes(kCubeObj, "cube.obj", at_depth(5)).voxels, 27000u);
    const std::string ply = cube_ply("4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n");
    EXPECT_EQ(voxelise_mesh_bytes(ply, "cube.PLY", at_depth(5)).voxels, 27000u);
}

TEST(MeshImportHostile, AFaceNamingAMissingVertexIsRefusedNotACrash) {
    const std::string bad = cube_ply("4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 99\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n");
    const std::string what = from_bytes(bad, "bad.ply");
    EXPECT_EQ(what.rfind("bad.ply: ", 0), 0u) << what;
    EXPECT_NE(what.find("out of range"), std::string::npos) << what;
}

TEST(MeshImportHostile, SpecialFilesAreRefusedBeforeOpening) {
    const std::filesystem::path fifo =
        std::filesystem::temp_directory_path() / ("polyvox_fifo_" + std::to_string(::getpid()) + ".obj");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const std::string what = refusal([&] { voxelise_mesh_file(fifo.string(), {}); });
    std::filesystem::remove(fifo);
    EXPECT_NE(what.find(fifo.string() + ": "), std::string::npos) << what;
    EXPECT_NE(what.find("FIFO"), std::string::npos) << what;
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("polyvox_dir_" + std::to_string(::getpid()) + ".obj");
    std::filesystem::create_directory(dir);
    const std::string folder = refusal([&] { voxelise_mesh_file(dir.string(), {}); });
    std::filesystem::remove(dir);
    EXPECT_NE(folder.find(dir.string() + ": the mesh is a folder"), std::string::npos) << folder;
}

// A prism over an n-gon: two polygons of n vertices and n quads.
std::string prism_obj(int n) {
    std::string obj;
    for (int z = 0; z < 2; ++z)
        for (int k = 0; k < n; ++k)
            obj += "v " + std::to_string(std::cos(2 * M_PI * k / n)) + " " +
                   std::to_string(std::sin(2 * M_PI * k / n)) + " " + std::to_string(z) + "\n";
    std::string bottom = "f", top = "f";
    for (int k = n; k-- > 0;) bottom += " " + std::to_string(k + 1);
    for (int k = 0; k < n; ++k) top += " " + std::to_string(n + k + 1);
    obj += bottom + "\n" + top + "\n";
    for (int k = 0; k < n; ++k) {
        const int next = (k + 1) % n;
        obj += "f " + std::to_string(k + 1) + " " + std::to_string(next + 1) + " " +
               std::to_string(n + next + 1) + " " + std::to_string(n + k + 1) + "\n";
    }
    return obj;
}

TEST(MeshImportHostile, LargePolygonsAreSplitInLinearTimeAndHugeOnesRefused) {
    // Assimp's triangulation was superlinear in a polygon's size (200 000 vertices hung it); the
    // importer splits polygons into fans itself, up to Assimp's 32767 indices per face. (The
    // hostile corpus bounds the time of the 200 000-vertex case; no test here is timed.)
    const ImportedLayer imported = voxelise_mesh_bytes(prism_obj(30000), "prism.obj", at_depth(6));
    // A cylinder of radius 31 voxels and height 31 (the longest side, 2, spans 62 voxels).
    const double expected = M_PI * 31.0 * 31.0 * 31.0;
    EXPECT_NEAR(double(imported.voxels), expected, 0.03 * expected);
    const std::string what =
        refusal([&] { voxelise_mesh_bytes(prism_obj(200000), "prism.obj", at_depth(6)); });
    EXPECT_NE(what.find("prism.obj: "), std::string::npos) << what;
    EXPECT_NE(what.find("200000, but the limit is 32767"), std::string::npos) << what;
}

TEST(MeshImportHostile, HeaderSizesAreCheckedAgainstTheFile) {
    std::string glb = "glTF";
    const uint32_t header[2] = {2, 0xFFFFFFFFu};
    glb.append(reinterpret_cast<const char*>(header), sizeof header);
    glb.append(10, '\0');
    EXPECT_EQ(from_bytes(glb, "lying.glb"),
              "lying.glb: the GLB header says the file is 4294967295 bytes, but it has 22 (truncated?)");
    std::string ply = cube_ply("");
    ply.replace(ply.find("vertex 8"), 8, "vertex 4000000000");
    EXPECT_EQ(
        from_bytes(ply, "claims.ply"),
        "claims.ply: the PLY body ends inside element \"vertex\" 8 of 4000000000 that the header declares "
        "(truncated?)");
    EXPECT_NE(
        from_bytes(std::string(84, '\xff'), "count.stl").find("count.stl: the binary STL header declares"),
        std::string::npos);
}

TEST(MeshImportHostile, EmptyGarbageAndUnknownFilesAreRefused) {
    EXPECT_EQ(from_bytes("", "empty.obj"), "empty.obj: the file is empty");
    std::string garbage(4096, '\0');
    for (size_t i = 0; i < garbage.size(); ++i) garbage[i] = char((i * 7919 + 13) % 256);
    EXPECT_NE(from_bytes(garbage, "garbage.obj").find("garbage.obj: byte "), std::string::npos);
    EXPECT_NE(from_bytes(kCubeObj, "cube.fbx").find("cube.fbx: .fbx is not a mesh format import reads"),
              std::string::npos);
    EXPECT_NE(from_bytes(garbage, "garbage.glb").find("garbage.glb: "), std::string::npos);
    EXPECT_NE(from_bytes(garbage, "garbage.ply").find("garbage.ply: "), std::string::npos);
}

}  // namespace
}  // namespace pv::interchange
