// Mesh import: a closed mesh becomes a solid layer of voxels with its colours, a compacted SVO a
// scene file can hold; bad meshes are refused with the reason. Units and axes (a Z-up millimetre
// box comes in upright at its size), --voxel-size, and base-colour textures (glTF beside its PNG,
// GLB embedded, OBJ map_Kd), with glTF's linear colours encoded to sRGB.
//
// Expected values come from elsewhere: sizes and quadrants worked out by hand from the files the
// tests write, sRGB bytes from the IEC 61966-2-1 formula evaluated by hand (linear 0.25 is sRGB
// 0.5371, byte 137), PNGs written with libpng (the importer decodes with stb_image).
#include <gtest/gtest.h>
#include <png.h>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "polyvox/interchange/layer.h"
#include "polyvox/interchange/mesh_export.h"
#include "polyvox/interchange/mesh_import.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "scene_commands.h"

// JPEGs for the texture test, written with stb_image_write (the importer reads with stb_image, a
// separate decoder); third-party code, so without the project's warnings.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wpedantic"
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace pv::interchange {
namespace {

// The twelve triangles of the cube [0, 1]^3, wound outward, one colour.
void cube(std::vector<glm::vec3>& p, std::vector<glm::vec4>& c, glm::vec4 colour) {
    const glm::vec3 v[8] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                            {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces)
        for (int t : {0, 2}) {
            p.push_back(v[f[0]]);
            p.push_back(v[f[t + 1 - (t ? 1 : 0)]]);
            p.push_back(v[f[t + 2 - (t ? 1 : 0)]]);
        }
    c.assign(p.size(), colour);
}

// Every leaf voxel of an imported layer (through a snapshot made of its compacted nodes).
std::vector<LeafVoxel> voxels_of(const ImportedLayer& imported) {
    VoxelStateSnapshot s;
    s.nodes = imported.layer.nodes;
    return leaf_voxels(s, 0, imported.layer.depth);
}

ImportOptions at_depth(uint32_t depth) {
    ImportOptions o;
    o.depth = depth;
    return o;
}

TEST(MeshImport, AClosedCubeBecomesASolidBlockOfItsColour) {
    std::vector<glm::vec3> p;
    std::vector<glm::vec4> c;
    cube(p, c, {1, 0, 0, 1});
    const ImportedLayer imported =
        voxelise_triangles(p, c, {.depth = 5, .name = "cube", .colour = {}, .progress = {}});
    EXPECT_EQ(imported.triangles, 12u);
    // The longest side spans 2^5 - 2 = 30 voxels: a 30^3 block, one voxel in from the grid's edge.
    EXPECT_EQ(imported.voxels, 27000u);
    EXPECT_NEAR(imported.layer.layer.voxel_size, 1.0f / 30.0f, 1e-6f);
    EXPECT_EQ(check_compacted(imported.layer.nodes, 5), "");
    EXPECT_LT(imported.layer.nodes.size(), 27000u / 3) << "the solid interior should collapse";
    const auto voxels = voxels_of(imported);
    ASSERT_EQ(voxels.size(), 27000u);
    for (const LeafVoxel& v : voxels) {
        ASSERT_GE(v.i, 1u);
        ASSERT_LE(v.i, 30u);
        ASSERT_EQ(v.rgba & 0xFFFFFFu, 0x0000FFu) << "red";
    }
}

TEST(MeshImport, AnExportedSphereComesBackAsTheSameBall) {
    // A ball of radius 10 voxels, exported as a mesh, imported at a depth that keeps its size.
    std::vector<LeafVoxel> ball;
    for (uint32_t k = 0; k < 32; ++k)
        for (uint32_t j = 0; j < 32; ++j)
            for (uint32_t i = 0; i < 32; ++i) {
                const float dx = float(i) + 0.5f - 16, dy = float(j) + 0.5f - 16, dz = float(k) + 0.5f - 16;
                if (dx * dx + dy * dy + dz * dz <= 100.0f) ball.push_back({i, j, k, 0xFF2080E0u, {0, 0, 0}});
            }
    const Mesh mesh = extract_surface(ball, nullptr);
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / ("polyvox_import_" + std::to_string(::getpid()) + ".ply");
    write_meshes(file.string(), {mesh});
    const ImportedLayer imported = voxelise_mesh_file(file.string(), at_depth(5));
    std::filesystem::remove(file);
    EXPECT_EQ(imported.layer.layer.name, file.stem().string());
    const double expected =
        4.0 / 3.0 * M_PI * 1000.0 * std::pow(30.0 / 20.0, 3);  // rescaled to 30 voxels across
    EXPECT_NEAR(double(imported.voxels), expected, 0.1 * expected);
    size_t coloured = 0;
    for (const LeafVoxel& v : voxels_of(imported))
        coloured += (v.rgba & 0xFFFFFFu) == 0x8020E0u || (v.rgba & 0xFFFFFFu) == 0x2080E0u;
    EXPECT_GT(double(coloured), 0.9 * double(imported.voxels)) << "the vertex colours come through";
}

TEST(MeshImport, RefusesWhatCannotBeVoxelised) {
    std::vector<glm::vec3> p;
    std::vector<glm::vec4> c;
    EXPECT_THROW(voxelise_triangles(p, c, {}), MeshImportError);
    cube(p, c, {1, 1, 1, 1});
    p[4].x = std::nanf("");
    try {
        voxelise_triangles(p, c, {});
        FAIL() << "a NaN vertex was accepted";
    } catch (const MeshImportError& e) {
        EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos) << e.what();
    }
    try {
        voxelise_mesh_file("/nonexistent/model.obj", {});
        FAIL() << "a missing file was accepted";
    } catch (const MeshImportError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/model.obj"), std::string::npos) << e.what();
    }
}

// ---- Units, axes and the voxel size -------------------------------------------------------

// A folder of its own for the files one test writes, removed afterwards.
struct TempFolder {
    std::filesystem::path path;
    explicit TempFolder(const std::string& name)
        : path(std::filesystem::temp_directory_path() /
               ("polyvox_import_" + name + "_" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~TempFolder() { std::filesystem::remove_all(path); }
    std::string write(const std::string& name, const std::string& bytes) const {
        const std::string file = (path / name).string();
        std::ofstream(file, std::ios::binary) << bytes;
        return file;
    }
};

// The box [0, x] x [0, y] x [0, z] as an OBJ of six quads, wound outward.
std::string box_obj(double x, double y, double z) {
    std::ostringstream s;
    for (int k = 0; k < 8; ++k)
        s << "v " << (k & 1 ? x : 0) << ' ' << (k & 2 ? y : 0) << ' ' << (k & 4 ? z : 0) << '\n';
    s << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
    return s.str();
}

// The world-space box the layer's filled voxels cover, through the layer's transform.
struct Bounds {
    glm::vec3 lo{1e30f}, hi{-1e30f};
};
Bounds world_bounds(const ImportedLayer& imported) {
    glm::uvec3 lo(~0u), hi(0u);
    for (const LeafVoxel& v : voxels_of(imported)) {
        lo = glm::min(lo, glm::uvec3(v.i, v.j, v.k));
        hi = glm::max(hi, glm::uvec3(v.i, v.j, v.k));
    }
    return {world_from_layer(imported.layer.layer, glm::vec3(lo)),
            world_from_layer(imported.layer.layer, glm::vec3(hi + 1u))};
}

void expect_bounds(const ImportedLayer& imported, glm::vec3 lo, glm::vec3 hi) {
    const Bounds b = world_bounds(imported);
    const float voxel = imported.layer.layer.voxel_size;
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(b.lo[a], lo[a], voxel) << "axis " << a;
        EXPECT_NEAR(b.hi[a], hi[a], voxel) << "axis " << a;
    }
}

TEST(MeshImportUnits, AZUpMillimetreBoxComesInUprightAtItsRealSize) {
    // 120 x 80 x 40 mm lying on its 120 x 80 face with z up (a CAD or 3D-printing file). Turned
    // Y-up by a rotation (+z -> +y, +y -> -z), in metres: x 0..0.120, y 0..0.040, z -0.080..0.
    const TempFolder folder("zup");
    const std::string file = folder.write("part.obj", box_obj(120, 80, 40));
    ImportOptions options;
    options.depth = 7;
    options.scale = 0.001;
    options.up = UpAxis::kZ;
    const ImportedLayer imported = voxelise_mesh_file(file, options);
    expect_bounds(imported, {0, 0, -0.080f}, {0.120f, 0.040f, 0});
    EXPECT_NEAR(imported.layer.layer.voxel_size, 0.120 / 126, 1e-7);
    EXPECT_NEAR(imported.size.x, 0.120, 1e-6);
    EXPECT_NEAR(imported.size.y, 0.040, 1e-6) << "upright: its 40 mm side is the height";
    EXPECT_NEAR(imported.size.z, 0.080, 1e-6);
    EXPECT_NEAR(imported.mesh_size.y, 80.0, 1e-3) << "the size in the file's own units and axes";
    // The bounds above tell the rotation from a mirror (x, z, y), which would put z at 0..0.080.
    EXPECT_NEAR(double(imported.voxels) * std::pow(imported.layer.layer.voxel_size, 3), 0.120 * 0.080 * 0.040,
                0.03 * 0.120 * 0.080 * 0.040);
}

// Parses `args` (as typed after `polyvox`) into the scene commands and runs the one parsed.
int run_cli(std::vector<std::string> args, std::string& log, std::string& errors) {
    CLI::App app;
    pv::app::SceneCommandOptions options;
    const pv::app::SceneCommands commands = pv::app::add_scene_commands(app, options);
    std::reverse(args.begin(), args.end());  // CLI11 parses a reversed argv
    std::ostringstream out, err;
    try {
        app.parse(args);
    } catch (const CLI::ParseError& e) {
        errors = e.what();
        return 2;
    }
    const int status = commands.import_mesh->parsed()
                           ? pv::app::run_import_command(options.import_mesh, out, err)
                           : pv::app::run_export_command(options.export_mesh, out, err);
    log = out.str();
    errors = err.str();
    return status;
}

TEST(MeshImportUnits, TheCommandLineConvertsInchesAndSaysTheSize) {
    // A 1-inch cube is 0.0254 m (the inch is defined as 25.4 mm); --scale 2 makes it 0.0508.
    const TempFolder folder("inch");
    const std::string mesh = folder.write("cube.obj", box_obj(1, 1, 1));
    const std::string scene = (folder.path / "cube.pvox").string();
    std::string log, errors;
    ASSERT_EQ(run_cli({"import", mesh, "--out", scene, "--units", "in", "--depth", "6"}, log, errors), 0)
        << errors;
    EXPECT_NE(
        log.find("import: " + mesh + ": 1 x 1 x 1 in -> 0.0254 x 0.0254 x 0.0254 m, depth 6, voxel 0.41 mm"),
        std::string::npos)
        << log;
    const ImportedLayer imported = [&] {
        ImportOptions o;
        o.depth = 6;
        o.scale = 2 * 0.0254;
        return voxelise_mesh_file(mesh, o);
    }();
    expect_bounds(imported, glm::vec3(0), glm::vec3(0.0508f));
    ASSERT_EQ(run_cli({"import", mesh, "--out", scene, "--units", "in", "--scale", "2", "--depth", "6"}, log,
                      errors),
              0)
        << errors;
    EXPECT_NE(log.find("-> 0.0508 x 0.0508 x 0.0508 m"), std::string::npos) << log;
}

TEST(MeshImportUnits, AnStlIsTakenInMillimetresUnlessTheUnitsSayOtherwise) {
    // An ASCII STL of the box [0, 30] x [0, 20] x [0, 10]: 30 mm long by default, 30 m with --units m.
    std::string stl = "solid box\n";
    const double v[8][3] = {{0, 0, 0},  {30, 0, 0},  {0, 20, 0},  {30, 20, 0},
                            {0, 0, 10}, {30, 0, 10}, {0, 20, 10}, {30, 20, 10}};
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces)
        for (const auto& t : {std::array<int, 3>{f[0], f[1], f[2]}, std::array<int, 3>{f[0], f[2], f[3]}}) {
            stl += "facet normal 0 0 0\nouter loop\n";
            for (int k : t)
                stl += "vertex " + std::to_string(v[k][0]) + " " + std::to_string(v[k][1]) + " " +
                       std::to_string(v[k][2]) + "\n";
            stl += "endloop\nendfacet\n";
        }
    stl += "endsolid box\n";
    const TempFolder folder("stl");
    const std::string mesh = folder.write("box.stl", stl);
    const std::string scene = (folder.path / "box.pvox").string();
    std::string log, errors;
    ASSERT_EQ(run_cli({"import", mesh, "--out", scene, "--depth", "6"}, log, errors), 0) << errors;
    EXPECT_NE(log.find(": 30 x 20 x 10 mm -> 0.03 x 0.02 x 0.01 m, depth 6"), std::string::npos) << log;
    ASSERT_EQ(run_cli({"import", mesh, "--out", scene, "--depth", "6", "--units", "m"}, log, errors), 0)
        << errors;
    EXPECT_NE(log.find(": 30.000 x 20.000 x 10.000 m -> 30.000 x 20.000 x 10.000 m, depth 6"),
              std::string::npos)
        << log;
}

TEST(MeshImportUnits, TheCommandLineRefusesDepthsAndUnitsItCannotUse) {
    const TempFolder folder("cli");
    const std::string mesh = folder.write("cube.obj", box_obj(1, 1, 1));
    const std::string scene = (folder.path / "cube.pvox").string();
    std::string log, errors;
    EXPECT_EQ(run_cli({"import", mesh, "--out", scene, "--depth", "1"}, log, errors), 2);
    EXPECT_NE(errors.find("--depth"), std::string::npos) << errors;
    EXPECT_EQ(run_cli({"import", mesh, "--out", scene, "--depth", "13"}, log, errors), 2);
    EXPECT_EQ(run_cli({"import", mesh, "--out", scene, "--units", "ft"}, log, errors), 2);
    EXPECT_NE(errors.find("--units"), std::string::npos) << errors;
    EXPECT_EQ(run_cli({"import", mesh, "--out", scene, "--up", "x"}, log, errors), 2);
    EXPECT_EQ(run_cli({"import", mesh, "--out", scene, "--scale", "-1"}, log, errors), 2);
    EXPECT_EQ(run_cli({"import", mesh, "--out", scene, "--depth", "6", "--voxel-size", "0.01"}, log, errors),
              2)
        << "--depth and --voxel-size are alternatives";
    EXPECT_FALSE(std::filesystem::exists(scene));
}

TEST(MeshImportUnits, AVoxelSizeChoosesTheDepthThatHoldsTheMesh) {
    // 0.1 m at 1 mm is 100 voxels: depth 6 holds 62, depth 7 holds 126.
    const TempFolder folder("voxel");
    const std::string file = folder.write("cube.obj", box_obj(0.1, 0.05, 0.1));
    ImportOptions options;
    options.voxel_size = 0.001;
    const ImportedLayer imported = voxelise_mesh_file(file, options);
    EXPECT_EQ(imported.layer.depth, 7u);
    EXPECT_FLOAT_EQ(imported.layer.layer.voxel_size, 0.001f);
    EXPECT_EQ(imported.voxels, 100u * 50u * 100u) << "voxel centres inside the box, counted by hand";
    // 0.1 m at 10 um is 10 000 voxels: depth 12 holds 4094; the message says what would fit.
    options.voxel_size = 1e-5;
    try {
        voxelise_mesh_file(file, options);
        FAIL() << "accepted";
    } catch (const MeshImportError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(file), std::string::npos) << what;
        EXPECT_NE(what.find("use --voxel-size 0.0245 mm or more"), std::string::npos) << what;
    }
}

