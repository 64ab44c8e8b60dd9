// Symmetry copies (interchange/layer_stroke.h): each copy of a segment against rotations and
// reflections written out by hand in the layer's voxel coordinates.
#include <gtest/gtest.h>

#include <cmath>

#include "polyvox/interchange/layer_stroke.h"

namespace pv::interchange {
namespace {

Layer layer_at(glm::vec3 position, float voxel) {
    Layer l;
    l.position = position;
    l.voxel_size = voxel;
    return l;
}

PaintSegment segment(glm::vec3 p0, glm::vec3 p1) {
    PaintSegment s;
    s.p0 = p0;
    s.p1 = p1;
    s.brush.extent = glm::vec3(0.02f);
    return s;
}

glm::vec3 p0_of(const pv_stroke& s) { return {s.p0[0], s.p0[1], s.p0[2]}; }

TEST(Symmetry, RadialCopiesTurnAboutTheLayersAxisInEqualSteps) {
    // A layer at (1, 0, -2) of 1 cm voxels; its axis: vertical through voxel (128, 0, 128).
    Layer l = layer_at({1.0f, 0.0f, -2.0f}, 0.01f);
    l.radial = RadialSymmetry{4, glm::vec3(128.0f, 0.0f, 128.0f), glm::vec3(0.0f, 3.0f, 0.0f)};
    // p0 at voxel (178, 40, 128): 50 voxels along +x from the axis.
    const glm::vec3 world = l.position + 0.01f * glm::vec3(178.0f, 40.0f, 128.0f);
    const std::vector<pv_stroke> strokes = layer_strokes(l, segment(world, world));
    ASSERT_EQ(strokes.size(), 4u);
    // Turning +x about +y by 90 degrees steps (right-handed): +x, -z, -x, +z.
    const glm::vec3 expected[4] = {{178, 40, 128}, {128, 40, 78}, {78, 40, 128}, {128, 40, 178}};
    for (int k = 0; k < 4; ++k)
        EXPECT_LT(glm::length(p0_of(strokes[size_t(k)]) - expected[k]), 1e-3f)
            << "copy " << k << ": " << strokes[size_t(k)].p0[0] << "," << strokes[size_t(k)].p0[1] << ","
            << strokes[size_t(k)].p0[2];
}

TEST(Symmetry, AMirrorAndRadialMakeTwiceTheCopiesAndOffMakesOne) {
    Layer l = layer_at({0.0f, 0.0f, 0.0f}, 0.01f);
    const glm::vec3 world = 0.01f * glm::vec3(150.0f, 20.0f, 110.0f);
    EXPECT_EQ(layer_strokes(l, segment(world, world)).size(), 1u);
    l.mirror = MirrorPlane{glm::vec3(128.0f), glm::vec3(1.0f, 0.0f, 0.0f)};
    l.radial = RadialSymmetry{3, glm::vec3(128.0f), glm::vec3(0.0f, 1.0f, 0.0f)};
    const std::vector<pv_stroke> strokes = layer_strokes(l, segment(world, world));
    ASSERT_EQ(strokes.size(), 6u);
    EXPECT_LT(glm::length(p0_of(strokes[1]) - glm::vec3(106.0f, 20.0f, 110.0f)), 1e-3f) << "the reflection";
    // The second turn (120 degrees) of the original: x' = cx + dx cos + dz sin, z' = cz - dx sin + dz cos.
    const float c = std::cos(2.0944f), s = std::sin(2.0944f), dx = 22.0f, dz = -18.0f;
    EXPECT_LT(
        glm::length(p0_of(strokes[2]) - glm::vec3(128.0f + dx * c + dz * s, 20.0f, 128.0f - dx * s + dz * c)),
        2e-2f);
    for (const pv_stroke& st : strokes) EXPECT_NEAR(p0_of(st).y, 20.0f, 1e-4f) << "about a vertical axis";
}

}  // namespace
}  // namespace pv::interchange
