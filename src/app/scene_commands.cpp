#include "scene_commands.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>

#include "polyvox/interchange/mesh_export.h"
#include "polyvox/interchange/mesh_import.h"
#include "polyvox/interchange/scene_file.h"

namespace pv::app {

SceneCommands add_scene_commands(CLI::App& app, SceneCommandOptions& o) {
    SceneCommands c;
    c.export_mesh = app.add_subcommand(
        "export", "Write a scene's painted surfaces as a mesh with vertex colours (.glb, .obj, .ply)");
    c.export_mesh->add_option("scene", o.export_mesh.scene, "Scene file (.pvox)")
        ->required()
        ->check(CLI::ExistingFile);
    c.export_mesh
        ->add_option("--out,-o", o.export_mesh.out,
                     "Mesh file to write: .glb (glTF 2.0 binary), .obj or .ply")
        ->required();
    c.export_mesh->add_flag("--hidden", o.export_mesh.include_hidden, "Export hidden layers too");
    c.export_mesh->add_flag("--quiet,-q", o.export_mesh.quiet, "Print nothing but errors");
    c.import_mesh = app.add_subcommand(
        "import", "Voxelise a mesh (.obj, .glb, .ply, ...) into a new one-layer scene file");
    c.import_mesh->add_option("mesh", o.import_mesh.mesh, "Mesh file")->required()->check(CLI::ExistingFile);
    c.import_mesh->add_option("--out,-o", o.import_mesh.out, "Scene file to write (.pvox)")->required();
    c.import_mesh
        ->add_option("--depth", o.import_mesh.depth,
                     "The layer's depth: the mesh's longest side spans 2^depth - 2 voxels")
        ->capture_default_str()
        ->check(CLI::Range(1, 12));
    c.import_mesh->add_flag("--quiet,-q", o.import_mesh.quiet, "Print nothing but errors");
    return c;
}

std::optional<int> run_scene_commands(const SceneCommands& c, const SceneCommandOptions& o) {
    if (c.export_mesh && c.export_mesh->parsed())
        return run_export_command(o.export_mesh, std::cout, std::cerr);
    if (c.import_mesh && c.import_mesh->parsed())
        return run_import_command(o.import_mesh, std::cout, std::cerr);
    return std::nullopt;
}

int run_export_command(const ExportOptions& o, std::ostream& out, std::ostream& err) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    const auto seconds = [&] { return std::chrono::duration<double>(clock::now() - start).count(); };
    try {
        interchange::mesh_format_for(o.out);  // refuse an unknown extension before any work
        const interchange::SceneData scene = interchange::load_scene(o.scene);
        if (!o.quiet)
            out << "export: " << o.scene << ": " << scene.layers.size() << " layers, " << scene.total_nodes()
                << " nodes\n";
        const std::vector<interchange::Mesh> meshes =
            interchange::scene_meshes(scene, o.include_hidden, [&](size_t done, size_t total) {
                if (o.quiet) return;
                const interchange::SceneLayer& l = scene.layers[done - 1];
                out << "export: [" << done << "/" << total << "] layer \"" << l.layer.name << "\""
                    << (l.layer.visible || o.include_hidden ? "" : " (hidden, skipped)") << " (" << seconds()
                    << " s)\n";
            });
        size_t triangles = 0, vertices = 0;
        for (const interchange::Mesh& m : meshes) {
            triangles += m.triangles();
            vertices += m.positions.size();
        }
        if (meshes.empty())
            err << "export: warning: the scene has no painted surface; writing an empty file\n";
        if (!o.quiet) out << "export: writing " << o.out << " ...\n";
        interchange::write_meshes(o.out, meshes);
        if (!o.quiet)
            out << "export: wrote " << o.out << ": " << meshes.size() << " meshes, " << triangles
                << " triangles, " << vertices << " vertices in " << seconds() << " s\n";
        return 0;
    } catch (const std::exception& e) {
        err << "export: " << e.what() << '\n';
        return 1;
    }
}

int run_import_command(const ImportOptions& o, std::ostream& out, std::ostream& err) {
    const auto start = std::chrono::steady_clock::now();
    try {
        if (!o.quiet)
            out << "import: reading and voxelising " << o.mesh << " at depth " << o.depth << " ...\n";
        interchange::ImportOptions options;
        options.depth = o.depth;
        const interchange::ImportedLayer imported = interchange::voxelise_mesh_file(o.mesh, options);
        interchange::SceneData scene;
        scene.layers.push_back(imported.layer);
        scene.selected = imported.layer.layer.id;
        interchange::save_scene(o.out, scene);
        if (!o.quiet)
            out << "import: wrote " << o.out << ": " << imported.triangles << " triangles -> "
                << imported.voxels << " voxels of " << imported.layer.layer.voxel_size * 1000.0f << " mm, "
                << imported.layer.nodes.size() << " nodes in "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
        return 0;
    } catch (const std::exception& e) {
        err << "import: " << e.what() << '\n';
        return 1;
    }
}

}  // namespace pv::app