// ---- Textures and glTF colours ------------------------------------------------------------

// sRGB bytes of a leaf voxel's colour.
glm::ivec3 rgb(const LeafVoxel& v) {
    return {int(v.rgba & 0xFF), int(v.rgba >> 8 & 0xFF), int(v.rgba >> 16 & 0xFF)};
}

// Whether two colours agree within the import's colour quantisation (a few levels a channel).
bool near_colour(glm::ivec3 a, glm::ivec3 b) {
    const glm::ivec3 d = glm::abs(a - b);
    return std::max({d.x, d.y, d.z}) <= 8;
}

// A PNG written with libpng: `w` x `h` texels, rows from the top.
std::string png(int w, int h, const std::vector<uint8_t>& rgba) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = png_uint_32(w);
    image.height = png_uint_32(h);
    image.format = PNG_FORMAT_RGBA;
    std::vector<uint8_t> bytes(4096);
    png_alloc_size_t size = bytes.size();
    EXPECT_NE(png_image_write_to_memory(&image, bytes.data(), &size, 0, rgba.data(), 0, nullptr), 0)
        << image.message;
    png_image_free(&image);
    return {reinterpret_cast<const char*>(bytes.data()), size_t(size)};
}

// Top row red, green; bottom row blue, yellow.
const glm::ivec3 kRed{255, 0, 0}, kGreen{0, 255, 0}, kBlue{0, 0, 255}, kYellow{255, 255, 0};
std::string four_colour_png() {
    return png(2, 2, {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255});
}

