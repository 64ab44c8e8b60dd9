// `polyvox import --fill` and the open-mesh warning, through the command line (scene_commands.cpp):
// two overlapping boxes written as an OBJ import as their union, or with `--fill evenodd` as their
// XOR (voxels counted by hand), an unknown rule is refused, and a mesh with a triangle turned over
// imports with a warning that names the file and counts its open edges (counted by hand).
#include <gtest/gtest.h>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scene_commands.h"

namespace {

// An OBJ of boxes [lo, hi] given in units of 1/62 (so a mesh 62 units across fills a depth-6 layer
// with one voxel per unit), twelve triangles each, wound outward; `flip_first` turns the first
// triangle over.
std::string boxes_obj(const std::vector<std::pair<std::array<int, 3>, std::array<int, 3>>>& boxes,
                      bool flip_first = false) {
    std::string obj;
    int base = 1, triangles = 0;
    for (const auto& [lo, hi] : boxes) {
        for (int i = 0; i < 8; ++i) {
            char line[96];
            std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", (i & 1 ? hi[0] : lo[0]) / 62.0,
                          (i & 2 ? hi[1] : lo[1]) / 62.0, (i & 4 ? hi[2] : lo[2]) / 62.0);
            obj += line;
        }
        const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                 {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
        for (const auto& f : faces)
            for (const std::array<int, 3> t :
                 {std::array<int, 3>{f[0], f[1], f[2]}, std::array<int, 3>{f[0], f[2], f[3]}}) {
                const bool flip = flip_first && triangles++ == 0;
                obj += "f " + std::to_string(base + t[0]) + " " + std::to_string(base + t[flip ? 2 : 1]) +
                       " " + std::to_string(base + t[flip ? 1 : 2]) + "\n";
            }
        base += 8;
    }
    return obj;
}

struct Folder {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("polyvox_fill_cli_" + std::to_string(::getpid()));
    Folder() { std::filesystem::create_directories(path); }
    ~Folder() { std::filesystem::remove_all(path); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path / name) << text;
        return (path / name).string();
    }
};

// Parses `args` (as typed after `polyvox`) and runs the import.
int run_import(std::vector<std::string> args, std::string& log, std::string& errors) {
    CLI::App app;
    pv::app::SceneCommandOptions options;
    const pv::app::SceneCommands commands = pv::app::add_scene_commands(app, options);
    std::reverse(args.begin(), args.end());  // CLI11 parses a reversed argv
    try {
        app.parse(args);
    } catch (const CLI::ParseError& e) {
        errors = e.what();
        return 2;
    }
    std::ostringstream out, err;
    const int status = pv::app::run_import_command(options.import_mesh, out, err);
    log = out.str();
    errors = err.str();
    return status;
}

TEST(MeshImportFillCommand, OverlappingBoxesImportAsTheirUnionOrWithEvenOddTheirXor) {
    // 40 x 30 x 30 and 40 x 30 x 30 voxels overlapping in 18 x 22 x 25: 72000 - 9900 in the union,
    // 72000 - 2 x 9900 in the XOR.
    const Folder folder;
    const std::string mesh =
        folder.write("two.obj", boxes_obj({{{0, 0, 0}, {40, 30, 30}}, {{22, 8, 5}, {62, 38, 35}}}));
    const std::string scene = (folder.path / "two.pvox").string();
    std::string log, errors;
    ASSERT_EQ(run_import({"import", mesh, "--out", scene, "--depth", "6"}, log, errors), 0) << errors;
    EXPECT_NE(log.find("-> 62100 voxels"), std::string::npos) << log;
    EXPECT_EQ(errors, "") << "a closed mesh gets no warning";
    ASSERT_EQ(run_import({"import", mesh, "--out", scene, "--depth", "6", "--fill", "evenodd"}, log, errors),
              0)
        << errors;
    EXPECT_NE(log.find("-> 52200 voxels"), std::string::npos) << log;
    ASSERT_EQ(run_import({"import", mesh, "--out", scene, "--depth", "6", "--fill", "nonzero"}, log, errors),
              0)
        << errors;
    EXPECT_NE(log.find("-> 62100 voxels"), std::string::npos) << log;
    EXPECT_EQ(run_import({"import", mesh, "--out", scene, "--fill", "xor"}, log, errors), 2);
    EXPECT_NE(errors.find("--fill"), std::string::npos) << errors;
}

TEST(MeshImportFillCommand, AnOpenMeshImportsWithAWarningThatSaysWhatWasDone) {
    // One triangle of a 62 x 20 x 10 box turned over: its three edges are each used twice the same
    // way. Even-odd fills the whole box.
    const Folder folder;
    const std::string mesh = folder.write("flipped.obj", boxes_obj({{{0, 0, 0}, {62, 20, 10}}}, true));
    const std::string scene = (folder.path / "flipped.pvox").string();
    std::string log, errors;
    ASSERT_EQ(run_import({"import", mesh, "--out", scene, "--depth", "6", "-q"}, log, errors), 0) << errors;
    EXPECT_NE(errors.find("import: warning: " + mesh + ": the mesh is not closed (3 open edges"),
              std::string::npos)
        << errors;
    EXPECT_NE(errors.find("winding rule along z"), std::string::npos) << errors;
    ASSERT_EQ(run_import({"import", mesh, "--out", scene, "--depth", "6", "--fill", "evenodd"}, log, errors),
              0)
        << errors;
    EXPECT_NE(errors.find("the mesh is not closed (3 open edges"), std::string::npos) << errors;
    EXPECT_NE(errors.find("even-odd rule along z"), std::string::npos) << errors;
    EXPECT_NE(log.find("-> 12400 voxels"), std::string::npos) << log;
}

}  // namespace
