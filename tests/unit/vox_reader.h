// vox_reader.h — a MagicaVoxel .vox reader for tests only, written from the published
// specification (ephtracy/voxel-model: MagicaVoxel-file-format-vox.txt and
// -vox-extension.txt) and not from PolyVox's writer (vox_export.cpp), so that it can check it.
//
// It reads every chunk MAIN holds, keeps their ids in order, decodes SIZE/XYZI models, the RGBA
// palette, the scene graph (nTRN, nGRP, nSHP) and LAYR, and places the models' voxels in the world
// as the extension describes: from the root transform down, rotations multiplied and
// translations added, a model's voxel v at R (v - floor(size / 2)) + t.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace pv::test {

using VoxDict = std::map<std::string, std::string>;

struct VoxVoxel {
    uint8_t x, y, z, index;
};

struct VoxModelData {
    int32_t size_x = 0, size_y = 0, size_z = 0;
    std::vector<VoxVoxel> voxels;
};

struct VoxTransformNode {
    VoxDict attributes;
    int32_t child = -1, reserved = 0, layer = 0, frames = 0;
    VoxDict frame;  // the first frame's attributes (_r, _t)
};

struct VoxGroupNode {
    VoxDict attributes;
    std::vector<int32_t> children;
};

struct VoxShapeNode {
    VoxDict attributes;
    std::vector<int32_t> models;
};

struct VoxLayerChunk {
    int32_t id = 0;
    VoxDict attributes;
    int32_t reserved = 0;
};

struct VoxFileData {
    int32_t version = 0;
    std::vector<std::string> chunk_ids;  // MAIN's children, in file order
    std::vector<VoxModelData> models;    // model id = order of SIZE/XYZI pairs
    bool has_palette = false;
    std::array<uint32_t, 256> palette{};  // palette[i] is index i's RGBA (R lowest byte); [0] unused
    std::map<int32_t, VoxTransformNode> transforms;
    std::map<int32_t, VoxGroupNode> groups;
    std::map<int32_t, VoxShapeNode> shapes;
    std::vector<VoxLayerChunk> layers;
};

// Decodes a whole file; throws std::runtime_error saying what is wrong and at which byte offset.
VoxFileData read_vox(const std::vector<uint8_t>& bytes);

// A voxel placed in the world by the scene graph.
struct PlacedVoxel {
    int64_t x, y, z;
    uint8_t index;
    int32_t model;
    std::string name;  // _name of the nearest transform above the shape that has one
    int32_t layer;     // layer id of the transform right above the shape
};

// Every voxel of every shape reached from transform node 0. Throws std::runtime_error for a graph
// that names missing nodes or models, or has a cycle.
std::vector<PlacedVoxel> placed_voxels(const VoxFileData& file);

}  // namespace pv::test