// The unit cube as 36 corners wound outward, with texture coordinates in glTF's convention (v
// down from the image's top): the +z face spans the whole image (u = x, v = y), the -z face reads
// the top-right texel (green) and the sides the bottom-right one (yellow).
struct Corner {
    glm::vec3 p;
    glm::vec2 uv;
};
std::vector<Corner> textured_cube() {
    const glm::vec3 v[8] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                            {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    std::vector<Corner> out;
    for (int f = 0; f < 6; ++f)
        for (int k : {0, 1, 2, 0, 2, 3}) {
            const glm::vec3 p = v[faces[f][k]];
            const glm::vec2 uv = f == 1   ? glm::vec2(p.x, p.y)
                                 : f == 0 ? glm::vec2(0.75f, 0.25f)
                                          : glm::vec2(0.75f, 0.75f);
            out.push_back({p, uv});
        }
    return out;
}

std::string bytes_of(const void* data, size_t size) { return {static_cast<const char*>(data), size}; }

// The cube's binary buffer: 36 positions (float3), then 36 texture coordinates (float2).
std::string cube_buffer() {
    std::string bin;
    for (const Corner& c : textured_cube()) bin += bytes_of(&c.p, 12);
    for (const Corner& c : textured_cube()) bin += bytes_of(&c.uv, 8);
    return bin;
}

// A glTF document for the cube; `image` is the images entry, `material` the material's body.
std::string cube_gltf(const std::string& buffer, const std::string& image, const std::string& material,
                      const std::string& extra_attributes = "", const std::string& extra_views = "") {
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1)" +
           extra_attributes +
           R"(},"material":0}]}],
"materials":[{"name":"Painted",)" +
           material + R"(}],
"buffers":[)" +
           buffer + R"(],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":432},{"buffer":0,"byteOffset":432,"byteLength":288})" +
           extra_views + R"(],
