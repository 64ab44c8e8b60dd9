// scene_commands.h — `polyvox export SCENE.pvox --out MODEL.glb|.obj|.ply`: the painted surfaces
// of a scene file as a triangle mesh with vertex colours (docs/export.md), with progress output.
// `polyvox import MODEL --out SCENE.pvox`: a mesh voxelised into a one-layer scene (mesh_import.h).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace pv::app {

struct ExportOptions {
    std::string scene;  // .pvox to read
    std::string out;    // .glb, .obj or .ply to write
    bool include_hidden = false;
    bool quiet = false;
};

struct ImportOptions {
    std::string mesh;  // anything Assimp reads: .obj, .glb/.gltf, .ply, ...
    std::string out;   // .pvox to write
    uint32_t depth = 8;
    bool quiet = false;
};

struct SceneCommandOptions {
    ExportOptions export_mesh;
    ImportOptions import_mesh;
};

// The subcommands add_scene_commands made, to ask which one was parsed.
struct SceneCommands {
    CLI::App* export_mesh = nullptr;
    CLI::App* import_mesh = nullptr;
};

SceneCommands add_scene_commands(CLI::App& app, SceneCommandOptions& options);

// Runs the scene command that was parsed and returns its exit status (0 done, 1 failed, with the
// reason on `err`), or nothing when none was parsed.
std::optional<int> run_scene_commands(const SceneCommands& commands, const SceneCommandOptions& options);

int run_export_command(const ExportOptions& options, std::ostream& out, std::ostream& err);
int run_import_command(const ImportOptions& options, std::ostream& out, std::ostream& err);

}  // namespace pv::app
