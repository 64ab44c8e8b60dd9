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
    std::string out;    // a mesh (.glb, .gltf, .obj, .ply, .stl: mesh_format_for) or voxels (.vox, .vdb)
    bool include_hidden = false;
    bool quiet = false;
    float simplify = 0.0f;         // --simplify: the fraction of triangles to keep; 0: no simplification
    float simplify_error = 2e-2f;  // --simplify-error (SimplifyOptions::max_error): a fraction of the extent
};

struct ImportOptions {
    std::string mesh;  // anything Assimp reads: .obj, .glb/.gltf, .ply, ...
    std::string out;   // .pvox to write
    uint32_t depth = 8;
    bool quiet = false;
    double voxel_size = 0.0;       // --voxel-size, metres; 0: fitted to --depth
    std::string units;             // --units mm|cm|m|in; empty: metres
    double scale = 1.0;            // --scale, after --units
    std::string up = "y";          // --up y|z
    std::string fill = "nonzero";  // --fill nonzero|evenodd (helper C)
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
