// mesh_write_test.cpp — write_meshes writes whole files or none: a full disk (a file size limit,
// as `ulimit -f` sets) leaves the old .obj/.ply/.glb/.gltf/.stl as it was, a .gltf's .bin too; a
// symlink is followed and kept; a file's mode is kept; the .obj's .mtl and the .gltf's .bin are
// written beside them.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "gltf_validator.h"
#include "polyvox/interchange/mesh_export.h"

namespace pv::interchange {
namespace {

namespace fs = std::filesystem;

Mesh cube_mesh() {
    std::vector<LeafVoxel> voxels;
    for (uint32_t i = 0; i < 6; ++i)
        for (uint32_t j = 0; j < 6; ++j)
            for (uint32_t k = 0; k < 6; ++k) {
                LeafVoxel v{};
                v.i = i;
                v.j = j;
                v.k = k;
                voxels.push_back(v);
            }
    return extract_surface(voxels, nullptr);
}

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

class MeshWriteTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("polyvox_mesh_write_test_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(MeshWriteTest, FullDiskKeepsTheOldFile) {
    const Mesh m = cube_mesh();
    for (const char* name : {"model.obj", "model.ply", "model.glb", "model.gltf", "model.stl"}) {
        const fs::path p = dir_ / name;
        std::ofstream(p) << "old";
        std::ofstream(dir_ / "model.bin") << "old";
        struct rlimit old_limit {};
        ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
        struct rlimit small = old_limit;
        small.rlim_cur = 2048;  // the cube's mesh is larger in every format
        ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
        std::string message;
        try {
            write_meshes(p.string(), {m});
        } catch (const MeshExportError& e) {
            message = e.what();
        }
        ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &old_limit), 0);
        // A .gltf's buffer is the larger file, written first: that is the one that fails.
        const fs::path failed = p.extension() == ".gltf" ? dir_ / "model.bin" : p;
        EXPECT_NE(message.find(failed.string() + ": writing failed: File too large"), std::string::npos)
            << name << ": " << message;
        EXPECT_EQ(read(p), "old") << name;
        EXPECT_EQ(read(dir_ / "model.bin"), "old") << name;
    }
}

TEST_F(MeshWriteTest, SymlinkFollowedModeKeptMtlBeside) {
    const Mesh m = cube_mesh();
    fs::create_directories(dir_ / "real");
    std::ofstream(dir_ / "real" / "model.glb") << "old";
    fs::permissions(dir_ / "real" / "model.glb", fs::perms::owner_read | fs::perms::owner_write);
    fs::create_symlink("real/model.glb", dir_ / "model.glb");
    write_meshes((dir_ / "model.glb").string(), {m});
    EXPECT_TRUE(fs::is_symlink(dir_ / "model.glb"));
    EXPECT_EQ(read(dir_ / "real" / "model.glb").substr(0, 4), "glTF");
    EXPECT_EQ(fs::status(dir_ / "real" / "model.glb").permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write);
    pv::test::expect_valid_gltf((dir_ / "model.glb").string());

    write_meshes((dir_ / "model.obj").string(), {m});
    const std::string obj = read(dir_ / "model.obj");
    EXPECT_NE(obj.find("mtllib model.mtl"), std::string::npos) << obj.substr(0, 200);
    EXPECT_NE(read(dir_ / "model.mtl").find("newmtl"), std::string::npos);

    write_meshes((dir_ / "model.gltf").string(), {m});
    EXPECT_NE(read(dir_ / "model.gltf").find("\"model.bin\""), std::string::npos)
        << read(dir_ / "model.gltf").substr(0, 400);
    EXPECT_GT(fs::file_size(dir_ / "model.bin"), 10000u);
    pv::test::expect_valid_gltf((dir_ / "model.gltf").string());
    int entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
    EXPECT_EQ(entries, 6)
        << "real/, model.glb, model.obj, model.mtl, model.gltf, model.bin and no temporaries";
}

}  // namespace
}  // namespace pv::interchange
