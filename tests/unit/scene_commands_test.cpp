// `polyvox export` (src/app/scene_commands.cpp) on the committed version-1 scene: parses, reports
// progress, writes a mesh Assimp reads; unknown formats and broken files are errors with exit 1.
#include <gtest/gtest.h>

#include <assimp/scene.h>
#include <CLI/CLI.hpp>
#include <assimp/Importer.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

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
    std::filesystem::remove(out);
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