"accessors":[{"bufferView":0,"componentType":5126,"count":36,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},
{"bufferView":1,"componentType":5126,"count":36,"type":"VEC2"})" +
           (extra_attributes.empty() ? ""
                                     : R"(,{"bufferView":2,"componentType":5126,"count":36,"type":"VEC4"})") +
           "]" + (image.empty() ? "" : R"(,"textures":[{"source":0}],"images":[)" + image + "]") + "}";
}

const char* kTexturedMaterial = R"("pbrMetallicRoughness":{"baseColorTexture":{"index":0}})";

// The four quadrants of the top face and the bottom face, away from the sides and the quadrant
// lines (so whatever rule picks a colour near an edge, these voxels have one face nearest).
void expect_textured_cube(const ImportedLayer& imported) {
    EXPECT_EQ(imported.textures, 1u);
    const float voxel = imported.layer.layer.voxel_size;
    size_t checked[5] = {0, 0, 0, 0, 0};
    for (const LeafVoxel& v : voxels_of(imported)) {
        const glm::vec3 p = world_from_layer(imported.layer.layer, glm::vec3(v.i, v.j, v.k) + 0.5f);
        const auto away = [&](float c) {
            return std::abs(c - 0.5f) > 2 * voxel && c > 2 * voxel && c < 1 - 2 * voxel;
        };
        if (!away(p.x) || !away(p.y)) continue;
        if (p.z > 1 - 2 * voxel) {  // the top face: the whole image, v = y from the image's top
            const int quadrant = (p.x > 0.5f ? 1 : 0) + (p.y > 0.5f ? 2 : 0);
            const glm::ivec3 expected[4] = {kRed, kGreen, kBlue, kYellow};
            ASSERT_TRUE(near_colour(rgb(v), expected[quadrant]))
                << "quadrant " << quadrant << " at " << p.x << ", " << p.y << ": " << rgb(v).x << " "
                << rgb(v).y << " " << rgb(v).z;
            ++checked[quadrant];
        } else if (p.z < 2 * voxel) {
            ASSERT_TRUE(near_colour(rgb(v), kGreen)) << "the bottom face reads the top-right texel";
            ++checked[4];
        }
    }
    for (size_t n : checked) EXPECT_GT(n, 50u);
}

