#include "scene_commands.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>

#include "polyvox/core/files.h"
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
    // The mesh is checked by the importer itself (a regular file, its size), with its own messages.
    c.import_mesh->add_option("mesh", o.import_mesh.mesh, "Mesh file (.obj, .ply, .stl, .glb, .gltf)")
        ->required();
    c.import_mesh->add_option("--out,-o", o.import_mesh.out, "Scene file to write (.pvox)")->required();
    c.import_mesh
        ->add_option("--depth", o.import_mesh.depth,
                     "The layer's depth: the mesh's longest side spans 2^depth - 2 voxels")
        ->capture_default_str()
        ->check(CLI::Range(interchange::kMinImportDepth, interchange::kMaxImportDepth));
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
        // Refuse an output that cannot be written, or an unknown extension, before any work. The
        // writer then replaces the file atomically: a full disk leaves the old one.
        check_output_path(o.out, "--out");
        interchange::mesh_format_for(o.out);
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
            if (m.coarsened)
                err << "export: warning: layer \"" << m.name << "\" has more than "
                    << interchange::kMaxExportFaces
                    << " voxel faces at full detail; it was contoured at depth " << m.exported_depth << " of "
                    << m.depth << " (each voxel " << (1u << (m.depth - m.exported_depth))
                    << " times larger)\n";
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
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    const auto seconds = [&] { return std::chrono::duration<double>(clock::now() - start).count(); };
    try {
        // The output is checked before any work, so a long import never ends in a refusal to write.
        check_output_path(o.out, "--out");
        std::error_code ec;
        if (std::filesystem::equivalent(o.mesh, o.out, ec))
            throw std::runtime_error("--out: " + o.out + " is the mesh being imported");
        if (!o.quiet)
            out << "import: reading and voxelising " << o.mesh << " at depth " << o.depth << " ...\n";
        interchange::ImportOptions options;
        options.depth = o.depth;
        // Progress for long imports: a line at most every second, from the second second on.
        double next_line = 1.0;
        if (!o.quiet)
            options.progress = [&](std::string_view stage, double done) {
                const double now = seconds();
                if (now < next_line) return;
                next_line = now + 1.0;
                char line[96];
                std::snprintf(line, sizeof line, "import: %.*s %d%% (%.1f s)\n", int(stage.size()),
                              stage.data(), int(std::clamp(done, 0.0, 1.0) * 100.0), now);
                out << line << std::flush;
            };
        const interchange::ImportedLayer imported = interchange::voxelise_mesh_file(o.mesh, options);
        interchange::SceneData scene;
        scene.layers.push_back(imported.layer);
        scene.selected = imported.layer.layer.id;
        if (!o.quiet) out << "import: writing " << o.out << " ..." << std::endl;
        interchange::save_scene(o.out, scene);
        if (!o.quiet)
            out << "import: wrote " << o.out << ": " << imported.triangles << " triangles -> "
                << imported.voxels << " voxels of " << imported.layer.layer.voxel_size * 1000.0f << " mm, "
                << imported.layer.nodes.size() << " nodes in " << seconds() << " s\n";
        return 0;
    } catch (const std::bad_alloc&) {
        err << "import: " << o.mesh << ": out of memory (a lower --depth needs less)\n";
        return 1;
    } catch (const std::exception& e) {
        err << "import: " << e.what() << '\n';
        return 1;
    }
}

}  // namespace pv::app
