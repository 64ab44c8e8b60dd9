// scene_file.h — PolyVox scene files (.pvox, docs/scene-format.md): the painting as plain host data
// (`SceneData`: the layer table, each layer's SVO compacted, the painting settings) and its
// versioned, checksummed, zstd-compressed binary form. Pure host code: no OpenCL here; opening a
// scene into the running engine is scene_io.h.
//
// Sections:
//   1. SceneData   — what a file holds
//   2. Errors      — SceneFileError: the file and what is wrong with it
//   3. Compaction  — an SVO of a Voxel State snapshot as a self-contained node array
//   4. Bytes       — encode / decode (decode validates everything)
//   5. Files       — save (temporary file, fsync, rename) / load
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "polyvox/gpu/node_layout.h"
#include "polyvox/interchange/commands.h"
#include "polyvox/interchange/layer.h"
#include "polyvox/voxel_state/voxel_state.h"

namespace pv::interchange {

// The newest format version this build writes; it reads kSceneOldestVersion..kSceneFormatVersion.
inline constexpr uint32_t kSceneFormatVersion = 1;
inline constexpr uint32_t kSceneOldestVersion = 1;
// The largest scene file load_scene reads: 16 GiB, 350 million nodes, more than any device's
// Data Buffer holds today.
inline constexpr uint64_t kMaxSceneFileBytes = uint64_t{16} << 30;
inline constexpr char kSceneMagic[8] = {'P', 'V', 'O', 'X', '\r', '\n', '\x1a', '\n'};

// ---- 1. SceneData -------------------------------------------------------------------------

// \brief One layer of a scene: its placement (Layer; `svo` is meaningless here) and its SVO.
struct SceneLayer {
    Layer layer;
    uint32_t depth = PV_DEFAULT_DEPTH;  // the SVO's current maximum depth
    // Every node reachable from the root, renumbered breadth-first: the root is node 0 and child
    // indices are positions in this vector (PV_NONE: no child). Never a free node.
    std::vector<pv_node> nodes;
};

// \brief A whole painting: layers in table order, the selected one, the brush and the palette.
struct SceneData {
    std::vector<SceneLayer> layers;
    std::optional<LayerId> selected;
    Brush brush;
    std::vector<glm::vec4> palette;  // recent colours, most recent first (linear RGBA)
    uint64_t total_nodes() const;
};

// ---- 2. Errors ----------------------------------------------------------------------------

// \brief A scene file that cannot be written or read: "scene.pvox: <what is wrong>".
class SceneFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// ---- 3. Compaction ------------------------------------------------------------------------

// The SVO rooted at `root` of `snapshot` as a compacted node array (see SceneLayer::nodes). Throws
// SceneFileError (naming `what`) for a broken tree: an index out of range, a node reached twice,
// a FREE or unknown meta value, children below the leaf level of `depth`.
std::vector<pv_node> compact_svo(const VoxelStateSnapshot& snapshot, uint32_t root, uint32_t depth,
                                 const std::string& what);

// Checks a compacted node array as a reader must: non-empty, every child index in range, every
// node but the root referenced exactly once and from a lower index (so no cycles, no sharing and
// no unreachable node), meta values known, SOLID/EMPTY nodes childless, no children at the leaf
// level. Returns an empty string when it is sound, else what is wrong.
std::string check_compacted(const std::vector<pv_node>& nodes, uint32_t depth);

// ---- 4. Bytes -----------------------------------------------------------------------------

// The file's bytes; deterministic: the same SceneData always gives the same bytes. Throws
// SceneFileError (naming `name`) for data no reader would accept (e.g. a broken tree, a NaN).
std::vector<uint8_t> encode_scene(const SceneData& scene, const std::string& name = "scene");

// Validates and decodes; throws SceneFileError naming `name` and what is wrong. Never reads out of
// bounds, never allocates more than the file's declared (and checked) sizes.
SceneData decode_scene(std::span<const uint8_t> bytes, const std::string& name = "scene");

// ---- 5. Files -----------------------------------------------------------------------------

// Writes `path` atomically: the bytes go to a temporary file in the same folder, which is fsynced
// and renamed over `path` (and the folder fsynced), so a crash leaves the old file or the new one.
void save_scene(const std::string& path, const SceneData& scene);
// Reads and decodes `path`; throws SceneFileError.
SceneData load_scene(const std::string& path);

namespace detail {
// What encode_scene and decode_scene check beyond the framing; empty when the scene is sound.
std::string check_scene(const SceneData& scene);
// encode_scene without the checks: only for tests that build corrupt files with valid checksums.
std::vector<uint8_t> encode_scene_unchecked(const SceneData& scene);
}  // namespace detail

}  // namespace pv::interchange
