#include "scene_commands.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>

#include "cli_numbers.h"
#include "polyvox/core/files.h"
#include "polyvox/interchange/mesh_export.h"
#include "polyvox/interchange/mesh_import.h"
#include "polyvox/interchange/mesh_simplify.h"
#include "polyvox/interchange/scene_file.h"
#include "polyvox/interchange/vdb_export.h"
#include "polyvox/interchange/vox_export.h"

namespace pv::app {

SceneCommands add_scene_commands(CLI::App& app, SceneCommandOptions& o) {
    SceneCommands c;
    c.export_mesh = app.add_subcommand(
        "export",
        "Write a scene's painted surfaces as a mesh with vertex colours (.glb, .gltf, .obj, .ply, .stl)");
    c.export_mesh->add_option("scene", o.export_mesh.scene, "Scene file (.pvox)")
        ->required()
        ->check(CLI::ExistingFile);
    c.export_mesh
        ->add_option("--out,-o", o.export_mesh.out,
                     "Mesh file to write: .glb (glTF 2.0 binary), .gltf (glTF 2.0 with its .bin beside it), "
                     ".obj (with its .mtl), .ply or .stl (binary, metres, no colour); or the voxels "
                     "themselves: .vox (MagicaVoxel) or .vdb (OpenVDB, when the build has it)")
        ->required();
    c.export_mesh->add_flag("--hidden", o.export_mesh.include_hidden, "Export hidden layers too");
    c.export_mesh
        ->add_option("--simplify", o.export_mesh.simplify,
                     "Simplify each mesh to this fraction of its triangles (0 < RATIO <= 1), within "
                     "--simplify-error, keeping it closed")
        ->check(CLI::Validator(
            [](const std::string& text) {
                const std::string bad = "--simplify must be a fraction of the triangles, 0 < RATIO <= 1";
                try {
                    size_t end = 0;
                    const double ratio = std::stod(text, &end);
                    return end == text.size() && ratio > 0.0 && ratio <= 1.0 ? std::string() : bad;
                } catch (const std::exception&) {
                    return bad;
                }
            },
            "RATIO in (0, 1]"));
    c.export_mesh
        ->add_option("--simplify-error", o.export_mesh.simplify_error,
                     "The deviation --simplify may make, as a fraction of the mesh's extent")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    c.export_mesh->add_flag("--quiet,-q", o.export_mesh.quiet, "Print nothing but errors");
    c.import_mesh = app.add_subcommand(
        "import", "Voxelise a mesh (.obj, .glb, .ply, ...) into a new one-layer scene file");
    // The mesh is checked by the importer itself (a regular file, its size), with its own messages.
    c.import_mesh->add_option("mesh", o.import_mesh.mesh, "Mesh file (.obj, .ply, .stl, .glb, .gltf)")
        ->required();
    c.import_mesh->add_option("--out,-o", o.import_mesh.out, "Scene file to write (.pvox)")->required();
    CLI::Option* depth =
        c.import_mesh
            ->add_option("--depth", o.import_mesh.depth,
                         "The layer's depth: the mesh's longest side spans 2^depth - 2 voxels")
            ->capture_default_str()
            ->check(CLI::Range(interchange::kMinImportDepth, interchange::kMaxImportDepth));
    c.import_mesh
        ->add_option("--voxel-size", o.import_mesh.voxel_size,
                     "The voxel's size in metres, instead of --depth: the depth is then the smallest that "
                     "holds the mesh")
        ->check(positive_number_problem, "SIZE > 0")
        ->excludes(depth);
    c.import_mesh
        ->add_option("--units", o.import_mesh.units,
                     "The mesh's unit, converted to metres: mm, cm, m or in (default: mm for STL, m for "
                     "the rest; glTF is in metres by its specification)")
        ->check(CLI::IsMember({"mm", "cm", "m", "in"}));
    c.import_mesh->add_option("--scale", o.import_mesh.scale, "Multiplies the mesh's size (after --units)")
        ->check(positive_number_problem, "FACTOR > 0");
    c.import_mesh
        ->add_option("--up", o.import_mesh.up,
                     "The mesh's up axis: y (default, glTF's) or z (most CAD and 3D-printing files); a Z-up "
                     "mesh is turned so its +z is up")
        ->capture_default_str()
        ->check(CLI::IsMember({"y", "z"}));
    c.import_mesh
        ->add_option("--fill", o.import_mesh.fill,
                     "Which voxels are inside: nonzero (where the winding number along z is not 0, so "
                     "overlapping parts fill as their union) or evenodd (between pairs of crossings)")
        ->capture_default_str()
        ->check(CLI::IsMember({"nonzero", "evenodd"}));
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

namespace {

// --simplify: each mesh simplified, with a line saying by how much.
void simplify_meshes(std::vector<interchange::Mesh>& meshes, const ExportOptions& o, std::ostream& out,
                     std::ostream& err) {
    for (interchange::Mesh& m : meshes) {
        const interchange::SimplifyReport r =
            interchange::simplify_mesh(m, {.ratio = o.simplify, .max_error = o.simplify_error});
        if (r.kept_input)
            err << "export: warning: layer \"" << m.name << "\" would not have stayed closed simplified; "
                << "it is written as it was\n";
        else if (!o.quiet) {
            char deviation[32];
            std::snprintf(deviation, sizeof deviation, "%.2f mm", r.error * 1000.0);
            out << "export: layer \"" << m.name << "\" simplified: " << r.triangles_before << " -> "
                << r.triangles_after << " triangles, deviation at most " << deviation << "\n";
        }
    }
}

}  // namespace

namespace {

// .vox and .vdb hold the voxels themselves, not a surface (vox_export.h, vdb_export.h): one line per
// layer written, and a warning for whatever the format cannot hold.
int run_voxel_export_command(const ExportOptions& o, std::ostream& out, std::ostream& err) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    const auto seconds = [&] { return std::chrono::duration<double>(clock::now() - start).count(); };
    const auto coarsened = [&](const std::string& name, uint32_t level, uint32_t depth, const char* why) {
        err << "export: warning: layer \"" << name << "\" " << why << "; it was written at depth " << level
            << " of " << depth << " (each voxel " << (uint64_t{1} << (depth - level)) << " times larger)\n";
    };
    try {
        check_output_path(o.out, "--out");
        const bool vox = interchange::is_vox_path(o.out);
        if (!vox) interchange::require_vdb_export(o.out);
        if (o.simplify > 0.0f)
            err << "export: warning: --simplify applies to meshes; voxels are written as painted\n";
        const interchange::SceneData scene = interchange::load_scene(o.scene);
        if (!o.quiet)
            out << "export: " << o.scene << ": " << scene.layers.size() << " layers, " << scene.total_nodes()
                << " nodes\n";
        uint64_t voxels = 0;
        if (vox) {
            const interchange::VoxExport r = interchange::write_vox(o.out, scene, o.include_hidden);
            for (const interchange::VoxLayerReport& l : r.layers) {
                voxels += l.voxels;
                if (!o.quiet)
                    out << "export: layer \"" << l.name << "\": " << l.voxels << " voxels of "
                        << l.voxel_metres * 1000.0 << " mm in " << l.models << " models\n";
                if (l.coarsened)
                    coarsened(l.name, l.level, l.depth,
                              "is larger than a .vox layer holds (2^24 voxels, 2048 a side)");
                if (l.rotated)
                    err << "export: warning: layer \"" << l.name
                        << "\" is rotated; .vox models are not, so it is written unrotated\n";
            }
            if (r.mixed_voxel_sizes)
                err << "export: warning: the layers' voxels differ in size; .vox has one size, so each layer "
                       "keeps its own voxel count and only its position is scaled\n";
            if (r.distinct_colours > r.palette_colours)
                err << "export: warning: " << r.distinct_colours << " colours quantised to a palette of "
                    << r.palette_colours << "; the largest error is " << r.largest_colour_error
                    << "/255 in a channel\n";
            if (!o.quiet)
                out << "export: wrote " << o.out << ": " << r.layers.size() << " layers, " << voxels
                    << " voxels, " << r.palette_colours << " colours in " << seconds() << " s\n";
        } else {
            const interchange::VdbExport r = interchange::write_vdb(o.out, scene, o.include_hidden);
            for (const interchange::VdbLayerReport& l : r.layers) {
                voxels += l.voxels;
                if (!o.quiet)
                    out << "export: layer \"" << l.name << "\": grids \"" << l.density_grid << "\" and \""
                        << l.colour_grid << "\", " << l.voxels << " voxels of " << l.voxel_metres * 1000.0
                        << " mm\n";
                if (l.coarsened)
                    coarsened(l.name, l.level, l.depth, "needs more than 512 MiB of OpenVDB grids");
            }
            if (!o.quiet)
                out << "export: wrote " << o.out << ": " << 2 * r.layers.size() << " grids, " << voxels
                    << " voxels, " << r.file_bytes << " bytes in " << seconds() << " s\n";
        }
        return 0;
    } catch (const std::bad_alloc&) {
        err << "export: " << o.out << ": out of memory\n";
        return 1;
    } catch (const std::exception& e) {
        err << "export: " << e.what() << '\n';
        return 1;
    }
}

}  // namespace

int run_export_command(const ExportOptions& o, std::ostream& out, std::ostream& err) {
    if (interchange::is_vox_path(o.out) || interchange::is_vdb_path(o.out))
        return run_voxel_export_command(o, out, err);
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
        std::vector<interchange::Mesh> meshes =
            interchange::scene_meshes(scene, o.include_hidden, [&](size_t done, size_t total) {
                if (o.quiet) return;
                const interchange::SceneLayer& l = scene.layers[done - 1];
                out << "export: [" << done << "/" << total << "] layer \"" << l.layer.name << "\""
                    << (l.layer.visible || o.include_hidden ? "" : " (hidden, skipped)") << " (" << seconds()
                    << " s)\n";
            });
        if (o.simplify > 0.0f) simplify_meshes(meshes, o, out, err);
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
        // Nothing painted is refused, not written as an empty file: a pipeline would take that for a
        // model. The old file stays.
        if (meshes.empty()) {
            const size_t hidden = o.include_hidden ? 0 : interchange::painted_hidden_layers(scene);
            err << "export: " << o.scene << ": nothing to export: no " << (o.include_hidden ? "" : "visible ")
                << "layer has a painted surface";
            if (hidden > 0)
                err << " (" << hidden << " hidden layer" << (hidden == 1 ? " is" : "s are")
                    << " painted; hidden layers are left out unless --hidden)";
            err << "; " << o.out << " was not written\n";
            return 1;
        }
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

namespace {

std::string millimetres(double metres) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g mm", metres * 1000.0);
    return text;
}

// "120 x 80 x 40 mm", or "0.120 x 0.040 x 0.080 m": metres with three decimals from 0.1 to 100 m,
// else four digits.
std::string size_text(const glm::dvec3& size, const std::string& unit) {
    const double longest = std::max({size.x, size.y, size.z});
    const bool small = longest < 0.1 || longest >= 100.0;
    char text[128];
    const char* f = unit == "m" && !small ? "%.3f x %.3f x %.3f %s" : "%.4g x %.4g x %.4g %s";
    std::snprintf(text, sizeof text, f, size.x, size.y, size.z, unit.c_str());
    return text;
}

}  // namespace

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
        interchange::ImportOptions options;
        options.depth = o.depth;
        options.voxel_size = o.voxel_size;
        // Without --units, the format's own unit (STL: millimetres).
        const std::string units = o.units.empty() ? interchange::default_mesh_unit(o.mesh) : o.units;
        options.scale = o.scale * interchange::metres_per_unit(units).value_or(1.0);
        options.up = o.up == "z" ? interchange::UpAxis::kZ : interchange::UpAxis::kY;
        options.fill =
            o.fill == "evenodd" ? interchange::FillRule::kEvenOdd : interchange::FillRule::kNonZero;
        if (!o.quiet)
            out << "import: reading and voxelising " << o.mesh << " at "
                << (o.voxel_size > 0.0 ? "a voxel of " + millimetres(o.voxel_size)
                                       : "depth " + std::to_string(o.depth))
                << " ...\n";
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
        for (const std::string& warning : imported.warnings)
            err << "import: warning: " << o.mesh << ": " << warning << '\n';
        if (!o.quiet)
            out << "import: " << o.mesh << ": " << size_text(imported.mesh_size, units) << " -> "
                << size_text(imported.size, "m") << ", depth " << imported.layer.depth << ", voxel "
                << millimetres(imported.layer.layer.voxel_size)
                << (imported.textures ? ", " + std::to_string(imported.textures) + " texture" +
                                            (imported.textures == 1 ? "" : "s") + " sampled"
                                      : std::string())
                << "\n";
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
