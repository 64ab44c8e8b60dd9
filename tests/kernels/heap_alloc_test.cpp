// Allocation and freeing from kernels through heap.clh: exact counts, a clean validator after
// every dispatch, and a set that runs dry reporting failure without corrupting anything.
#include <algorithm>
#include <random>

#include "support/test_runtime.h"

namespace pv {
namespace {

// Drives the attach/detach test kernels over one Voxel State.
class HeapExercise {
public:
    explicit HeapExercise(VoxelState& state)
        : state_(state),
          rt_(state.runtime()),
          attach_(rt_.kernel(test::test_program("heap_exercise.cl"), "attach_children")),
          detach_(rt_.kernel(test::test_program("heap_exercise.cl"), "detach_children")) {}

    struct Attached {
        std::vector<uint32_t> children;   // parents.size() * fanout, PV_NONE where allocation failed
        std::vector<uint32_t> allocated;  // per parent
    };

    Attached attach(const std::vector<uint32_t>& parents, uint32_t fanout) {
        EXPECT_LE(parents.size(), state_.heap_sets()) << "one work item per heap set at most";
        const uint32_t count = static_cast<uint32_t>(parents.size());
        cl::Buffer parent_buf = upload(parents, "parents");
        cl::Buffer children_buf = rt_.buffer(sizeof(uint32_t) * count * fanout, "children");
        cl::Buffer allocated_buf = rt_.buffer(sizeof(uint32_t) * count, "allocated");
        cl::set_args(attach_.get(), state_.data_buffer(), state_.heap_buffer(), parent_buf, count, fanout,
                     children_buf, allocated_buf);
        rt_.run(attach_.get(), count, "attach_children");
        Attached out{std::vector<uint32_t>(count * fanout), std::vector<uint32_t>(count)};
        rt_.read(children_buf.get(), 0, sizeof(uint32_t) * out.children.size(), out.children.data());
        rt_.read(allocated_buf.get(), 0, sizeof(uint32_t) * count, out.allocated.data());
        return out;
    }

    void detach(const std::vector<uint32_t>& parents) {
        const uint32_t count = static_cast<uint32_t>(parents.size());
        cl::Buffer parent_buf = upload(parents, "parents");
        cl::set_args(detach_.get(), state_.data_buffer(), state_.heap_buffer(), parent_buf, count);
        rt_.run(detach_.get(), count, "detach_children");
        rt_.finish();
    }

private:
    cl::Buffer upload(const std::vector<uint32_t>& values, const char* what) {
        cl::Buffer buf = rt_.buffer(sizeof(uint32_t) * std::max<size_t>(values.size(), 1), what);
        rt_.write(buf.get(), 0, sizeof(uint32_t) * values.size(), values.data());
        return buf;
    }

