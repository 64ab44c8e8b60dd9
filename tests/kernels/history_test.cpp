// Undo and redo through the Engine: strokes, layers, moves; across a memory growth and after a
// cull; bounded by size. "Equal" is the logical content: every leaf voxel with its colour and
// surface, per layer, and a clean validator — and for the exact path, the whole Voxel State
// byte for byte (a snapshot of all three buffers taken before the stroke).
#include <cstring>
#include <memory>
#include <sstream>

#include "polyvox/interchange/replay.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "support/test_runtime.h"

namespace pv::interchange {
namespace {

using Painting = std::vector<std::pair<LayerId, std::vector<LeafVoxel>>>;

Painting painting(Engine& e) {
    Painting out;
    const VoxelStateSnapshot s = e.state().snapshot();
    for (const Layer& l : e.layers())
        out.push_back({l.id, leaf_voxels(s, e.state().root(l.svo), e.state().depth(l.svo))});
    return out;
}

// A stroke of `points` with a brush, as the controls would send it.
void stroke(Engine& e, std::vector<glm::vec3> points, float size, glm::vec4 colour,
            const char* tool = "add") {
    PaintSegment prototype;
    prototype.layer = *e.selected();
    prototype.brush.tool = tool;
    prototype.brush.extent = glm::vec3(size);
    prototype.brush.colour = colour;
    for (const PaintSegment& s : stroke_segments(points, prototype)) {
        const CommandResult r = e.run(s);
        ASSERT_TRUE(r.ok) << r.error;
    }
}

// The whole Voxel State, byte for byte.
bool same_bytes(const VoxelStateSnapshot& a, const VoxelStateSnapshot& b) {
    return a.nodes.size() == b.nodes.size() && a.heap.size() == b.heap.size() && a.heads == b.heads &&
           std::memcmp(a.nodes.data(), b.nodes.data(), sizeof(pv_node) * a.nodes.size()) == 0 &&
           std::memcmp(a.heap.data(), b.heap.data(), sizeof(pv_heap_set) * a.heap.size()) == 0;
}

std::unique_ptr<Engine> make_engine(uint32_t capacity = 1u << 18) {
    auto e = std::make_unique<Engine>(test::runtime(),
                                      EngineDesc{.voxel_state = {.capacity_nodes = capacity, .heap_sets = 16},
                                                 .memory = {},
                                                 .history_bytes = kDefaultHistoryBytes});
    EXPECT_TRUE(e->run(CreateLayer{"canvas", {0, 0, 0}, {1, 0, 0, 0}, 0.01f, 7}).ok);
    return e;
}

TEST(History, UndoTakesAStrokeBackAndRedoPutsItAgain) {
    auto engine = make_engine();
    Engine& e = *engine;
    stroke(e, {{0.3f, 0.3f, 0.3f}, {0.6f, 0.5f, 0.4f}}, 0.12f, {1, 0, 0, 1});
    const Painting first = painting(e);
    stroke(e, {{0.5f, 0.3f, 0.3f}, {0.5f, 0.7f, 0.6f}}, 0.1f, {0, 0, 1, 1});
    stroke(e, {{0.45f, 0.45f, 0.35f}}, 0.15f, {0, 1, 0, 1}, "paint");
    const Painting third = painting(e);
    ASSERT_NE(first, third);

    ASSERT_TRUE(e.run(Undo{}).ok);
    ASSERT_TRUE(e.run(Undo{}).ok);
    EXPECT_EQ(painting(e), first);
    PV_EXPECT_VALID(e.state());
    ASSERT_TRUE(e.run(Redo{}).ok);
    ASSERT_TRUE(e.run(Redo{}).ok);
    EXPECT_EQ(painting(e), third);
    PV_EXPECT_VALID(e.state());
    EXPECT_FALSE(e.run(Redo{}).ok);

    // Undo everything: an empty canvas; then a new stroke drops the redo side.
    while (e.history().undo_count() > 1) ASSERT_TRUE(e.run(Undo{}).ok);  // keep the layer's creation
    EXPECT_TRUE(painting(e).front().second.empty());
    stroke(e, {{0.2f, 0.2f, 0.2f}}, 0.1f, {1, 1, 1, 1});
    EXPECT_EQ(e.history().redo_count(), 0u);
    PV_EXPECT_VALID(e.state());
}

TEST(History, UndoAndRedoOfStrokesGiveBackTheStateByteForByteOnTheDevice) {
    auto engine = make_engine();
    Engine& e = *engine;
    stroke(e, {{0.3f, 0.3f, 0.3f}, {0.6f, 0.5f, 0.4f}}, 0.12f, {1, 0, 0, 1});
    const VoxelStateSnapshot first = e.state().snapshot();
    stroke(e, {{0.5f, 0.3f, 0.3f}, {0.5f, 0.7f, 0.6f}}, 0.1f, {0, 0, 1, 1});
    const VoxelStateSnapshot second = e.state().snapshot();
    stroke(e, {{0.45f, 0.45f, 0.35f}, {0.3f, 0.6f, 0.5f}}, 0.06f, {0, 1, 0, 1}, "remove");
    const VoxelStateSnapshot third = e.state().snapshot();
    ASSERT_FALSE(same_bytes(second, third));
    const uint64_t rebuilt = e.totals().history_rebuilt;

    ASSERT_TRUE(e.run(Undo{}).ok);
    EXPECT_TRUE(same_bytes(e.state().snapshot(), second));
    ASSERT_TRUE(e.run(Undo{}).ok);
    EXPECT_TRUE(same_bytes(e.state().snapshot(), first));
    ASSERT_TRUE(e.run(Redo{}).ok);
    EXPECT_TRUE(same_bytes(e.state().snapshot(), second));
    ASSERT_TRUE(e.run(Redo{}).ok);
    EXPECT_TRUE(same_bytes(e.state().snapshot(), third));
    EXPECT_EQ(e.totals().history_exact, 4u);
    EXPECT_EQ(e.totals().history_rebuilt, rebuilt);
    // Undone and painted over: the new stroke's undo is exact too.
    ASSERT_TRUE(e.run(Undo{}).ok);
    stroke(e, {{0.2f, 0.6f, 0.6f}}, 0.08f, {1, 1, 0, 1}, "add");
    ASSERT_TRUE(e.run(Undo{}).ok);
    EXPECT_TRUE(same_bytes(e.state().snapshot(), second));
    EXPECT_EQ(e.totals().history_exact, 6u);
    PV_EXPECT_VALID(e.state());
}

TEST(History, AStateThatIsNotTheStrokesEndIsRebuiltNotOverwritten) {
    auto engine = make_engine();
    Engine& e = *engine;
    stroke(e, {{0.3f, 0.3f, 0.3f}, {0.6f, 0.5f, 0.4f}}, 0.12f, {1, 0, 0, 1});
    const Painting before = painting(e);
    stroke(e, {{0.5f, 0.3f, 0.3f}, {0.5f, 0.7f, 0.6f}}, 0.1f, {0, 0, 1, 1});
    // Behind the Engine's back, one free node's link changes (no layout epoch change): the
    // state is no longer exactly the stroke's end, so undo must not write the record back.
    VoxelStateSnapshot s = e.state().snapshot();
    const uint32_t head = s.heap[3].head;
    ASSERT_NE(head, PV_NONE);
    pv_node changed = s.nodes[head];
    changed.attr[0] ^= 1u;
    e.state().runtime().write(e.state().data_buffer(), sizeof(pv_node) * head, sizeof changed, &changed);
    const uint64_t exact = e.totals().history_exact;
    ASSERT_TRUE(e.run(Undo{}).ok);
    EXPECT_EQ(e.totals().history_exact, exact);
    EXPECT_EQ(painting(e), before);
    PV_EXPECT_VALID(e.state());
}

TEST(History, UndoWorksAcrossAGrowthOfTheDataBuffer) {
    auto engine = make_engine(3000);
    Engine& e = *engine;
    stroke(e, {{0.2f, 0.2f, 0.2f}}, 0.06f, {1, 0, 0, 1});
    const Painting before = painting(e);
    const uint32_t capacity = e.state().capacity();
    stroke(e, {{0.3f, 0.3f, 0.3f}, {0.9f, 0.8f, 0.7f}}, 0.2f, {0, 1, 0, 1});
    ASSERT_GT(e.state().capacity(), capacity) << "the stroke should have needed a growth";
    const Painting after = painting(e);
    const uint64_t rebuilt = e.totals().history_rebuilt;
    ASSERT_TRUE(e.run(Undo{}).ok);
    EXPECT_EQ(e.totals().history_rebuilt, rebuilt + 1)
        << "a growth during the stroke: only the rebuild is safe";
    EXPECT_EQ(painting(e), before);
    PV_EXPECT_VALID(e.state());
    ASSERT_TRUE(e.run(Redo{}).ok);
    EXPECT_EQ(painting(e), after);
    PV_EXPECT_VALID(e.state());
}

TEST(History, AfterACullUndoGoesBackToTheCulledPainting) {
    Engine e(test::runtime(), {.voxel_state = {.capacity_nodes = 12000, .heap_sets = 4},
                               .memory = {.max_capacity_nodes = 12000},
                               .history_bytes = kDefaultHistoryBytes});
    ASSERT_TRUE(e.run(CreateLayer{"canvas", {0, 0, 0}, {1, 0, 0, 0}, 0.005f, 8}).ok);
    PaintSegment big;
    big.layer = LayerId{0};
    big.brush.extent = glm::vec3(0.18f);
    big.p0 = {0.15f, 0.2f, 0.25f};
    big.p1 = {1.0f, 0.95f, 0.6f};
    big.phase = PV_PHASE_BEGIN;
    const CommandResult culled = e.run(big);
    ASSERT_TRUE(culled.ok) << culled.error;
    ASSERT_GE(culled.culls, 1u);
    bool warned = false;
    for (const std::string& w : culled.warnings)
        warned |= w.find("undo history was cleared") != std::string::npos;
    EXPECT_TRUE(warned);
    const Painting after_cull = painting(e);
    stroke(e, {{0.3f, 0.9f, 0.3f}}, 0.05f, {0, 0, 1, 1});
    ASSERT_TRUE(e.run(Undo{}).ok);
    EXPECT_EQ(painting(e), after_cull);
    PV_EXPECT_VALID(e.state());
    EXPECT_FALSE(e.run(Undo{}).ok) << "nothing before the cull can be undone";
}

TEST(History, LayersComeAndGoAndMovesAreOneEntryPerGrab) {
    auto engine = make_engine();
    Engine& e = *engine;
    stroke(e, {{0.3f, 0.3f, 0.3f}}, 0.2f, {1, 0.5f, 0, 1});
    const Painting painted = painting(e);
    ASSERT_TRUE(e.run(DeleteLayer{0}).ok);
    EXPECT_TRUE(e.layers().empty());
    ASSERT_TRUE(e.run(Undo{}).ok);
    ASSERT_EQ(e.layers().size(), 1u);
    EXPECT_EQ(painting(e), painted);
    PV_EXPECT_VALID(e.state());

    const glm::vec3 start = e.layer(LayerId{0})->position;
    for (int f = 1; f <= 30; ++f)
        ASSERT_TRUE(
            e.run(TransformLayer{0, start + glm::vec3(0.01f * float(f), 0, 0), {1, 0, 0, 0}, 0.01f}).ok);
    const size_t entries = e.history().undo_count();
    ASSERT_TRUE(e.run(Undo{}).ok);
    EXPECT_EQ(e.layer(LayerId{0})->position, start) << "one undo takes back the whole grab";
    EXPECT_EQ(e.history().undo_count(), entries - 1);

    ASSERT_TRUE(e.run(CreateLayer{"second", {1, 0, 0}, {1, 0, 0, 0}, 0.02f, 6}).ok);
    EXPECT_EQ(e.layers().size(), 2u);
    ASSERT_TRUE(e.run(Undo{}).ok);
    EXPECT_EQ(e.layers().size(), 1u);
    ASSERT_TRUE(e.run(Redo{}).ok);
    EXPECT_EQ(e.layers().size(), 2u);
    PV_EXPECT_VALID(e.state());
}

TEST(History, IsBoundedBySizeDroppingTheOldest) {
    Engine e(test::runtime(), {.voxel_state = {.capacity_nodes = 1u << 18, .heap_sets = 16},
                               .memory = {},
                               .history_bytes = 256 * 1024});
    ASSERT_TRUE(e.run(CreateLayer{"canvas", {0, 0, 0}, {1, 0, 0, 0}, 0.01f, 7}).ok);
    for (int i = 0; i < 12; ++i) stroke(e, {{0.1f + 0.08f * float(i), 0.3f, 0.3f}}, 0.1f, {1, 0, 0, 1});
    EXPECT_LE(e.history().bytes(), 256u * 1024u);
    EXPECT_GT(e.history().dropped(), 0u);
    EXPECT_GE(e.history().undo_count(), 1u);
    while (e.run(Undo{}).ok) {
    }
    PV_EXPECT_VALID(e.state());
    EXPECT_FALSE(painting(e).empty());
}

}  // namespace
}  // namespace pv::interchange