TEST(MeshImportTextures, AGltfBesideItsPngGetsTheTexelsOnTheRightFaces) {
    const TempFolder folder("gltf_texture");
    folder.write("cube.bin", cube_buffer());
    folder.write("colours.png", four_colour_png());
    const std::string file = folder.write(
        "cube.gltf",
        cube_gltf(R"({"uri":"cube.bin","byteLength":720})", R"({"uri":"colours.png"})", kTexturedMaterial));
    expect_textured_cube(voxelise_mesh_file(file, at_depth(5)));
}

TEST(MeshImportTextures, AGlbWithItsImageEmbeddedGetsTheSameColours) {
    std::string bin = cube_buffer();
    const std::string image = four_colour_png();
    const size_t image_offset = bin.size();
    bin += image;
    while (bin.size() % 4) bin += '\0';
    std::string json = cube_gltf(R"({"byteLength":)" + std::to_string(bin.size()) + "}",
                                 R"({"bufferView":2,"mimeType":"image/png"})", kTexturedMaterial, "",
                                 R"(,{"buffer":0,"byteOffset":)" + std::to_string(image_offset) +
                                     R"(,"byteLength":)" + std::to_string(image.size()) + "}");
    while (json.size() % 4) json += ' ';
    const auto u32 = [](uint32_t x) { return bytes_of(&x, 4); };
    const std::string glb = "glTF" + u32(2) + u32(uint32_t(12 + 8 + json.size() + 8 + bin.size())) +
                            u32(uint32_t(json.size())) + "JSON" + json + u32(uint32_t(bin.size())) +
                            std::string("BIN\0", 4) + bin;
    const TempFolder folder("glb_texture");
    expect_textured_cube(voxelise_mesh_file(folder.write("cube.glb", glb), at_depth(5)));
    // The same bytes without their folder: the embedded image needs none.
    expect_textured_cube(voxelise_mesh_bytes(glb, "cube.glb", at_depth(5)));
}

