#include "support/test_heaps.h"

#include "polyvox/voxel_state/free_lists.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace pv::test {

uint64_t total_length(const std::vector<uint32_t>& lengths) {
    return std::accumulate(lengths.begin(), lengths.end(), uint64_t{0});
}

std::vector<uint32_t> random_lengths(uint32_t sets, uint32_t max_length, uint32_t seed) {
    std::mt19937 rng(seed);
    std::vector<uint32_t> lengths(sets);
    for (uint32_t& x : lengths) x = std::uniform_int_distribution<uint32_t>(0, max_length)(rng);
    if (total_length(lengths) == 0) lengths[0] = 1;
    return lengths;
}

void set_free_lists(VoxelState& state, const std::vector<uint32_t>& lengths, uint32_t seed) {
    VoxelStateSnapshot s = state.snapshot();
    if (lengths.size() != s.heap.size() || total_length(lengths) != s.nodes.size())
        throw std::invalid_argument("set_free_lists: " + std::to_string(lengths.size()) +
                                    " lengths summing to " + std::to_string(total_length(lengths)) + " for " +
                                    std::to_string(s.heap.size()) + " sets and " +
                                    std::to_string(s.nodes.size()) + " nodes");
    std::vector<uint32_t> order(s.nodes.size());
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), std::mt19937(seed));
    size_t next = 0;
    for (size_t set = 0; set < lengths.size(); ++set) {
        const uint32_t length = lengths[set];
        thread_free_list(s, static_cast<uint32_t>(set), order.data() + next, length);
        next += length;
    }
    for (uint32_t& head : s.heads) head = PV_NONE;
    state.restore(s);
}

}  // namespace pv::test
