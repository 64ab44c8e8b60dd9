// `polyvox export` (src/app/scene_commands.cpp) on the committed version-1 scene: parses, reports
// progress, writes a mesh Assimp reads and the glTF validator passes; unknown formats, broken files
// and a scene with nothing painted to export are errors with exit 1.
#include <gtest/gtest.h>

#include <assimp/scene.h>
#include <CLI/CLI.hpp>
#include <assimp/Importer.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "gltf_validator.h"
#include "polyvox/interchange/scene_file.h"
#include "scene_commands.h"

namespace pv::app {
namespace {

const std::string kAsset = std::string(POLYVOX_SOURCE_DIR) + "/assets/scenes/v1-sample.pvox";

TEST(SceneCommands, ExportWritesAMeshWithProgress) {
    const std::string out =
        (std::filesystem::temp_directory_path() / "polyvox_scene_commands_test.glb").string();
    CLI::App app;
    SceneCommandOptions options;
    const SceneCommands commands = add_scene_commands(app, options);
    std::vector<std::string> args{out, "--out", kAsset, "export"};  // CLI11 parses a reversed argv
    app.parse(args);
    ASSERT_TRUE(commands.export_mesh->parsed());
    std::ostringstream log, err;
    EXPECT_EQ(run_export_command(options.export_mesh, log, err), 0) << err.str();
    EXPECT_NE(log.str().find("[2/2] layer \"Tilted\""), std::string::npos) << log.str();
    EXPECT_NE(log.str().find("triangles"), std::string::npos) << log.str();
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(out, 0);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    EXPECT_EQ(scene->mNumMeshes, 2u);
    pv::test::expect_valid_gltf(out);
    std::filesystem::remove(out);
}

// A scene whose only painted layer is hidden: nothing to export, said so (with --hidden as the way
// out), exit 1, and the old file untouched; with --hidden it is written.
TEST(SceneCommands, NothingPaintedToExportIsRefused) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "polyvox_scene_commands_nothing";
    fs::remove_all(dir);
    fs::create_directories(dir);
    interchange::SceneData data;
    for (uint32_t id : {1u, 2u}) {
        interchange::SceneLayer l;
        l.layer.id = LayerId{id};
        l.layer.name = id == 1 ? "empty" : "hidden block";
        l.layer.visible = id == 1;
        l.depth = 3;
        pv_node root{};
        root.meta = id == 1 ? PV_META_EMPTY : PV_META_SOLID;
        root.attr[PV_ATTR_COLOUR] = 0xFF4080E6u;
        for (uint32_t& c : root.child) c = PV_NONE;
        l.nodes = {root};
        data.layers.push_back(l);
    }
    const std::string scene = (dir / "scene.pvox").string(), out = (dir / "model.glb").string();
    interchange::save_scene(scene, data);
    std::ofstream(out) << "old";
    std::ostringstream log, err;
    EXPECT_EQ(run_export_command({scene, out, false, true}, log, err), 1);
    EXPECT_NE(
        err.str().find("scene.pvox: nothing to export: no visible layer has a painted surface (1 hidden "
                       "layer is painted; hidden layers are left out unless --hidden)"),
        std::string::npos)
        << err.str();
    std::ifstream old(out);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(old), {}), "old");
    EXPECT_EQ(run_export_command({scene, out, true, true}, log, err), 0) << err.str();
    pv::test::expect_valid_gltf(out);
    data.layers.pop_back();
    interchange::save_scene(scene, data);
    std::ostringstream err2;
    EXPECT_EQ(run_export_command({scene, out, true, true}, log, err2), 1);
    EXPECT_NE(err2.str().find("nothing to export: no layer has a painted surface; "), std::string::npos)
        << err2.str();
    fs::remove_all(dir);
}

TEST(SceneCommands, BadInputIsAnErrorWithExitStatusOne) {
    std::ostringstream log, err;
    EXPECT_EQ(run_export_command({kAsset, "model.fbx", false, true}, log, err), 1);
    EXPECT_NE(err.str().find("unknown mesh format"), std::string::npos) << err.str();
    const std::string broken =
        (std::filesystem::temp_directory_path() / "polyvox_scene_commands_broken.pvox").string();
    std::ofstream(broken) << "not a scene";
    EXPECT_EQ(run_export_command({broken, "model.glb", false, true}, log, err), 1);
    EXPECT_NE(err.str().find("polyvox_scene_commands_broken.pvox"), std::string::npos) << err.str();
    std::filesystem::remove(broken);
}

}  // namespace
}  // namespace pv::app