// The cube as an OBJ with `map_Kd texture` in its .mtl; OBJ's v runs up from the image's bottom.
std::string textured_obj() {
    std::ostringstream s;
    s << "mtllib cube.mtl\nusemtl Painted\n";
    const std::vector<Corner> corners = textured_cube();
    for (const Corner& c : corners) s << "v " << c.p.x << ' ' << c.p.y << ' ' << c.p.z << '\n';
    for (const Corner& c : corners) s << "vt " << c.uv.x << ' ' << 1 - c.uv.y << '\n';
    for (size_t t = 0; t < corners.size(); t += 3)
        s << "f " << t + 1 << '/' << t + 1 << ' ' << t + 2 << '/' << t + 2 << ' ' << t + 3 << '/' << t + 3
          << '\n';
    return s.str();
}

TEST(MeshImportTextures, AnObjWithMapKdGetsTheTexelsOnTheRightFaces) {
    const TempFolder folder("obj_texture");
    std::filesystem::create_directories(folder.path / "maps");
    folder.write("maps/colours.png", four_colour_png());
    folder.write("cube.mtl", "newmtl Painted\nKd 0.6 0.6 0.6\nmap_Kd maps/colours.png\n");
    expect_textured_cube(voxelise_mesh_file(folder.write("cube.obj", textured_obj()), at_depth(5)));
}

TEST(MeshImportTextures, AJpegTextureWorksAsThePngDoes) {
    // The same four colours in 16 x 16 blocks, so JPEG's 8 x 8 blocks each hold one colour;
    // quality 100 (no chroma subsampling), so what comes back is within a few levels.
    std::vector<uint8_t> rgb(32 * 32 * 3);
    const glm::ivec3 quadrant[4] = {kRed, kGreen, kBlue, kYellow};
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            for (int c = 0; c < 3; ++c)
                rgb[size_t((y * 32 + x) * 3 + c)] = uint8_t(quadrant[(x / 16) + 2 * (y / 16)][c]);
    std::string jpeg;
    stbi_write_jpg_to_func(
        [](void* out, void* data, int size) {
            static_cast<std::string*>(out)->append(static_cast<char*>(data), size_t(size));
        },
        &jpeg, 32, 32, 3, rgb.data(), 100);
    ASSERT_GT(jpeg.size(), 100u);
    const TempFolder folder("jpeg_texture");
    folder.write("colours.jpg", jpeg);
    folder.write("cube.mtl", "newmtl Painted\nmap_Kd colours.jpg\n");
    expect_textured_cube(voxelise_mesh_file(folder.write("cube.obj", textured_obj()), at_depth(5)));
}

