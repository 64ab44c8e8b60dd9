#include "polyvox/voxel_state/voxel_state.h"

#include "polyvox/gpu/journal.h"

#include <algorithm>
#include <numeric>
#include <string>

namespace pv {
namespace {

size_t dirty_page_count(uint32_t capacity) { return (size_t{capacity} >> PV_DIRTY_PAGE_SHIFT) + 1; }

}  // namespace

uint32_t default_heap_sets(const cl::DeviceInfo& device) {
    const uint32_t units = std::max<cl_uint>(device.compute_units, 1);
    return units * (device.is_gpu() ? kHeapSetsPerGpuUnit : kHeapSetsPerCpuUnit);
}

VoxelState::VoxelState(cl::Runtime& runtime, const VoxelStateDesc& desc)
    : runtime_(runtime),
      capacity_(desc.capacity_nodes ? desc.capacity_nodes : kDefaultCapacityNodes),
      heap_sets_(desc.heap_sets ? desc.heap_sets : default_heap_sets(runtime.device())),
      max_svos_(desc.max_svos ? desc.max_svos : kDefaultMaxSvos) {
    if (capacity_ == PV_NONE)
        throw std::invalid_argument("capacity must be below 0xFFFFFFFF nodes (PV_NONE)");
    const uint64_t data_bytes = uint64_t{capacity_} * sizeof(pv_node);
    if (data_bytes > runtime.device().max_alloc_bytes)
        throw std::invalid_argument("a Data Buffer of " + std::to_string(capacity_) + " nodes (" +
                                    std::to_string(data_bytes) +
                                    " bytes) exceeds the device's largest buffer (" +
                                    std::to_string(runtime.device().max_alloc_bytes) + " bytes)");

    data_ = runtime.buffer(data_bytes, "Data Buffer");
    heads_ = runtime.buffer(sizeof(uint32_t) * max_svos_, "Head Buffer");
    heap_ = runtime.buffer(sizeof(pv_heap_set) * heap_sets_, "Heap Buffer");
    status_ = runtime.buffer(sizeof(uint32_t), "voxel state status");

    cl_program program = runtime.program_from_file("voxel_state.cl");
    init_nodes_ = runtime.kernel(program, "heap_init_nodes");
    init_sets_ = runtime.kernel(program, "heap_init_sets");
    append_runs_ = runtime.kernel(program, "heap_append_runs");
    svo_create_ = runtime.kernel(program, "svo_create");
    svo_delete_ = runtime.kernel(program, "svo_delete");
    gather_ = runtime.kernel(program, "nodes_gather");
    dirty_pages_ = runtime.buffer(dirty_page_count(capacity_), "dirty pages");
    runtime.zero(dirty_pages_.get(), 0, dirty_page_count(capacity_));

    head_mirror_.assign(max_svos_, PV_NONE);
    depths_.assign(max_svos_, PV_DEFAULT_DEPTH);
    runtime.write(heads_.get(), 0, sizeof(uint32_t) * max_svos_, head_mirror_.data());

    // No clFinish: the threading of the free lists (0.4 s for the default 2^22 nodes on PoCL, most
    // of it first touches of the buffer) runs on the device while the host goes on building the
    // other programs; the first read of the state waits for it, and reports any fault.
    const uint32_t first = 0;
    cl::set_args(init_nodes_.get(), data_, first, capacity_, heap_sets_);
    runtime.run(init_nodes_.get(), capacity_, "heap_init_nodes");
    cl::set_args(init_sets_.get(), heap_, first, capacity_, heap_sets_);
    runtime.run(init_sets_.get(), heap_sets_, "heap_init_sets");
    // Nothing to report: every node is free, and readers of the changed ranges (the renderer's
    // copy) only need the nodes a tree reaches, each of which is reported when it is written.
}

void VoxelState::check_slot(SvoId svo, const char* what) const {
    if (svo.slot >= max_svos_ || head_mirror_[svo.slot] == PV_NONE)
        throw std::invalid_argument(std::string(what) + ": SVO slot " + std::to_string(svo.slot) +
                                    " does not hold an SVO");
}

SvoId VoxelState::create_svo(uint32_t depth) {
    if (depth < PV_MIN_DEPTH || depth > PV_MAX_DEPTH)
        throw std::invalid_argument("SVO depth " + std::to_string(depth) + " is outside " +
                                    std::to_string(PV_MIN_DEPTH) + ".." + std::to_string(PV_MAX_DEPTH));
    const auto free_slot = std::find(head_mirror_.begin(), head_mirror_.end(), PV_NONE);
    if (free_slot == head_mirror_.end())
        throw OutOfNodes("all " + std::to_string(max_svos_) + " SVO slots of the Head Buffer are in use");
    const uint32_t slot = static_cast<uint32_t>(free_slot - head_mirror_.begin());
    cl::set_args(svo_create_.get(), data_, heap_, heads_, slot, heap_sets_, status_);
    runtime_.run(svo_create_.get(), 1, "svo_create");
    uint32_t status = 0;
    runtime_.read(status_.get(), 0, sizeof status, &status);
    if (status != 0) throw OutOfNodes("no free node for the root of a new SVO");
    runtime_.read(heads_.get(), sizeof(uint32_t) * slot, sizeof(uint32_t), &head_mirror_[slot]);
    mark_changed({head_mirror_[slot], 1});
    depths_[slot] = depth;
    ++layout_epoch_;
    return SvoId{slot};
}

void VoxelState::delete_svo(SvoId svo) {
    check_slot(svo, "delete_svo");
    cl::set_args(svo_delete_.get(), data_, heap_, heads_, svo.slot, heap_sets_, status_);
    runtime_.run(svo_delete_.get(), 1, "svo_delete");
    uint32_t status = 0;
    runtime_.read(status_.get(), 0, sizeof status, &status);
    if (status != 0)
        throw std::runtime_error(
            "svo_delete: SVO slot " + std::to_string(svo.slot) +
            " is deeper than the deletion stack allows; the Voxel State needs validation");
    head_mirror_[svo.slot] = PV_NONE;
    ++layout_epoch_;
}

uint32_t VoxelState::root(SvoId svo) const {
    check_slot(svo, "root");
    return head_mirror_[svo.slot];
}

uint32_t VoxelState::depth(SvoId svo) const {
    check_slot(svo, "depth");
    return depths_[svo.slot];
}

std::vector<SvoId> VoxelState::svos() const {
    std::vector<SvoId> out;
    for (uint32_t slot = 0; slot < max_svos_; ++slot)
        if (head_mirror_[slot] != PV_NONE) out.push_back(SvoId{slot});
    return out;
}

uint64_t VoxelState::free_nodes() const {
    std::vector<pv_heap_set> heap(heap_sets_);
    runtime_.read(heap_.get(), 0, sizeof(pv_heap_set) * heap.size(), heap.data());
    return std::accumulate(heap.begin(), heap.end(), uint64_t{0},
                           [](uint64_t sum, const pv_heap_set& s) { return sum + s.length; });
}

std::vector<pv_node> VoxelState::read_nodes(const std::vector<uint32_t>& indices) const {
    std::vector<pv_node> out(indices.size());
    if (indices.empty()) return out;
    for (uint32_t n : indices)
        if (n >= capacity_)
            throw std::out_of_range("read_nodes: node " + std::to_string(n) + " is past the capacity");
    const auto count = static_cast<uint32_t>(indices.size());
    cl::Buffer in = runtime_.buffer(sizeof(uint32_t) * indices.size(), "gather indices");
    cl::Buffer packed = runtime_.buffer(sizeof(pv_node) * indices.size(), "gathered nodes");
    runtime_.write(in.get(), 0, sizeof(uint32_t) * indices.size(), indices.data());
    cl::set_args(gather_.get(), data_, in, count, packed);
    runtime_.run(gather_.get(), count, "nodes_gather");
    runtime_.read(packed.get(), 0, sizeof(pv_node) * out.size(), out.data());
    return out;
}

VoxelStateSnapshot VoxelState::snapshot() const {
    VoxelStateSnapshot s;
    s.nodes.resize(capacity_);
    s.heads.resize(max_svos_);
    s.heap.resize(heap_sets_);
    runtime_.read(data_.get(), 0, sizeof(pv_node) * s.nodes.size(), s.nodes.data());
    runtime_.read(heads_.get(), 0, sizeof(uint32_t) * s.heads.size(), s.heads.data());
    runtime_.read(heap_.get(), 0, sizeof(pv_heap_set) * s.heap.size(), s.heap.data());
    return s;
}

void VoxelState::restore(const VoxelStateSnapshot& s) {
    if (s.nodes.size() != capacity_ || s.heads.size() != max_svos_ || s.heap.size() != heap_sets_)
        throw std::invalid_argument("restore: the snapshot's sizes (" + std::to_string(s.nodes.size()) +
                                    " nodes, " + std::to_string(s.heads.size()) + " slots, " +
                                    std::to_string(s.heap.size()) + " sets) differ from this Voxel State's");
    runtime_.write(data_.get(), 0, sizeof(pv_node) * s.nodes.size(), s.nodes.data());
    runtime_.write(heads_.get(), 0, sizeof(uint32_t) * s.heads.size(), s.heads.data());
    runtime_.write(heap_.get(), 0, sizeof(pv_heap_set) * s.heap.size(), s.heap.data());
    head_mirror_ = s.heads;
    mark_all_changed();
    ++layout_epoch_;
}

void VoxelState::restore_packed(std::span<const std::span<const pv_node>> trees) {
    uint64_t total = 0;
    for (const std::span<const pv_node>& t : trees) total += t.size();
    if (trees.size() > max_svos_ || total > capacity_)
        throw std::invalid_argument("restore_packed: " + std::to_string(trees.size()) + " trees of " +
                                    std::to_string(total) + " nodes do not fit " + std::to_string(max_svos_) +
                                    " slots and " + std::to_string(capacity_) + " nodes");
    std::vector<uint32_t> heads(max_svos_, PV_NONE);
    // A tree at node 0 needs no shifting and goes straight from the caller's array; the others are
    // shifted through a small staging block, so no second copy of the Data Buffer is ever made.
    constexpr size_t kStagingNodes = size_t{1} << 15;  // 1.5 MiB
    std::vector<pv_node> staging;
    uint32_t base = 0;
    for (size_t i = 0; i < trees.size(); ++i) {
        const std::span<const pv_node> tree = trees[i];
        heads[i] = tree.empty() ? PV_NONE : base;
        if (base == 0) {
            runtime_.write(data_.get(), 0, tree.size_bytes(), tree.data());
        } else {
            staging.resize(std::min(kStagingNodes, tree.size()));
            for (size_t at = 0; at < tree.size(); at += staging.size()) {
                const size_t count = std::min(staging.size(), tree.size() - at);
                for (size_t k = 0; k < count; ++k) {
                    pv_node n = tree[at + k];
                    for (uint32_t& c : n.child)
                        if (c != PV_NONE) c += base;
                    staging[k] = n;
                }
                runtime_.write(data_.get(), (base + at) * sizeof(pv_node), count * sizeof(pv_node),
                               staging.data());
            }
        }
        base += static_cast<uint32_t>(tree.size());
    }
    const uint32_t free_count = capacity_ - base;
    cl::set_args(init_nodes_.get(), data_, base, free_count, heap_sets_);
    runtime_.run(init_nodes_.get(), free_count, "heap_init_nodes (restore)");
    cl::set_args(init_sets_.get(), heap_, base, free_count, heap_sets_);
    runtime_.run(init_sets_.get(), heap_sets_, "heap_init_sets (restore)");
    runtime_.write(heads_.get(), 0, sizeof(uint32_t) * heads.size(), heads.data());
    head_mirror_ = std::move(heads);
    // Only the trees' nodes: no tree reaches a free node, so readers of the changed ranges (the
    // renderer's copy) never need them.
    mark_changed({0, base});
    ++layout_epoch_;
}

void VoxelState::mark_changed(NodeRange range) {
    if (range.first >= capacity_ || range.count == 0) return;
    range.count = std::min(range.count, capacity_ - range.first);
    changed_.push_back(range);
    // Keep the list short between frames: past a few thousand entries, merge now.
    if (changed_.size() > 4096) changed_ = coalesce(std::move(changed_));
}

std::vector<NodeRange> VoxelState::take_changed_ranges() {
    if (device_pages_marked_) {
        std::vector<uint8_t> pages(dirty_page_count(capacity_));
        runtime_.read(dirty_pages_.get(), 0, pages.size(), pages.data());
        runtime_.zero(dirty_pages_.get(), 0, pages.size());
        constexpr uint32_t kPage = 1u << PV_DIRTY_PAGE_SHIFT;
        for (uint32_t p = 0; p < pages.size(); ++p)
            if (pages[p]) mark_changed({p * kPage, kPage});
        device_pages_marked_ = false;
    }
    std::vector<NodeRange> out = coalesce(std::move(changed_));
    changed_.clear();
    return out;
}

void VoxelState::grow(uint32_t new_capacity) {
    if (new_capacity <= capacity_)
        throw std::invalid_argument("grow: " + std::to_string(new_capacity) + " nodes is not more than the " +
                                    std::to_string(capacity_) + " the Data Buffer has");
    if (new_capacity == PV_NONE) throw std::invalid_argument("grow: capacity must be below 0xFFFFFFFF nodes");
    const uint64_t bytes = uint64_t{new_capacity} * sizeof(pv_node);
    if (bytes > runtime_.device().max_alloc_bytes)
        throw std::invalid_argument("grow: a Data Buffer of " + std::to_string(bytes) +
                                    " bytes exceeds the device's largest buffer (" +
                                    std::to_string(runtime_.device().max_alloc_bytes) + " bytes)");
    cl::Buffer bigger = runtime_.buffer(bytes, "grown Data Buffer");
    cl::Buffer pages = runtime_.buffer(dirty_page_count(new_capacity), "dirty pages");
    runtime_.copy(data_.get(), 0, bigger.get(), 0, size_t{capacity_} * sizeof(pv_node));
    runtime_.zero(pages.get(), 0, dirty_page_count(new_capacity));
    const uint32_t first = capacity_, count = new_capacity - capacity_;
    cl::set_args(init_nodes_.get(), bigger, first, count, heap_sets_);
    runtime_.run(init_nodes_.get(), count, "heap_init_nodes (growth)");
    cl::set_args(append_runs_.get(), bigger, heap_, first, count, heap_sets_);
    runtime_.run(append_runs_.get(), heap_sets_, "heap_append_runs");
    // Waiting here makes a device fault surface as this call's error, before the old buffer goes.
    runtime_.finish();
    data_ = std::move(bigger);
    dirty_pages_ = std::move(pages);
    device_pages_marked_ = false;
    capacity_ = new_capacity;
    ++data_generation_;
    ++layout_epoch_;
    changed_.clear();
    mark_all_changed();
}

void VoxelState::set_depth(SvoId svo, uint32_t depth) {
    check_slot(svo, "set_depth");
    if (depth < PV_MIN_DEPTH || depth > PV_MAX_DEPTH)
        throw std::invalid_argument("set_depth: " + std::to_string(depth) + " is outside " +
                                    std::to_string(PV_MIN_DEPTH) + ".." + std::to_string(PV_MAX_DEPTH));
    depths_[svo.slot] = depth;
}

std::vector<NodeRange> coalesce(std::vector<NodeRange> ranges) {
    std::erase_if(ranges, [](const NodeRange& r) { return r.count == 0; });
    std::sort(ranges.begin(), ranges.end(),
              [](const NodeRange& a, const NodeRange& b) { return a.first < b.first; });
    std::vector<NodeRange> out;
    for (const NodeRange& r : ranges) {
        if (!out.empty() && r.first <= out.back().end())
            out.back().count = std::max(out.back().end(), r.end()) - out.back().first;
        else
            out.push_back(r);
    }
    return out;
}

}  // namespace pv
