// engine.h — Yggdrasil as the Interchange drives it: the Voxel State, the Tool Executer and the
// Memory Manager, the layers placed in the world, and one entry point that runs a Command and
// reports what happened (design 4.5.2). Memory flags are handled inside run(): a segment that
// needs memory grows the buffer, culls or is refused (paint_segment.h), and the result says which.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "polyvox/interchange/commands.h"
#include "polyvox/interchange/history.h"
#include "polyvox/interchange/paint_segment.h"
#include "polyvox/voxel_state/node_images.h"
#include "polyvox/voxel_state/voxel_state.h"
#include "polyvox/yggdrasil/memory_manager.h"
#include "polyvox/yggdrasil/tool_executer.h"

namespace pv::interchange {

struct EngineDesc {
    VoxelStateDesc voxel_state;
    MemoryPolicy memory;
    size_t history_bytes = kDefaultHistoryBytes;
};

// What one command did. `ok` false: it was refused or failed, `error` says why; nothing painted
// changed — unless `damaged`: a device error struck and its rollback failed too, so the Voxel
// State may hold part of a segment (the Engine refuses to paint from then on; the session saves
// a recovery file and says so). Warnings are for the artist (toasts).
struct CommandResult {
    bool ok = true;
    bool damaged = false;
    std::string error;
    std::vector<std::string> warnings;
    uint32_t segments_applied = 0;  // a mirrored segment counts twice
    uint32_t growths = 0;
    uint32_t culls = 0;
    double seconds = 0.0;  // wall time in the engine
};

// A segment's orientation further than this from unit length is refused (a runtime's bad pose).
inline constexpr float kMaxQuaternionNormError = 0.1f;

struct EngineTotals {
    uint64_t commands = 0;
    uint64_t segments = 0;
    uint64_t refused = 0;
    double segment_seconds = 0.0;
    uint64_t history_exact = 0;    // undos and redos written back on the device (node_images.h)
    uint64_t history_rebuilt = 0;  // undos and redos that rebuilt the free lists on a snapshot
};

// What the colour dropper found (Engine::colour_at): the filled leaf voxel and its layer.
struct DroppedColour {
    LayerId layer;
    glm::ivec3 voxel{0};     // the leaf voxel, in the layer's voxels at its current depth
    uint32_t rgba = 0;       // the voxel's colour attribute, RGBA8 with R in the lowest byte
    glm::vec4 colour{0.0f};  // `rgba` decoded as the renderer decodes it: linear 0..1
};

// How far outside a filled voxel the dropper still takes its colour, in that layer's voxels: it
// is aimed at a surface point from the depth buffer, which may land just past the last voxel.
inline constexpr float kDropperReachVoxels = 0.5f;

class Engine {
public:
    Engine(cl::Runtime& runtime, const EngineDesc& desc = {});

    // Runs one command. Never throws for the command's own failures (a refused segment, a tool
    // that does not build, a device error): they come back as a failed result.
    CommandResult run(const Command& command);

    // Ends the open stroke now (the control function ended it without a last segment, or a
    // save is due). Returns a warning when the whole stroke changed no voxel of its layer.
    std::optional<std::string> end_stroke();
    // Forgets the undo history: the scene as it is now is where undo stops (a new session's
    // starting canvas is not an undo step).
    void start_history_here() { history_.clear(); }
    // Between strokes: when free memory is low, grow the Data Buffer now (so no stroke has to
    // wait for it, or cull detail). Returns what happened, for the artist; nothing when memory is
    // fine.
    std::optional<std::string> grow_if_low();
    // Set after a failed rollback: painting is refused; `damage()` says what happened.
    bool damaged() const { return !damage_.empty(); }
    const std::string& damage() const { return damage_; }

    const std::vector<Layer>& layers() const { return layers_; }
    const Layer* layer(LayerId id) const;
    // Renames a layer. Not a command: a name is not paint, so undo and redo leave it alone. The
    // scene file's rule for names applies (scene_rules.h). Returns why not, or empty when renamed.
    std::string rename_layer(LayerId id, const std::string& name);
    // The selected layer's id, or none when there are no layers.
    std::optional<LayerId> selected() const { return selected_; }
    const Brush& brush() const { return brush_; }
    const EngineTotals& totals() const { return totals_; }
    const History& history() const { return history_; }

    // Replaces the layer table wholesale (opening a scene file): every layer's SVO must exist in
    // state(); ids are kept, and new layers get ids above the largest. The undo history is
    // cleared (its records name the nodes of the painting that was replaced).
    void replace_layers(std::vector<Layer> layers, std::optional<LayerId> selected, const Brush& brush);

    // The colour dropper: the painted voxel at a world point (metres). Visible layers only, the
    // selected one first, then the others in order; in each, the voxel holding the point, or else
    // the filled one of its 26 neighbours nearest the point (at most kDropperReachVoxels away).
    // Nothing for a non-finite point or one that no painted voxel is near. Reads a few nodes per
    // layer from the device (voxel_lookup.h); a device error throws cl::ClError.
    std::optional<DroppedColour> colour_at(glm::vec3 world_point) const;

    VoxelState& state() { return state_; }
    MemoryManager& memory() { return memory_; }
    ToolExecuter& executer() { return executer_; }

private:
    CommandResult run_checked(const Command& command);
    CommandResult paint(const PaintSegment& segment);
    CommandResult undo();
    CommandResult redo();
    // Applies one history entry backwards (undo) or forwards (redo) on a host snapshot, rebuilds
    // the free lists, and puts the result on the device.
    void apply_entry(const HistoryEntry& entry, bool forwards);
    // The fast path: a stroke's other end written back on the device when the state is exactly
    // the record's current end. False (nothing written) when it is not.
    bool apply_stroke_exactly(const StrokeRecord& stroke, bool forwards);
    std::optional<std::string> finish_stroke();
    void record_layer_change(const Layer& before, const Layer& after);
    Layer* find(LayerId id);

    VoxelState state_;
    ToolExecuter executer_;
    NodeImageWriter node_images_;
    MemoryManager memory_;
    MemoryPolicy policy_;
    std::vector<Layer> layers_;
    std::optional<LayerId> selected_;
    uint32_t next_id_ = 0;
    Brush brush_;
    EngineTotals totals_;
    History history_;
    std::optional<LayerId> last_moved_;
    std::optional<LayerId> stroke_layer_;  // the layer the open stroke paints
    bool stroke_culled_ = false;           // a cull cleared this stroke's journal (finish_stroke)
    std::string damage_;                   // consecutive moves of one layer (a grab) are one entry
};

}  // namespace pv::interchange
