// OpenVDB .vdb export (vdb_export.h) read back with OpenVDB's own API (openvdb::io::File). World
// positions are worked out by hand from the layer's transform, linear colours from the sRGB
// formula by hand (byte 128 -> 0.2158605, 51 -> 0.0331048). A build without OpenVDB fails here:
// the export is optional, its test is not.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "polyvox/interchange/vdb_export.h"
#include "voxel_scene_builder.h"

#ifdef POLYVOX_HAVE_OPENVDB
#include <openvdb/openvdb.h>
#endif

namespace pv::test {
namespace {

using interchange::SceneData;

SceneData scene_of(std::vector<interchange::SceneLayer> layers) {
    SceneData s;
    s.layers = std::move(layers);
    return s;
}

TEST(VdbExport, ExtensionIsRecognisedInAnyCase) {
    EXPECT_TRUE(interchange::is_vdb_path("x/Cloud.VDB"));
    EXPECT_FALSE(interchange::is_vdb_path("cloud.vox"));
}

#ifndef POLYVOX_HAVE_OPENVDB

TEST(VdbExport, ThisBuildHasOpenVdb) {
    EXPECT_FALSE(interchange::vdb_export_available());
    try {
        interchange::write_vdb("x.vdb", scene_of({layer_of("A", {{0, 0, 0, rgb(1, 2, 3)}}, 2)}), false);
    } catch (const interchange::VdbExportError& e) {
        EXPECT_NE(std::string(e.what()).find("x.vdb: this build of PolyVox has no OpenVDB"),
                  std::string::npos);
    }
    FAIL() << "this build has no OpenVDB (CMake did not find libopenvdb-dev): run scripts/setup and "
              "configure again; .vdb export and its test need it";
}

#else

std::string temp_path(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("polyvox_vdb_export_test_" + name)).string();
}

// The grids of the file, by name.
openvdb::GridPtrVecPtr read_grids(const std::string& path) {
    openvdb::initialize();
    openvdb::io::File file(path);
    file.open();
    openvdb::GridPtrVecPtr grids = file.getGrids();
    file.close();
    return grids;
}

template <class Grid>
typename Grid::Ptr grid_named(const openvdb::GridPtrVecPtr& grids, const std::string& name) {
    for (const openvdb::GridBase::Ptr& g : *grids)
        if (g->getName() == name) return openvdb::gridPtrCast<Grid>(g);
    return nullptr;
}

template <class Got>
void expect_near(const Got& got, const openvdb::Vec3d& want, double tolerance, const char* what) {
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(double(got[a]), want[a], tolerance) << what << " axis " << a;
}

TEST(VdbExport, TwoGridsPerLayerInWorldMetresWithLinearColour) {
    // Depth 3, voxels of 25 cm, at (1, 2, 3), turned 90° about y (x -> -z, z -> x).
    const float s = std::sqrt(0.5f);
    const interchange::SceneLayer layer =
        layer_of("Box", {{0, 0, 0, rgb(255, 128, 0)}, {1, 0, 0, rgb(51, 0, 255)}}, 3, 0.25f,
                 glm::vec3(1.0f, 2.0f, 3.0f), glm::quat(s, 0.0f, s, 0.0f));
    const std::string path = temp_path("box.vdb");
    const interchange::VdbExport out = interchange::write_vdb(path, scene_of({layer}), false);
    ASSERT_EQ(out.layers.size(), 1u);
    EXPECT_EQ(out.layers[0].level, 3u);
    EXPECT_EQ(out.layers[0].voxels, 2u);

    const openvdb::GridPtrVecPtr grids = read_grids(path);
    ASSERT_EQ(grids->size(), 2u);
    const openvdb::FloatGrid::Ptr density = grid_named<openvdb::FloatGrid>(grids, "Box.density");
    const openvdb::Vec3SGrid::Ptr colour = grid_named<openvdb::Vec3SGrid>(grids, "Box.Cd");
    ASSERT_TRUE(density) << "no FloatGrid Box.density";
    ASSERT_TRUE(colour) << "no Vec3SGrid Box.Cd";
    EXPECT_EQ(density->getGridClass(), openvdb::GRID_FOG_VOLUME);
    EXPECT_EQ(density->activeVoxelCount(), 2u);
    EXPECT_EQ(colour->activeVoxelCount(), 2u);
    EXPECT_EQ(density->tree().getValue(openvdb::Coord(0, 0, 0)), 1.0f);
    EXPECT_EQ(density->tree().getValue(openvdb::Coord(1, 0, 0)), 1.0f);
    EXPECT_FALSE(density->tree().isValueOn(openvdb::Coord(0, 1, 0)));
    EXPECT_EQ(density->tree().getValue(openvdb::Coord(0, 1, 0)), 0.0f);

    // Voxel (1, 0, 0)'s centre is (1.5, 0.5, 0.5) voxels = (0.375, 0.125, 0.125) m in the layer;
    // turned: (0.125, 0.125, -0.375); moved: (1.125, 2.125, 2.625). Voxel (0, 0, 0): (1.125, 2.125, 2.875).
    for (const openvdb::GridBase::Ptr& g : *grids) {
        expect_near(g->indexToWorld(openvdb::Vec3d(1, 0, 0)), {1.125, 2.125, 2.625}, 1e-6, "voxel (1, 0, 0)");
        expect_near(g->indexToWorld(openvdb::Vec3d(0, 0, 0)), {1.125, 2.125, 2.875}, 1e-6, "voxel (0, 0, 0)");
        expect_near(g->voxelSize(), {0.25, 0.25, 0.25}, 1e-6, "voxel size");  // a float rotation
    }

    const openvdb::Vec3s first = colour->tree().getValue(openvdb::Coord(0, 0, 0));
    const openvdb::Vec3s second = colour->tree().getValue(openvdb::Coord(1, 0, 0));
    expect_near(first, {1.0, 0.2158605, 0.0}, 1e-5, "linear colour of sRGB (255, 128, 0)");
    expect_near(second, {0.0331048, 0.0, 1.0}, 1e-5, "linear colour of sRGB (51, 0, 255)");
    std::filesystem::remove(path);
}

TEST(VdbExport, SolidBlocksAreTilesNotVoxels) {
    // Depth 6: a SOLID block of 16^3 at the origin and one voxel at (63, 63, 63).
    std::vector<PaintedVoxel> voxels;
    for (uint32_t k = 0; k < 16; ++k)
        for (uint32_t j = 0; j < 16; ++j)
            for (uint32_t i = 0; i < 16; ++i) voxels.push_back({i, j, k, rgb(230, 230, 230)});
    voxels.push_back({63, 63, 63, rgb(0, 0, 0)});
    const std::string path = temp_path("tiles.vdb");
    interchange::write_vdb(path, scene_of({layer_of("Tiles", voxels, 6)}), false);

    const openvdb::GridPtrVecPtr grids = read_grids(path);
    const openvdb::FloatGrid::Ptr density = grid_named<openvdb::FloatGrid>(grids, "Tiles.density");
    const openvdb::Vec3SGrid::Ptr colour = grid_named<openvdb::Vec3SGrid>(grids, "Tiles.Cd");
    ASSERT_TRUE(density && colour);
    EXPECT_EQ(density->activeVoxelCount(), 4096u + 1u);
    EXPECT_EQ(colour->activeVoxelCount(), 4096u + 1u);
    // The block is eight 8^3 tiles; only the lone voxel needs a leaf.
    EXPECT_EQ(density->tree().leafCount(), 1u);
    EXPECT_EQ(density->tree().activeTileCount(), 8u);
    EXPECT_TRUE(density->tree().isValueOn(openvdb::Coord(15, 15, 15)));
    EXPECT_FALSE(density->tree().isValueOn(openvdb::Coord(16, 0, 0)));
    expect_near(colour->tree().getValue(openvdb::Coord(7, 8, 9)), openvdb::Vec3d(0.7912979), 1e-5,
                "linear colour of sRGB 230");
    std::filesystem::remove(path);
}

TEST(VdbExport, ASolidRootAtDepth20IsEightVoxelsOfItsDetail) {
    // 2^60 leaf voxels of 1 mm; the detail is level 1: 2 x 2 x 2 voxels of 2^19 mm.
    interchange::SceneLayer l;
    l.layer.name = "Huge";
    l.layer.voxel_size = 0.001f;
    l.depth = 20;
    l.nodes = {make_node(PV_META_SOLID, rgb(255, 255, 255))};
    const std::string path = temp_path("huge.vdb");
    interchange::write_vdb(path, scene_of({l}), false);
    const openvdb::GridPtrVecPtr grids = read_grids(path);
    const openvdb::FloatGrid::Ptr density = grid_named<openvdb::FloatGrid>(grids, "Huge.density");
    ASSERT_TRUE(density);
    EXPECT_EQ(density->activeVoxelCount(), 8u);
    EXPECT_NEAR(density->voxelSize()[0], double(0.001f) * 524288.0, 1e-6);
    std::filesystem::remove(path);
}

TEST(VdbExport, ALayerTooLargeForMemoryIsWrittenCoarser) {
    // Depth 20, 27 x 27 voxels 4096 apart: at full detail each needs its own upper internal node
    // (32^3 children, about 0.8 MB for both grids): more than the layer's 512 MiB.
    std::vector<PaintedVoxel> voxels;
    for (uint32_t a = 0; a < 27; ++a)
        for (uint32_t b = 0; b < 27; ++b) voxels.push_back({a * 4096, 0, b * 4096, rgb(9, 9, 9)});
    const std::string path = temp_path("sparse.vdb");
    const interchange::VdbExport out =
        interchange::write_vdb(path, scene_of({layer_of("Sparse", voxels, 20)}), false);
    ASSERT_EQ(out.layers.size(), 1u);
    EXPECT_TRUE(out.layers[0].coarsened);
    EXPECT_LT(out.layers[0].level, 20u);
    EXPECT_LE(out.layers[0].estimated_bytes, interchange::kMaxVdbLayerBytes);
    const openvdb::FloatGrid::Ptr density =
        grid_named<openvdb::FloatGrid>(read_grids(path), "Sparse.density");
    ASSERT_TRUE(density);
    EXPECT_EQ(density->activeVoxelCount(), 27u * 27u);  // still apart at any level down to 8
    EXPECT_NEAR(density->voxelSize()[0], 0.01 * double(1u << (20 - out.layers[0].level)), 1e-6);
    std::filesystem::remove(path);
}

TEST(VdbExport, NothingToExportIsRefused) {
    const std::string path = temp_path("empty.vdb");
    interchange::SceneLayer hidden = layer_of("Hidden", {{0, 0, 0, rgb(1, 1, 1)}}, 2);
    hidden.layer.visible = false;
    try {
        interchange::write_vdb(path, scene_of({hidden}), false);
        FAIL() << "nothing visible was exported";
    } catch (const interchange::VdbExportError& e) {
        EXPECT_NE(std::string(e.what()).find("nothing to export"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("--hidden"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(path));
    // With hidden layers included, it is written.
    interchange::write_vdb(path, scene_of({hidden}), true);
    EXPECT_EQ(read_grids(path)->size(), 2u);
    std::filesystem::remove(path);
}

#endif

}  // namespace
}  // namespace pv::test
