#include "polyvox/yggdrasil/memory_manager.h"

#include <algorithm>
#include <cmath>

namespace pv {

MemoryManager::MemoryManager(VoxelState& state) : state_(state) {
    cl::Runtime& rt = state.runtime();
    cl_program program = rt.program_from_file("memory_manager.cl");
    balance_ = rt.kernel(program, "mm_balance");
    reduce_ = rt.kernel(program, "mm_reduce");
    shortest_ = rt.kernel(program, "mm_shortest");
    expand_ = rt.kernel(program, "mm_expand");
    cull_ = rt.kernel(program, "mm_cull");
    cull_aggregate_ = rt.kernel(program, "mm_cull_aggregate");
    const size_t groups = (state.heap_sets() + cl::Runtime::kWorkGroupSize - 1) / cl::Runtime::kWorkGroupSize;
    partial_ = rt.buffer(sizeof(pv_heap_summary) * groups, "heap summaries");
    counter_ = rt.buffer(sizeof(uint32_t), "memory manager counter");
}

void MemoryManager::run_passes(uint32_t passes, uint32_t walk_links, cl_mem journal,
                               uint32_t journal_capacity, cl_mem counters) {
    cl::Runtime& rt = state_.runtime();
    const uint32_t sets = state_.heap_sets();
    for (uint32_t pass = 0; pass < passes; ++pass)
        for (uint32_t parity = 0; parity < 2; ++parity) {
            cl::set_args(balance_.get(), state_.data_buffer(), state_.heap_buffer(), sets, parity, walk_links,
                         journal, journal_capacity, counters);
            rt.run(balance_.get(), sets, "mm_balance");
        }
}

HeapBalance MemoryManager::balance(uint32_t passes, uint32_t walk_links) {
    run_passes(passes, walk_links, nullptr, 0, nullptr);
    return measure();
}

void MemoryManager::balance_journalled(uint32_t passes, cl_mem journal, uint32_t journal_capacity,
                                       cl_mem counters) {
    run_passes(passes, kDesignWalkLinks, journal, journal_capacity, counters);
}

HeapBalance MemoryManager::measure() {
    cl::Runtime& rt = state_.runtime();
    const uint32_t sets = state_.heap_sets();
    static_assert(cl::Runtime::kWorkGroupSize <= PV_REDUCE_GROUP_MAX,
                  "mm_reduce's local arrays hold one group");
    const size_t local = std::min<size_t>(cl::Runtime::kWorkGroupSize, rt.device().max_work_group_size);
    const size_t groups = (sets + local - 1) / local;
    cl::set_args(reduce_.get(), state_.heap_buffer(), sets, partial_);
    rt.run(reduce_.get(), sets, "mm_reduce");
    std::vector<pv_heap_summary> partial(groups);
    rt.read(partial_.get(), 0, sizeof(pv_heap_summary) * groups, partial.data());
    HeapBalance b{UINT32_MAX, 0, 0};
    for (const pv_heap_summary& p : partial) {
        b.min_length = std::min(b.min_length, p.min_length);
        b.max_length = std::max(b.max_length, p.max_length);
        b.total += p.total;
    }
    return b;
}

void MemoryManager::queue_shortest_set(cl_mem counters, uint32_t index) {
    const uint32_t sets = state_.heap_sets();
    cl::set_args(shortest_.get(), state_.heap_buffer(), sets, counters, index);
    // One set per work item up to a few work groups; beyond, each strides over several.
    state_.runtime().run(shortest_.get(), std::min<uint32_t>(sets, 1024), "mm_shortest");
}

MemoryReport MemoryManager::report() {
    const HeapBalance b = measure();
    MemoryReport r;
    r.capacity_nodes = state_.capacity();
    r.free_nodes = b.total;
    r.used_nodes = r.capacity_nodes - std::min<uint64_t>(b.total, r.capacity_nodes);
    r.heap_sets = state_.heap_sets();
    r.min_set_length = b.min_length;
    r.max_set_length = b.max_length;
    r.mean_set_length = double(b.total) / double(r.heap_sets);
    r.capacity_bytes = r.capacity_nodes * sizeof(pv_node);
    r.used_bytes = r.used_nodes * sizeof(pv_node);
    r.free_bytes = r.free_nodes * sizeof(pv_node);
    r.level = classify(r.capacity_nodes, r.free_nodes);
    r.needs_balancing = double(r.min_set_length) < kImbalancedSetShare * r.mean_set_length;
    return r;
}

uint32_t MemoryManager::growth_limit(const MemoryPolicy& policy) const {
    const cl::DeviceInfo& device = state_.runtime().device();
    uint64_t limit = device.max_alloc_bytes / sizeof(pv_node);
    // The renderer's copy, the journal and the other programs need room too.
    if (device.global_mem_bytes)
        limit = std::min<uint64_t>(limit, device.global_mem_bytes / 4 * 3 / sizeof(pv_node));
    if (policy.max_capacity_nodes) limit = std::min(limit, policy.max_capacity_nodes);
    limit = std::min<uint64_t>(limit, PV_NONE - 1u);
    return static_cast<uint32_t>(std::max<uint64_t>(limit, state_.capacity()));
}

GrowResult MemoryManager::grow(const MemoryPolicy& policy, uint32_t at_least) {
    GrowResult result;
    result.capacity_before = result.capacity_after = state_.capacity();
    const uint32_t limit = growth_limit(policy);
    if (limit <= state_.capacity()) {
        result.reason = "the Data Buffer is already at its limit of " + std::to_string(limit) + " nodes (" +
                        std::to_string(uint64_t{limit} * sizeof(pv_node) / (1024 * 1024)) + " MiB)";
        return result;
    }
    const double factor = std::max(policy.growth_factor, 1.0);
    uint64_t wanted = static_cast<uint64_t>(std::ceil(double(state_.capacity()) * factor));
    wanted = std::max<uint64_t>(wanted, uint64_t{state_.capacity()} + std::max<uint32_t>(at_least, 1));
    const uint32_t target = static_cast<uint32_t>(std::min<uint64_t>(wanted, limit));
    try {
        state_.grow(target);
    } catch (const std::exception& e) {
        result.reason = std::string("the device refused a Data Buffer of ") + std::to_string(target) +
                        " nodes: " + e.what();
        return result;
    }
    balance(policy.balance_passes);
    result.grown = true;
    result.capacity_after = state_.capacity();
    return result;
}

CullResult MemoryManager::cull(SvoId svo, const MemoryPolicy& policy) {
    cl::Runtime& rt = state_.runtime();
    CullResult result;
    const uint32_t depth = state_.depth(svo);
    result.depth_before = result.depth_after = depth;
    if (depth <= PV_MIN_DEPTH) {
        result.reason = "SVO " + std::to_string(svo.slot) + " is already at the coarsest depth (" +
                        std::to_string(PV_MIN_DEPTH) + ")";
        return result;
    }
    const uint64_t free_before = measure().total;

    // Level lists from the root down to depth - 1 (the nodes whose children are the leaves).
    std::vector<cl::Buffer> levels;
    std::vector<uint32_t> counts;
    const uint32_t root = state_.root(svo);
    levels.push_back(rt.buffer(sizeof(uint32_t), "cull level 0"));
    rt.write(levels[0].get(), 0, sizeof root, &root);
    counts.push_back(1);
    for (uint32_t level = 1; level < depth && counts.back() > 0; ++level) {
        const uint32_t in_count = counts.back();
        cl::Buffer out = rt.buffer(sizeof(uint32_t) * size_t{in_count} * 8, "cull level");
        const uint32_t zero = 0;
        rt.write(counter_.get(), 0, sizeof zero, &zero);
        cl::set_args(expand_.get(), state_.data_buffer(), levels.back(), in_count, out, counter_);
        rt.run(expand_.get(), in_count, "mm_expand");
        uint32_t out_count = 0;
        rt.read(counter_.get(), 0, sizeof out_count, &out_count);
        levels.push_back(std::move(out));
        counts.push_back(out_count);
    }
    const auto items_for = [&](uint32_t count) { return std::min(count, state_.heap_sets()); };
    if (counts.size() == depth) {  // there are nodes at depth - 1
        const uint32_t count = counts.back();
        cl::set_args(cull_.get(), state_.data_buffer(), state_.heap_buffer(), levels.back(), count,
                     items_for(count));
        rt.run(cull_.get(), items_for(count), "mm_cull");
    }
    for (int level = static_cast<int>(std::min<size_t>(counts.size(), depth - 1)) - 1; level >= 0; --level) {
        const uint32_t count = counts[static_cast<size_t>(level)];
        cl::set_args(cull_aggregate_.get(), state_.data_buffer(), state_.heap_buffer(),
                     levels[static_cast<size_t>(level)], count, items_for(count));
        rt.run(cull_aggregate_.get(), items_for(count), "mm_cull_aggregate");
    }
    state_.set_depth(svo, depth - 1);
    state_.mark_all_changed();
    const HeapBalance after = balance(policy.balance_passes);
    result.culled = true;
    result.depth_after = depth - 1;
    result.nodes_freed = after.total - std::min(after.total, free_before);
    return result;
}

}  // namespace pv
