#include "polyvox/voxel_state/free_lists.h"

#include <stdexcept>
#include <string>

namespace pv {

void thread_free_list(VoxelStateSnapshot& s, uint32_t set, const uint32_t* nodes, size_t length) {
    pv_heap_set& h = s.heap[set];
    h = {PV_NONE, PV_NONE, static_cast<uint32_t>(length), 0};
    for (size_t i = 0; i < length; ++i) {
        pv_node& node = s.nodes[nodes[i]];
        node = {};
        node.meta = PV_META_FREE;
        for (uint32_t& c : node.child) c = PV_NONE;
        node.child[PV_LINK_HEADWARD] = i == 0 ? PV_NONE : nodes[i - 1];
        node.child[PV_LINK_TAILWARD] = i + 1 == length ? PV_NONE : nodes[i + 1];
    }
    if (length) {
        const size_t before = (length - 1) / 2;
        h.head = nodes[0];
        h.middle = nodes[before];
        h.after_middle = static_cast<uint32_t>(length - 1 - before);
    }
}

uint64_t rebuild_free_lists(VoxelStateSnapshot& s) {
    const size_t capacity = s.nodes.size();
    std::vector<uint8_t> used(capacity, 0);
    std::vector<uint32_t> stack;
    for (uint32_t root : s.heads) {
        if (root == PV_NONE) continue;
        stack.push_back(root);
        while (!stack.empty()) {
            const uint32_t n = stack.back();
            stack.pop_back();
            if (n >= capacity)
                throw std::invalid_argument("rebuild_free_lists: node " + std::to_string(n) +
                                            " is out of range");
            if (used[n])
                throw std::invalid_argument("rebuild_free_lists: node " + std::to_string(n) +
                                            " is reached twice");
            used[n] = 1;
            for (uint32_t c : s.nodes[n].child)
                if (c != PV_NONE) stack.push_back(c);
        }
    }
    std::vector<uint32_t> free;
    free.reserve(capacity);
    for (uint32_t n = 0; n < capacity; ++n)
        if (!used[n]) free.push_back(n);
    const size_t sets = s.heap.size();
    size_t next = 0;
    for (size_t set = 0; set < sets; ++set) {
        // The first (free % sets) sets get one node more, as heap_init_sets does.
        const size_t length = free.size() / sets + (set < free.size() % sets ? 1 : 0);
        thread_free_list(s, static_cast<uint32_t>(set), free.data() + next, length);
        next += length;
    }
    return free.size();
}

}  // namespace pv
