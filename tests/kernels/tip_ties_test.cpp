// Issue 14 ("painted wrong"), exact ties: a voxel centre on the tip's surface is inside, for a dab,
// for a segment and at both ends of every piece of a split segment, on the device as in the CPU
// reference. Strokes go through the real Engine (layer_stroke, the Tool Executer on PoCL) into a
// layer whose voxel size is 1/64 m, so that every position and extent is exact in binary.
#include <cstdint>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "polyvox/interchange/controls.h"
#include "polyvox/interchange/engine.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "support/test_runtime.h"

namespace pv::interchange {
namespace {

using Key = std::tuple<uint32_t, uint32_t, uint32_t>;

constexpr float kVoxel = 1.0f / 64.0f;  // metres

// Voxel coordinates (of the layer at the world origin) in world metres.
glm::vec3 at(float x, float y, float z) { return glm::vec3(x, y, z) * kVoxel; }

struct Painter {
    Engine engine{test::runtime(),
                  {.voxel_state = {.capacity_nodes = 1u << 17}, .memory = {}, .history_bytes = 1u << 20}};
    LayerId layer;
    Brush brush;

    explicit Painter(uint32_t shape) {
        const CommandResult r = engine.run(CreateLayer{"ties", {0, 0, 0}, {1, 0, 0, 0}, kVoxel, 6});
        EXPECT_TRUE(r.ok) << r.error;
        layer = engine.layers().back().id;
        brush.shape = shape;
        brush.extent = glm::vec3(6.0f, 4.0f, 4.0f) * kVoxel;  // half extents 3, 2, 2 voxels
    }

    PaintSegment segment(glm::vec3 p0, glm::vec3 p1, uint32_t phase) const {
        PaintSegment s;
        s.layer = layer;
        s.brush = brush;
        s.p0 = p0;
        s.p1 = p1;
        s.phase = phase;
        return s;
    }

    void run(const PaintSegment& s) {
        const CommandResult r = engine.run(s);
        EXPECT_TRUE(r.ok) << r.error;
    }

    std::set<Key> voxels() {
        std::set<Key> out;
        const Layer& l = *engine.layer(layer);
        for (const LeafVoxel& v : leaf_voxels(engine.state().snapshot(), engine.state().root(l.svo), 6))
            out.insert({v.i, v.j, v.k});
        return out;
    }
};

// The stroke from (16.5, 16.5, 16.5) to (20.5, 16.5, 16.5) in voxels: as one segment; as a dab
// and a segment (a controller's stroke, or a replayed one); and as a dab and the segment split by
// split_segment into pieces no longer than `max_length` voxels (0: not split).
std::set<Key> paint(uint32_t shape, bool dab_first, float max_length) {
    Painter p(shape);
    const glm::vec3 a = at(16.5f, 16.5f, 16.5f), b = at(20.5f, 16.5f, 16.5f);
    if (dab_first) p.run(p.segment(a, a, PV_PHASE_BEGIN));
    const PaintSegment whole = p.segment(a, b, dab_first ? PV_PHASE_END : PV_PHASE_BEGIN);
    if (max_length <= 0.0f) {
        p.run(whole);
    } else {
        const std::vector<PaintSegment> pieces = split_segment(whole, whole.orientation, max_length * kVoxel);
        EXPECT_EQ(pieces.size(), size_t(4.0f / max_length));
        for (const PaintSegment& piece : pieces) p.run(piece);
    }
    PV_EXPECT_VALID(p.engine.state());
    return p.voxels();
}

TEST(TipTies, ABoxStrokeKeepsBothEndFacesAsOneSegmentOrAsSplitPieces) {
    // By hand: x centres 13.5 .. 23.5 (16.5 - 3 .. 20.5 + 3: 11 of them), y and z 14.5 .. 18.5
    // (5 each): 11 x 5 x 5 = 275 voxels. The end faces x = 13.5 and x = 23.5 lie on voxel centres.
    std::set<Key> expected;
    for (uint32_t i = 13; i <= 23; ++i)
        for (uint32_t j = 14; j <= 18; ++j)
            for (uint32_t k = 14; k <= 18; ++k) expected.insert({i, j, k});
    ASSERT_EQ(expected.size(), 275u);
    struct Case {
        bool dab_first;
        float max_length;
        const char* what;
    };
    for (const Case& c :
         {Case{false, 0.0f, "one segment"}, Case{true, 0.0f, "a dab and one segment"},
          Case{true, 2.0f, "a dab and two pieces"}, Case{true, 1.0f, "a dab and four pieces"}}) {
        const std::set<Key> got = paint(PV_TIP_BOX, c.dab_first, c.max_length);
        EXPECT_EQ(got.size(), 275u) << c.what;
        EXPECT_EQ(got, expected) << c.what;
        EXPECT_EQ(got.count({23, 16, 16}), 1u) << c.what << ": the end face";
    }
}

TEST(TipTies, AnEllipsoidStrokeKeepsItsEndCapsAsOneSegmentOrAsSplitPieces) {
    // The same stroke with a 6 x 4 x 4 ellipsoid: exactly, in integers on doubled coordinates
    // (2 i + 1 for voxel i), the centres within the capsule, boundary included.
    std::set<Key> expected;
    for (int64_t i = 0; i < 64; ++i)
        for (int64_t j = 0; j < 64; ++j)
            for (int64_t k = 0; k < 64; ++k) {
                const int64_t x = 2 * i + 1, gx = x < 33 ? 33 - x : x > 41 ? x - 41 : 0;
                const int64_t gy = 2 * j + 1 - 33, gz = 2 * k + 1 - 33;
                // (gx / 6)^2 + (gy / 4)^2 + (gz / 4)^2 <= 1, times 36 * 16.
                if (gx * gx * 16 + (gy * gy + gz * gz) * 36 <= 36 * 16)
                    expected.insert({uint32_t(i), uint32_t(j), uint32_t(k)});
            }
    EXPECT_EQ(expected.count({23, 16, 16}), 1u);  // the far end cap's tip, a tie
    for (const float max_length : {0.0f, 2.0f, 1.0f}) {
        const std::set<Key> got = paint(PV_TIP_ELLIPSOID, true, max_length);
        EXPECT_EQ(got, expected) << "pieces no longer than " << max_length << " voxels (0: one segment)";
    }
}

}  // namespace
}  // namespace pv::interchange
