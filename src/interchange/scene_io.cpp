// scene_io.cpp — capture the Engine's painting as SceneData; open SceneData into the Engine.
#include "polyvox/interchange/scene_io.h"

#include <algorithm>
#include <span>

namespace pv::interchange {

SceneData capture_scene(Engine& engine, std::vector<glm::vec4> palette) {
    SceneData scene;
    const VoxelStateSnapshot snapshot = engine.state().snapshot();
    for (const Layer& l : engine.layers()) {
        SceneLayer sl;
        sl.layer = l;
        sl.layer.svo = SvoId{};
        sl.depth = engine.state().depth(l.svo);
        sl.nodes = compact_svo(snapshot, engine.state().root(l.svo), sl.depth, "layer \"" + l.name + "\"");
        scene.layers.push_back(std::move(sl));
    }
    scene.selected = engine.selected();
    scene.brush = engine.brush();
    scene.palette = std::move(palette);
    return scene;
}

VoxelStateSnapshot scene_snapshot(const SceneData& scene, uint32_t capacity, uint32_t heap_sets,
                                  uint32_t max_svos) {
    const uint64_t total = scene.total_nodes();
    if (total > capacity || scene.layers.size() > max_svos || heap_sets == 0)
        throw std::invalid_argument("scene_snapshot: the scene does not fit the given sizes");
    VoxelStateSnapshot s;
    s.nodes.resize(capacity);
    s.heads.assign(max_svos, PV_NONE);
    s.heap.resize(heap_sets);
    uint32_t base = 0;
    for (size_t i = 0; i < scene.layers.size(); ++i) {
        const std::vector<pv_node>& nodes = scene.layers[i].nodes;
        for (size_t k = 0; k < nodes.size(); ++k) {
            pv_node n = nodes[k];
            for (uint32_t& c : n.child)
                if (c != PV_NONE) c += base;
            s.nodes[base + k] = n;
        }
        s.heads[i] = base;
        base += uint32_t(nodes.size());
    }
    // The free nodes [first, capacity) exactly as kernels/voxel_state.cl's heap_init_nodes and
    // heap_init_sets thread them: set s owns a contiguous run, lengths differ by at most one, the
    // middle link at (length - 1) / 2.
    const uint32_t first = base, count = capacity - base, sets = heap_sets;
    const uint32_t per = count / sets, extra = count % sets;
    for (uint32_t set = 0; set < sets; ++set) {
        const uint32_t length = per + (set < extra ? 1u : 0u);
        const uint32_t start = first + set * per + std::min(set, extra);
        pv_heap_set& h = s.heap[set];
        h.length = length;
        if (length == 0) {
            h.head = h.middle = PV_NONE;
            h.after_middle = 0;
            continue;
        }
        const uint32_t before = (length - 1) / 2;
        h.head = start;
        h.middle = start + before;
        h.after_middle = length - 1 - before;
        for (uint32_t p = 0; p < length; ++p) {
            pv_node& n = s.nodes[start + p];
            n = pv_node{};
            n.meta = PV_META_FREE;
            for (uint32_t& c : n.child) c = PV_NONE;
            n.child[PV_LINK_HEADWARD] = p == 0 ? PV_NONE : start + p - 1;
            n.child[PV_LINK_TAILWARD] = p + 1 == length ? PV_NONE : start + p + 1;
        }
    }
    return s;
}

namespace {

// open_scene_into after check_scene: sizes, growth, the upload, the layer table.
void open_checked_scene(Engine& engine, const SceneData& scene) {
    VoxelState& state = engine.state();
    if (scene.layers.size() > state.max_svos())
        throw SceneFileError("cannot open the scene: it has " + std::to_string(scene.layers.size()) +
                             " layers, this Voxel State holds at most " + std::to_string(state.max_svos()));
    const uint64_t total = scene.total_nodes();
    // Room for the scene and a working margin, as after a growth; never less than now.
    uint64_t capacity = state.capacity();
    const uint64_t wanted = total + total / 2 + state.heap_sets();
    if (wanted > capacity)
        capacity = std::min<uint64_t>(std::max<uint64_t>(wanted, capacity * 2), PV_NONE - 1);
    if (capacity < total)
        throw SceneFileError("cannot open the scene: it needs " + std::to_string(total) + " nodes");
    if (capacity > state.capacity()) {
        try {
            state.grow(uint32_t(capacity));
        } catch (const std::exception& e) {
            throw SceneFileError("cannot open the scene: it needs " + std::to_string(total) +
                                 " nodes and the Data Buffer cannot grow to " + std::to_string(capacity) +
                                 ": " + e.what());
        }
    }
    // No host copy of the new state and no validate() of it: check_compacted already proved each
    // tree sound (every node in range, reached once, from a lower index, known meta), packing them
    // one after another keeps them disjoint, and the free lists are the device's own heap
    // initialisation over the rest. Tests compare the result with scene_snapshot byte for byte.
    std::vector<std::span<const pv_node>> trees;
    for (const SceneLayer& l : scene.layers) trees.emplace_back(l.nodes);
    state.restore_packed(trees);
    std::vector<Layer> layers;
    for (size_t i = 0; i < scene.layers.size(); ++i) {
        Layer l = scene.layers[i].layer;
        l.svo = SvoId{uint32_t(i)};
        state.set_depth(l.svo, scene.layers[i].depth);
        layers.push_back(std::move(l));
    }
    engine.replace_layers(std::move(layers), scene.selected, scene.brush);
}

}  // namespace

void open_scene_into(Engine& engine, const SceneData& scene) {
    const std::string wrong = detail::check_scene(scene);
    if (!wrong.empty()) throw SceneFileError("cannot open the scene: " + wrong);
    open_checked_scene(engine, scene);
}

void save_engine_scene(Engine& engine, const std::string& path, std::vector<glm::vec4> palette) {
    save_scene(path, capture_scene(engine, std::move(palette)));
}

SceneData open_scene_file(Engine& engine, const std::string& path) {
    SceneData scene = load_scene(path);  // decode_scene ends with check_scene: not run twice
    try {
        open_checked_scene(engine, scene);
    } catch (const SceneFileError& e) {
        throw SceneFileError(path + ": " + e.what());
    }
    return scene;
}

}  // namespace pv::interchange
