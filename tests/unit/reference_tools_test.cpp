// The CPU reference of the built-in tools (reference_tools.h) against exact, hand-computed results.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "polyvox/gpu/surface.h"
#include "polyvox/yggdrasil/reference_tools.h"

namespace pv::reference {
namespace {

using Key = std::tuple<uint32_t, uint32_t, uint32_t>;

// Voxels whose centre lies within r of c, in exact integer arithmetic on doubled coordinates.
std::set<Key> exact_ball(const int c2[3], int r2, uint32_t side) {
    std::set<Key> out;
    for (uint32_t i = 0; i < side; ++i)
        for (uint32_t j = 0; j < side; ++j)
            for (uint32_t k = 0; k < side; ++k) {
                const int64_t dx = 2 * int64_t(i) + 1 - c2[0], dy = 2 * int64_t(j) + 1 - c2[1],
                              dz = 2 * int64_t(k) + 1 - c2[2];
                if (dx * dx + dy * dy + dz * dz <= int64_t(r2) * r2) out.insert({i, j, k});
            }
    return out;
}

std::set<Key> keys(const ReferenceSvo& svo) {
    std::set<Key> out;
    for (const auto& [key, voxel] : svo.voxels()) out.insert({key.i, key.j, key.k});
    return out;
}

pv_stroke coloured_dab(float x, float y, float z, float diameter, float r, float g, float b) {
    pv_stroke s = make_stroke(x, y, z, x, y, z, diameter);
    s.colour[0] = r;
    s.colour[1] = g;
    s.colour[2] = b;
    s.colour[3] = 1.0f;
    return s;
}

TEST(ReferenceTools, AddASphereDabGivesExactlyTheVoxelsWithinItsRadius) {
    // Centres on voxel corners: no voxel centre lies on the sphere, so float rounding cannot matter.
    struct Case {
        int c[3];
        int r;
    };
    for (const Case& c :
         {Case{{32, 32, 32}, 5}, Case{{20, 31, 40}, 7}, Case{{32, 32, 32}, 11}, Case{{2, 60, 1}, 6}}) {
        ReferenceSvo svo(6);
        const ReferenceStats stats = svo.apply(
            "add", coloured_dab(float(c.c[0]), float(c.c[1]), float(c.c[2]), 2.0f * float(c.r), 1, 0, 0));
        const int c2[3] = {2 * c.c[0], 2 * c.c[1], 2 * c.c[2]};
        const std::set<Key> expected = exact_ball(c2, 2 * c.r, svo.side());
        EXPECT_EQ(svo.size(), expected.size()) << "radius " << c.r;
        EXPECT_EQ(keys(svo), expected) << "radius " << c.r;
        EXPECT_EQ(stats.inside, expected.size());
        EXPECT_EQ(stats.written, expected.size());
        for (const auto& [key, voxel] : svo.voxels()) EXPECT_EQ(voxel.rgba, 0xFF0000FFu);
    }
}

TEST(ReferenceTools, ABallOnAVoxelCentreIncludesTheVoxelsAtExactlyItsRadius) {
    // Radius 8 about a voxel centre: all the arithmetic is exact, so "<= r" is decided exactly.
    ReferenceSvo svo(6);
    svo.apply("add", make_stroke(32.5f, 32.5f, 32.5f, 32.5f, 32.5f, 32.5f, 16.0f));
    const int c2[3] = {65, 65, 65};
    EXPECT_EQ(keys(svo), exact_ball(c2, 16, svo.side()));
    EXPECT_TRUE(svo.get(40, 32, 32).has_value());
    EXPECT_FALSE(svo.get(41, 32, 32).has_value());
}

TEST(ReferenceTools, WeightScalesTheAddTip) {
    ReferenceSvo svo(6);
    pv_stroke s = make_stroke(32, 32, 32, 32, 32, 32, 20.0f);
    s.weight = 0.5f;  // radius 10 * 0.5 = 5
    svo.apply("add", s);
    const int c2[3] = {64, 64, 64};
    EXPECT_EQ(keys(svo), exact_ball(c2, 10, svo.side()));
}

TEST(ReferenceTools, AddABoxDab) {
    ReferenceSvo svo(5);
    pv_stroke s = make_stroke(10, 10, 10, 10, 10, 10, 4.0f);
    s.shape = PV_TIP_BOX;
    svo.apply("add", s);
    EXPECT_EQ(svo.size(), 64u);  // [8, 12)^3
    for (const ReferenceVoxel& v : svo.sorted_voxels()) {
        EXPECT_GE(v.i, 8u);
        EXPECT_LT(v.i, 12u);
        EXPECT_GE(v.k, 8u);
        EXPECT_LT(v.k, 12u);
    }
}

TEST(ReferenceTools, ASegmentFillsACapsule) {
    ReferenceSvo svo(6);
    svo.apply("add", make_stroke(10, 20, 20, 30, 20, 20, 6.0f));  // radius 3 about y = z = 20
    for (uint32_t i = 0; i < 64; ++i)
        for (uint32_t j = 14; j < 27; ++j)
            for (uint32_t k = 14; k < 27; ++k) {
                const double x = i + 0.5, y = j + 0.5 - 20.0, z = k + 0.5 - 20.0;
                const double ax = x < 10 ? 10 - x : x > 30 ? x - 30 : 0.0;
                const double d2 = ax * ax + y * y + z * z;
                if (std::fabs(d2 - 9.0) < 1e-9) continue;  // ties: none occur, but do not test them
                EXPECT_EQ(svo.get(i, j, k).has_value(), d2 < 9.0) << i << ", " << j << ", " << k;
            }
}

// A 6 x 4 x 4 box (half extents 3, 2, 2) from p0 to p1, painted with "add".
pv_stroke box_segment(float x0, float x1) {
    pv_stroke s = make_stroke(x0, 16.5f, 16.5f, x1, 16.5f, 16.5f, 1.0f);
    s.shape = PV_TIP_BOX;
    s.extent[0] = 6.0f;
    s.extent[1] = s.extent[2] = 4.0f;
    return s;
}

TEST(ReferenceTools, ABoxStrokeGivesTheSameVoxelsAsOneSegmentOrAsSplitPiecesEndFacesIncluded) {
    // Issue 14: every value is exact in binary and both end faces lie on voxel centres. By hand:
    // x centres 13.5 .. 23.5 (16.5 - 3 .. 20.5 + 3: 11 of them), y and z 14.5 .. 18.5 (5 each),
    // so 11 x 5 x 5 = 275 voxels, whether painted as one segment, after a dab (as a controller's
    // stroke begins), or as pieces of a split segment (split_segment's pieces, here of 2 and 1
    // voxels).
    std::set<Key> expected;
    for (uint32_t i = 13; i <= 23; ++i)
        for (uint32_t j = 14; j <= 18; ++j)
            for (uint32_t k = 14; k <= 18; ++k) expected.insert({i, j, k});
    ASSERT_EQ(expected.size(), 275u);

    ReferenceSvo one(6);
    one.apply("add", box_segment(16.5f, 20.5f));
    EXPECT_EQ(keys(one), expected);

    ReferenceSvo dab_then_segment(6);
    dab_then_segment.apply("add", box_segment(16.5f, 16.5f));
    EXPECT_EQ(dab_then_segment.size(), 7u * 5u * 5u);  // x 13.5 .. 19.5: a dab's faces are inside
    dab_then_segment.apply("add", box_segment(16.5f, 20.5f));
    EXPECT_EQ(keys(dab_then_segment), expected);

    for (const float step : {2.0f, 1.0f}) {
        ReferenceSvo pieces(6);
        pieces.apply("add", box_segment(16.5f, 16.5f));
        for (float x = 16.5f; x < 20.5f; x += step) pieces.apply("add", box_segment(x, x + step));
        EXPECT_EQ(keys(pieces), expected) << "pieces of " << step;
    }

    // Backwards, the same box.
    ReferenceSvo back(6);
    back.apply("add", box_segment(20.5f, 16.5f));
    EXPECT_EQ(keys(back), expected);
}

TEST(ReferenceTools, RemoveASmallerDabInside) {
    ReferenceSvo svo(6);
    svo.apply("add", make_stroke(32, 32, 32, 32, 32, 32, 20.0f));
    svo.apply("remove", make_stroke(30, 33, 31, 30, 33, 31, 8.0f));
    const int big[3] = {64, 64, 64}, small[3] = {60, 66, 62};
    std::set<Key> expected = exact_ball(big, 20, svo.side());
    for (const Key& k : exact_ball(small, 8, svo.side())) expected.erase(k);
    EXPECT_EQ(keys(svo), expected);
    EXPECT_FALSE(svo.get(30, 33, 31).has_value());
    EXPECT_TRUE(svo.get(32, 32, 40).has_value());
}

TEST(ReferenceTools, PaintRecoloursOnlyFilledVoxelsBlending) {
    ReferenceSvo svo(6);
    svo.apply("add", coloured_dab(20, 20, 20, 12, 1, 0, 0));
    const std::set<Key> before = keys(svo);
    pv_stroke paint = coloured_dab(26, 20, 20, 16, 0, 0, 1);
    paint.weight = 0.5f;  // strength, not size
    svo.apply("paint", paint);
    EXPECT_EQ(keys(svo), before);  // no voxel was added or removed

    const int brush[3] = {52, 40, 40};
    const std::set<Key> painted = exact_ball(brush, 16, svo.side());
    const uint32_t red = 0xFF0000FFu, blue = 0xFFFF0000u;
    const uint32_t blended = pv_blend_rgba8(red, blue, 0.5f);
    EXPECT_EQ(blended, 0xFF800080u);
    int recoloured = 0;
    for (const auto& [key, voxel] : svo.voxels()) {
        const bool in_brush = painted.count({key.i, key.j, key.k}) != 0;
        EXPECT_EQ(voxel.rgba, in_brush ? blended : red) << key.i << ", " << key.j << ", " << key.k;
        recoloured += in_brush;
    }
    EXPECT_GT(recoloured, 100);
    // Painting again blends again, from the blended colour.
    svo.apply("paint", paint);
    EXPECT_EQ(svo.get(24, 20, 20), pv_blend_rgba8(blended, blue, 0.5f));
    EXPECT_EQ(svo.get(16, 20, 20), red);  // outside the brush
}

TEST(ReferenceTools, SmoothFillsAOneVoxelHoleInASolidBlock) {
    ReferenceSvo svo(5);
    for (uint32_t i = 4; i < 12; ++i)
        for (uint32_t j = 4; j < 12; ++j)
            for (uint32_t k = 4; k < 12; ++k) svo.set(i, j, k, 0xFF336699u);
    svo.erase(7, 8, 6);
    EXPECT_EQ(svo.size(), 511u);
    // A brush of diameter 1.5 on the hole's centre holds only that voxel centre.
    const ReferenceStats stats = svo.apply("smooth", make_stroke(7.5f, 8.5f, 6.5f, 7.5f, 8.5f, 6.5f, 1.5f));
    EXPECT_EQ(stats.inside, 1u);
    EXPECT_EQ(svo.size(), 512u);
    EXPECT_EQ(svo.get(7, 8, 6), 0xFF336699u);
}

TEST(ReferenceTools, SmoothRemovesALoneVoxel) {
    ReferenceSvo svo(5);
    svo.set(10, 10, 10, 0xFFFFFFFFu);
    svo.set(20, 20, 20, 0xFFFFFFFFu);  // outside the brush: kept
    svo.apply("smooth", make_stroke(10.5f, 10.5f, 10.5f, 10.5f, 10.5f, 10.5f, 5.0f));
    EXPECT_FALSE(svo.get(10, 10, 10).has_value());
    EXPECT_EQ(svo.size(), 1u);
}

TEST(ReferenceTools, SmoothAveragesColoursWithRoundingAndBlendsByWeight) {
    ReferenceSvo svo(5);
    for (uint32_t i = 19; i <= 21; ++i)
        for (uint32_t j = 19; j <= 21; ++j)
            for (uint32_t k = 19; k <= 21; ++k) svo.set(i, j, k, 0x00000000u);
    svo.set(20, 20, 20, 0x000000FFu);  // R = 255, the other 26 are black
    pv_stroke s = make_stroke(20.5f, 20.5f, 20.5f, 20.5f, 20.5f, 20.5f, 1.5f);
    s.weight = 0.5f;
    svo.apply("smooth", s);
    // The 3x3x3 block is the inner part of the 5x5x5 neighbourhood: S = (4 + 6 + 4)^3 = 2744 of
    // 4096, the red centre weighs 6^3 = 216. Strength a = 0.5 (falloff 0), so the centre stays:
    // (4096 - 2744) 0.5 = 676 <= 2048. Mean R = (216 * 255 + 2744 / 2) / 2744 = 56452 / 2744 = 20;
    // blend(255, 20, 0.5) = floor(255 - 117.5 + 0.5) = 138.
    EXPECT_EQ(svo.get(20, 20, 20), 138u);
    EXPECT_EQ(svo.get(19, 19, 19), 0u);  // outside the brush: untouched
}

TEST(ReferenceTools, SmoothReadsOnlyTheStateBeforeTheStroke) {
    // Smoothing a whole 6^3 cube: along each axis a voxel on a face has 1 + 4 + 6 = 11 of 16 of the
    // weight filled, one in from it 15, deeper 16. Edge voxels have S <= 11 * 11 * 16 = 1936 < 2048
    // and go; face voxels have S >= 11 * 15 * 15 = 2475 and stay, even though their edge
    // neighbours go in the same stroke.
    ReferenceSvo svo(5);
    for (uint32_t i = 10; i < 16; ++i)
        for (uint32_t j = 10; j < 16; ++j)
            for (uint32_t k = 10; k < 16; ++k) svo.set(i, j, k, 0xFF000000u | (i << 16) | (j << 8) | k);
    svo.apply("smooth", make_stroke(13, 13, 13, 13, 13, 13, 20.0f));
    EXPECT_EQ(svo.size(), 216u - 56u);
    for (const auto& [key, voxel] : svo.voxels()) {
        const int on_edge =
            (key.i == 10 || key.i == 15) + (key.j == 10 || key.j == 15) + (key.k == 10 || key.k == 15);
        EXPECT_LT(on_edge, 2) << key.i << ", " << key.j << ", " << key.k;
    }
    // Empty voxels next to a face (S = (4 + 1) * 16 * 16 = 1280) stay empty.
    EXPECT_FALSE(svo.get(9, 12, 12).has_value());
}

TEST(ReferenceTools, SmoothWithWeightZeroChangesNothing) {
    ReferenceSvo svo(5);
    svo.set(5, 5, 5, 0xFFFFFFFFu);
    pv_stroke s = make_stroke(5.5f, 5.5f, 5.5f, 5.5f, 5.5f, 5.5f, 1.5f);
    s.weight = 0.0f;  // strength 0: the tip keeps its size, the occupancy does not move
    svo.apply("smooth", s);
    EXPECT_EQ(svo.get(5, 5, 5), 0xFFFFFFFFu);
}

// A lone voxel (S = 216) goes when (4096 - 216) a > 2048, a > 0.528. A dab of radius 4 whose
// centre is 3 voxels away puts it at r = 3/4, r^2 = 0.5625: a = 1 - falloff * 0.5625.
TEST(ReferenceTools, SmoothFalloffWeakensItTowardTheRim) {
    for (const auto& [falloff, kept] :
         {std::pair{0.0f, false}, std::pair{0.5f, false},   // a = 1, 0.72
          std::pair{1.0f, true}, std::pair{5.0f, true}}) {  // 0.4375; clamped to 1
        ReferenceSvo svo(5);
        svo.set(10, 10, 10, 0xFFFFFFFFu);
        pv_stroke s = make_stroke(13.5f, 10.5f, 10.5f, 13.5f, 10.5f, 10.5f, 8.0f);
        s.params[0] = falloff;
        svo.apply("smooth", s);
        EXPECT_EQ(svo.get(10, 10, 10).has_value(), kept) << "falloff " << falloff;
    }
}

// An axis-aligned box 16 voxels wide at p1 = (16, 16, 16) holds voxels 8..23 on each axis; at
// weight 1 and falloff 0 each takes the voxel 4 behind it in x: the block at x 10..12 moves to
// 14..16, and the voxels it left (inside the tip) take the empty ones at x 6..8.
TEST(ReferenceTools, MoveDisplacesTheMaterialUnderTheTipByTheSegment) {
    ReferenceSvo svo(5);
    for (uint32_t i = 10; i <= 12; ++i)
        for (uint32_t j = 15; j <= 17; ++j)
            for (uint32_t k = 15; k <= 17; ++k) svo.set(i, j, k, 0xFF000000u | (i << 16) | (j << 8) | k);
    svo.set(30, 30, 30, 0xFF00FF00u);  // outside the tip: kept
    pv_stroke s = make_stroke(12, 16, 16, 16, 16, 16, 16.0f);
    s.shape = PV_TIP_BOX;
    svo.apply("move", s);
    EXPECT_EQ(svo.size(), 28u);
    for (uint32_t i = 14; i <= 16; ++i)
        for (uint32_t j = 15; j <= 17; ++j)
            for (uint32_t k = 15; k <= 17; ++k)
                EXPECT_EQ(svo.get(i, j, k), 0xFF000000u | ((i - 4) << 16) | (j << 8) | k)
                    << i << "," << j << "," << k;
    EXPECT_EQ(svo.get(30, 30, 30), 0xFF00FF00u);

    // A dab drags nothing.
    const std::vector<ReferenceVoxel> before = svo.sorted_voxels();
    EXPECT_EQ(svo.apply("move", make_stroke(15, 16, 16, 15, 16, 16, 16.0f)).written, 0u);
    EXPECT_EQ(svo.sorted_voxels(), before);
}

// An ellipsoid of radius 4 at p1 = (16.5, 16.5, 16.5), d = (2, 0, 0), falloff 1: the voxel at the
// centre (a = 1) takes the one 2 behind it; (16, 16, 19), r^2 = 9/16, a = 7/16, reads x = floor(16.5
// - 0.875) = 15; (14, 16, 16), r^2 = 1/4, a = 3/4, reads floor(14.5 - 1.5) = 13 (empty);
// (15, 16, 19), r^2 = 10/16, a = 3/8, reads floor(15.5 - 0.75) = 14 (empty).
TEST(ReferenceTools, MoveFallsOffTowardTheRim) {
    ReferenceSvo svo(5);
    svo.set(14, 16, 16, 0xFF0000FFu);
    svo.set(15, 16, 19, 0xFF00FF00u);
    pv_stroke s = make_stroke(14.5f, 16.5f, 16.5f, 16.5f, 16.5f, 16.5f, 8.0f);
    s.params[0] = 1.0f;
    svo.apply("move", s);
    EXPECT_EQ(svo.sorted_voxels(),
              (std::vector<ReferenceVoxel>{{16, 16, 16, 0xFF0000FFu}, {16, 16, 19, 0xFF00FF00u}}));
    // At weight 1/2 the centre moves half as far.
    ReferenceSvo half(5);
    half.set(15, 16, 16, 0xFF0000FFu);
    s.weight = 0.5f;
    half.apply("move", s);
    EXPECT_EQ(half.get(16, 16, 16), 0xFF0000FFu);
}

TEST(ReferenceTools, AStrokeEntirelyOutsideTheGridChangesNothing) {
    ReferenceSvo svo(5);
    svo.apply("add", make_stroke(5, 5, 5, 5, 5, 5, 4));
    const std::vector<ReferenceVoxel> before = svo.sorted_voxels();
    for (const pv_stroke& s :
         {make_stroke(-50, -50, -50, -40, -45, -50, 10), make_stroke(200, 10, 10, 300, 10, 10, 20),
          make_stroke(10, 10, 40, 10, 10, 40, 10), make_stroke(-3.1f, 5, 5, -3.1f, 5, 5, 6)}) {
        for (const char* tool : {"add", "remove", "paint", "smooth", "move"}) {
            const ReferenceStats stats = svo.apply(tool, s);
            EXPECT_EQ(stats.inside, 0u) << tool;
            EXPECT_EQ(svo.sorted_voxels(), before) << tool;
        }
    }
    const ReferenceStats far = svo.apply("add", make_stroke(200, 10, 10, 300, 10, 10, 20));
    EXPECT_EQ(far.visited, 0u);  // the bounds clipped to the grid are empty
}

TEST(ReferenceTools, UnknownToolsAndBadStrokesThrowAndChangeNothing) {
    ReferenceSvo svo(5);
    svo.apply("add", make_stroke(5, 5, 5, 5, 5, 5, 4));
    const size_t before = svo.size();
    EXPECT_THROW(svo.apply("carve", make_stroke(5, 5, 5, 5, 5, 5, 4)), StrokeError);
    pv_stroke bad = make_stroke(5, 5, 5, 5, 5, 5, 4);
    bad.p1[1] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_THROW(svo.apply("remove", bad), StrokeError);
    EXPECT_EQ(svo.size(), before);
    EXPECT_EQ(tool_weight_mode("add"), WeightMode::kScalesTip);
    EXPECT_EQ(tool_weight_mode("smooth"), WeightMode::kStrength);
    EXPECT_EQ(tool_weight_mode("move"), WeightMode::kStrength);
    EXPECT_FALSE(tool_weight_mode("carve").has_value());
}

TEST(ReferenceTools, DepthAndKeysAreChecked) {
    EXPECT_THROW(ReferenceSvo(0), std::invalid_argument);
    EXPECT_THROW(ReferenceSvo(21), std::invalid_argument);
    ReferenceSvo svo(3);
    EXPECT_EQ(svo.depth(), 3u);
    EXPECT_EQ(svo.side(), 8u);
    EXPECT_THROW(svo.set(8, 0, 0, 1), std::out_of_range);
    EXPECT_THROW((void)svo.get(0, 0, 9), std::out_of_range);
    svo.set(7, 7, 7, 1);
    svo.set(0, 0, 1, 2);
    svo.set(0, 0, 0, 3);
    const std::vector<ReferenceVoxel> sorted = svo.sorted_voxels();
    ASSERT_EQ(sorted.size(), 3u);
    EXPECT_EQ(sorted[0], (ReferenceVoxel{0, 0, 0, 3}));
    EXPECT_EQ(sorted[1], (ReferenceVoxel{0, 0, 1, 2}));
    EXPECT_EQ(sorted[2], (ReferenceVoxel{7, 7, 7, 1}));
    // A whole-grid dab at the maximum depth would be huge; a small one works at depth 20.
    ReferenceSvo deep(20);
    deep.apply("add", make_stroke(1000000.5f, 3.5f, 3.5f, 1000000.5f, 3.5f, 3.5f, 1.0f));
    EXPECT_EQ(deep.size(), 1u);
    EXPECT_TRUE(deep.get(1000000, 3, 3).has_value());
}

}  // namespace
}  // namespace pv::reference