std::string import_refusal(const std::string& file) {
    try {
        voxelise_mesh_file(file, at_depth(5));
    } catch (const MeshImportError& e) {
        return e.what();
    }
    return "accepted";
}

TEST(MeshImportTextures, TexturesOutsideTheFolderBrokenOrTooLargeAreRefusedByName) {
    const TempFolder folder("bad_texture");
    const std::string obj = folder.write("cube.obj", textured_obj());
    const auto with_map = [&](const std::string& map) {
        folder.write("cube.mtl", "newmtl Painted\nmap_Kd " + map + "\n");
    };
    with_map("../colours.png");
    std::string what = import_refusal(obj);
    EXPECT_NE(what.find(obj), std::string::npos) << what;
    EXPECT_NE(what.find("\"../colours.png\""), std::string::npos) << what;
    EXPECT_NE(what.find("out of the mesh's folder"), std::string::npos) << what;
    with_map("/etc/passwd");
    EXPECT_NE(import_refusal(obj).find("mesh's folder"), std::string::npos);
    with_map("missing.png");
    what = import_refusal(obj);
    EXPECT_NE(what.find("missing.png"), std::string::npos) << what;
    folder.write("broken.png", "\x89PNG\r\n\x1a\n not really");
    with_map("broken.png");
    what = import_refusal(obj);
    EXPECT_NE(what.find("broken.png"), std::string::npos) << what;
    // A PNG whose header claims 5000 x 5000 (25 M pixels): refused from the header, never decoded.
    std::string huge = four_colour_png();
    const uint8_t side[4] = {0, 0, 0x13, 0x88};  // 5000, big-endian, IHDR's width and height
    std::memcpy(&huge[16], side, 4);
    std::memcpy(&huge[20], side, 4);
    folder.write("huge.png", huge);
    with_map("huge.png");
    what = import_refusal(obj);
    EXPECT_NE(what.find("5000 x 5000"), std::string::npos) << what;
}

TEST(MeshImportColours, GltfLinearColoursAreEncodedToSrgb) {
    // baseColorFactor 0.5 times COLOR_0 0.5 is linear 0.25: sRGB 0.5371, byte 137 (not 64).
    std::string bin = cube_buffer();
    const float half[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    for (int k = 0; k < 36; ++k) bin += bytes_of(half, 16);
    const TempFolder folder("linear");
    folder.write("cube.bin", bin);
    const std::string file = folder.write(
        "cube.gltf", cube_gltf(R"({"uri":"cube.bin","byteLength":1296})", "",
                               R"("pbrMetallicRoughness":{"baseColorFactor":[0.5,0.5,0.5,1]})",
                               R"(,"COLOR_0":2)", R"(,{"buffer":0,"byteOffset":720,"byteLength":576})"));
    const ImportedLayer imported = voxelise_mesh_file(file, at_depth(5));
    for (const LeafVoxel& v : voxels_of(imported))
        ASSERT_TRUE(near_colour(rgb(v), {137, 137, 137})) << rgb(v).x << " " << rgb(v).y << " " << rgb(v).z;
    // A texture's texels are sRGB already: white times the factor 0.25 is again byte 137.
    folder.write("white.png", png(1, 1, {255, 255, 255, 255}));
    const std::string textured = folder.write(
        "white.gltf",
        cube_gltf(
            R"({"uri":"cube.bin","byteLength":1296})", R"({"uri":"white.png"})",
            R"("pbrMetallicRoughness":{"baseColorTexture":{"index":0},"baseColorFactor":[0.25,0.25,0.25,1]})"));
    for (const LeafVoxel& v : voxels_of(voxelise_mesh_file(textured, at_depth(5))))
        ASSERT_TRUE(near_colour(rgb(v), {137, 137, 137})) << rgb(v).x << " " << rgb(v).y << " " << rgb(v).z;
}

}  // namespace
}  // namespace pv::interchange
