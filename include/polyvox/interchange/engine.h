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
// changed. Warnings are for the artist (toasts).
struct CommandResult {
    bool ok = true;
    std::string error;
    std::vector<std::string> warnings;
    uint32_t segments_applied = 0;  // a mirrored segment counts twice
    uint32_t growths = 0;
    uint32_t culls = 0;
    double seconds = 0.0;  // wall time in the engine
};

struct EngineTotals {
    uint64_t commands = 0;
    uint64_t segments = 0;
    uint64_t refused = 0;
    double segment_seconds = 0.0;
};

class Engine {
public:
    Engine(cl::Runtime& runtime, const EngineDesc& desc = {});

    CommandResult run(const Command& command);

    const std::vector<Layer>& layers() const { return layers_; }
    const Layer* layer(LayerId id) const;
    // The selected layer's id, or none when there are no layers.
    std::optional<LayerId> selected() const { return selected_; }
    const Brush& brush() const { return brush_; }
    const EngineTotals& totals() const { return totals_; }
    const History& history() const { return history_; }

    // Replaces the layer table wholesale (opening a scene file): every layer's SVO must exist in
    // state(); ids are kept, and new layers get ids above the largest. The undo history is
    // cleared (its records name the nodes of the painting that was replaced).
    void replace_layers(std::vector<Layer> layers, std::optional<LayerId> selected, const Brush& brush);

    VoxelState& state() { return state_; }
    MemoryManager& memory() { return memory_; }
    ToolExecuter& executer() { return executer_; }

private:
    CommandResult paint(const PaintSegment& segment);
    CommandResult undo();
    CommandResult redo();
    // Applies one history entry backwards (undo) or forwards (redo) on a host snapshot, rebuilds
    // the free lists, and puts the result on the device.
    void apply_entry(const HistoryEntry& entry, bool forwards);
    void finish_stroke();
    void record_layer_change(const Layer& before, const Layer& after);
    Layer* find(LayerId id);

    VoxelState state_;
    ToolExecuter executer_;
    MemoryManager memory_;
    MemoryPolicy policy_;
    std::vector<Layer> layers_;
    std::optional<LayerId> selected_;
    uint32_t next_id_ = 0;
    Brush brush_;
    EngineTotals totals_;
    History history_;
    std::optional<LayerId> last_moved_;  // consecutive moves of one layer (a grab) are one entry
};

}  // namespace pv::interchange
