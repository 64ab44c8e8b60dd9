// vox_palette.h — the 255 colours of a .vox palette from the colours of the voxels written.
//
// At most 255 distinct colours: each keeps its own entry, exactly. More: median cut in RGB, weighted
// by voxel count. The box with the widest channel range is cut at its weighted median along that
// channel until there are 255 boxes; each box's entry is its voxels' mean colour, rounded. The
// largest channel difference between a voxel's colour and its entry is reported.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace pv::interchange {

// \brief Palette entries and which entry each colour got.
struct VoxPalette {
    std::vector<uint32_t> colours;                // RGB bytes, R lowest; entry e is .vox index e + 1
    std::unordered_map<uint32_t, uint8_t> index;  // colour -> .vox index (1..255)
    uint32_t largest_error = 0;                   // 0..255; 0 when every colour kept its own entry
};

// `voxels_of_colour`: RGB colour (R lowest byte, alpha bits clear) -> how many voxels have it.
VoxPalette build_vox_palette(const std::unordered_map<uint32_t, uint64_t>& voxels_of_colour);

}  // namespace pv::interchange
