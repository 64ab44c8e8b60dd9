// history_record_test.cpp — what a stroke's undo record holds (interchange/history.h), on the host
// alone: every node the stroke wrote once, in the order first written, with its first
// before-image, whatever the segments wrote again; node indices far apart (the bitmap grows).
#include <gtest/gtest.h>

#include "polyvox/interchange/history.h"

namespace pv::interchange {
namespace {

pv_node node_with(uint32_t marker) {
    pv_node n{};
    n.child[0] = marker;
    return n;
}

pv_journal_entry entry(uint32_t index, uint32_t marker) { return {index, node_with(marker)}; }

TEST(HistoryRecord, KeepsEachNodesFirstBeforeImageInTheOrderFirstWritten) {
    History h;
    h.begin_stroke(7);
    // Two segments; nodes 5 and 3 are written again by the second, with later images.
    h.add_segment({{entry(5, 50), entry(3, 30), entry(5, 51)}, {pv_heap_set{}}});
    h.add_segment({{entry(3, 31), entry(4'000'000, 40), entry(64, 6), entry(5, 52), entry(63, 7)}, {}});
    const std::vector<uint32_t> expected = {5, 3, 4'000'000, 64, 63};
    EXPECT_EQ(h.touched(), expected);

    std::vector<pv_node> after;
    for (uint32_t i = 0; i < expected.size(); ++i) after.push_back(node_with(1000 + i));
    ASSERT_TRUE(h.end_stroke(after, {pv_heap_set{}}, 7)) << "the nodes changed";
    ASSERT_EQ(h.undo_count(), 1u);
    const auto* record = std::get_if<StrokeRecord>(h.newest());
    ASSERT_NE(record, nullptr);
    const uint32_t first_images[] = {50, 30, 40, 6, 7};
    ASSERT_EQ(record->before.size(), 5u);
    ASSERT_EQ(record->after.size(), 5u);
    for (size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(record->before[i].index, expected[i]);
        EXPECT_EQ(record->before[i].node.child[0], first_images[i]) << "node " << expected[i];
        EXPECT_EQ(record->after[i].index, expected[i]);
        EXPECT_EQ(record->after[i].node.child[0], 1000 + i);
    }
    EXPECT_EQ(record->layout_epoch, 7u) << "every image and both heaps are known: exact";
}

TEST(HistoryRecord, AStrokeThatWroteNodesBackAsTheyWereIsNoEntry) {
    History h;
    h.begin_stroke();
    h.add_segment({{entry(9, 90), entry(2, 20)}, {}});
    EXPECT_FALSE(h.end_stroke({node_with(90), node_with(20)}));
    EXPECT_EQ(h.undo_count(), 0u);
    // A new stroke starts with nothing seen: node 9 is recorded again.
    h.begin_stroke();
    h.add_segment({{entry(9, 91)}, {}});
    EXPECT_EQ(h.touched(), std::vector<uint32_t>{9});
}

}  // namespace
}  // namespace pv::interchange