    VoxelState& state_;
    cl::Runtime& rt_;
    cl::Kernel attach_;
    cl::Kernel detach_;
};

void expect_middles_balanced(const VoxelState& state) {
    const VoxelStateSnapshot s = state.snapshot();
    for (size_t i = 0; i < s.heap.size(); ++i) {
        const pv_heap_set& h = s.heap[i];
        if (h.length == 0) continue;
        const uint32_t before = h.length - 1 - h.after_middle;
        EXPECT_LE(std::max(before, h.after_middle) - std::min(before, h.after_middle), 1u) << "set " << i;
    }
}

TEST(HeapAlloc, BuildsAndFreesAThreeLevelSubtree) {
    VoxelState state(test::runtime(), {.capacity_nodes = 4096, .heap_sets = 16, .max_svos = 2});
    HeapExercise heap(state);
    const SvoId svo = state.create_svo();
    const uint32_t root = state.root(svo);
    PV_EXPECT_VALID(state);

    const auto level1 = heap.attach({root}, 8);
    EXPECT_EQ(level1.allocated, std::vector<uint32_t>{8});
    PV_EXPECT_VALID(state);

    const auto level2 = heap.attach(level1.children, 8);
    EXPECT_EQ(level2.allocated, std::vector<uint32_t>(8, 8));
    PV_EXPECT_VALID(state);

    const std::vector<uint32_t> level3_parents(level2.children.begin(), level2.children.begin() + 16);
    const auto level3 = heap.attach(level3_parents, 5);
    EXPECT_EQ(level3.allocated, std::vector<uint32_t>(16, 5));
    PV_EXPECT_VALID(state);
    expect_middles_balanced(state);

    const uint64_t used = 1 + 8 + 64 + 16 * 5;
    EXPECT_EQ(state.free_nodes(), state.capacity() - used);
    const ValidationReport report = validate(state.snapshot());
    EXPECT_EQ(report.used_nodes, used);

    // Every allocated index is distinct: nothing was handed out twice.
    std::vector<uint32_t> all = level1.children;
    all.insert(all.end(), level2.children.begin(), level2.children.end());
    all.insert(all.end(), level3.children.begin(), level3.children.end());
    all.push_back(root);
    std::sort(all.begin(), all.end());
    EXPECT_EQ(std::adjacent_find(all.begin(), all.end()), all.end());

    heap.detach(level3_parents);
    PV_EXPECT_VALID(state);
    heap.detach(level1.children);
    PV_EXPECT_VALID(state);
    heap.detach({root});
    PV_EXPECT_VALID(state);
    expect_middles_balanced(state);
    EXPECT_EQ(state.free_nodes(), state.capacity() - 1);
}

TEST(HeapAlloc, ASetRunningDryReportsFailureAndCorruptsNothing) {
    // 40 nodes over 4 sets: 10 each. The root comes from set 0, its 8 children too (root work item
    // is g = 0), leaving set 0 with one node.
    VoxelState state(test::runtime(), {.capacity_nodes = 40, .heap_sets = 4, .max_svos = 1});
    HeapExercise heap(state);
    const uint32_t root = state.root(state.create_svo());
    const auto level1 = heap.attach({root}, 8);
    ASSERT_EQ(level1.allocated[0], 8u);

    const std::vector<uint32_t> parents(level1.children.begin(), level1.children.begin() + 4);
    const auto level2 = heap.attach(parents, 8);
    EXPECT_EQ(level2.allocated, (std::vector<uint32_t>{1, 8, 8, 8}));
    for (uint32_t i = 1; i < 8; ++i) EXPECT_EQ(level2.children[i], PV_NONE) << "failed allocation " << i;
    PV_EXPECT_VALID(state);
    const VoxelStateSnapshot s = state.snapshot();
    EXPECT_EQ(s.heap[0].length, 0u);
    EXPECT_EQ(s.heap[0].head, PV_NONE);
    EXPECT_EQ(state.free_nodes(), 40u - 1 - 8 - 25);

    // The set stays usable once nodes come back to it.
    heap.detach({parents[0]});
    PV_EXPECT_VALID(state);
    EXPECT_EQ(heap.attach({parents[0]}, 1).allocated[0], 1u);
    PV_EXPECT_VALID(state);
}

TEST(HeapAlloc, RandomAttachAndDetachKeepsEveryInvariant) {
    VoxelState state(test::runtime(), {.capacity_nodes = 3000, .heap_sets = 24, .max_svos = 1});
    HeapExercise heap(state);
    std::mt19937 rng(20261213);
    std::vector<uint32_t> leaves_with_room{state.root(state.create_svo())};  // nodes with no children yet
    std::vector<uint32_t> parents_of_leaves;
    for (int round = 0; round < 30; ++round) {
        if (rng() % 3 != 0 && !leaves_with_room.empty()) {
            std::shuffle(leaves_with_room.begin(), leaves_with_room.end(), rng);
            const size_t n = std::min<size_t>(leaves_with_room.size(), 1 + rng() % state.heap_sets());
            std::vector<uint32_t> parents(leaves_with_room.end() - n, leaves_with_room.end());
            leaves_with_room.resize(leaves_with_room.size() - n);
            const auto added = heap.attach(parents, 1 + rng() % 8);
            for (uint32_t c : added.children)
                if (c != PV_NONE) leaves_with_room.push_back(c);
            parents_of_leaves.insert(parents_of_leaves.end(), parents.begin(), parents.end());
        } else if (!parents_of_leaves.empty()) {
            // Free the children of parents whose children are all still leaves.
            const VoxelStateSnapshot s = state.snapshot();
            std::vector<uint32_t> ready;
            for (uint32_t p : parents_of_leaves) {
                bool leaves_only = true;
                for (uint32_t c : s.nodes[p].child)
                    if (c != PV_NONE)
                        for (uint32_t g : s.nodes[c].child) leaves_only &= g == PV_NONE;
                if (leaves_only && ready.size() < state.heap_sets()) ready.push_back(p);
            }
            for (uint32_t p : ready) {
                for (uint32_t c : s.nodes[p].child)
                    leaves_with_room.erase(std::remove(leaves_with_room.begin(), leaves_with_room.end(), c),
                                           leaves_with_room.end());
                parents_of_leaves.erase(std::find(parents_of_leaves.begin(), parents_of_leaves.end(), p));
                leaves_with_room.push_back(p);
            }
            heap.detach(ready);
        }
        PV_EXPECT_VALID(state);
        expect_middles_balanced(state);
        if (HasFailure()) break;
    }
}

}  // namespace
}  // namespace pv
