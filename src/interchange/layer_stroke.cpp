// layer_stroke.cpp — from a world-space PaintSegment to the Tool Executer's pv_stroke in the
// layer's leaf-voxel coordinates, and the mirrored copies.
#include "polyvox/interchange/layer_stroke.h"

#include <algorithm>

#include <glm/gtc/constants.hpp>

namespace pv::interchange {

pv_stroke layer_stroke(const Layer& layer, const PaintSegment& segment) {
    pv_stroke s{};
    const glm::vec3 a = layer_from_world(layer, segment.p0), b = layer_from_world(layer, segment.p1);
    const glm::vec3 extent = segment.brush.extent / layer.voxel_size;
    const glm::quat q = layer_from_world(layer, segment.orientation);
    for (int k = 0; k < 3; ++k) {
        s.p0[k] = a[k];
        s.p1[k] = b[k];
        s.extent[k] = extent[k];
        s.colour[k] = segment.brush.colour[k];
    }
    s.colour[3] = segment.brush.colour[3];
    s.orientation = to_pv_quat(q);
    for (int k = 0; k < 4; ++k) s.params[k] = segment.brush.params[k];
    s.weight = segment.weight;
    s.speed = segment.speed / layer.voxel_size;
    s.phase = segment.phase;
    s.shape = segment.brush.shape;
    return s;
}

std::vector<pv_stroke> layer_strokes(const Layer& layer, const PaintSegment& segment) {
    // The segment, its reflection, then each of those turned about the radial axis: in the
    // layer's frame (world -> layer, move, back).
    std::vector<PaintSegment> copies{segment};
    if (layer.mirror) {
        PaintSegment mirrored = segment;
        const auto reflect_world = [&](glm::vec3 p) {
            return world_from_layer(layer, reflect(*layer.mirror, layer_from_world(layer, p)));
        };
        mirrored.p0 = reflect_world(segment.p0);
        mirrored.p1 = reflect_world(segment.p1);
        mirrored.orientation = glm::normalize(
            layer.orientation * reflect(*layer.mirror, layer_from_world(layer, segment.orientation)));
        copies.push_back(mirrored);
    }
    const int turns = std::clamp(layer.radial.copies, 1, kMaxRadialCopies);
    if (turns > 1 && glm::length(layer.radial.axis) > 0.0f) {
        const size_t base = copies.size();
        const glm::vec3 axis = glm::normalize(layer.radial.axis), centre = layer.radial.point;
        for (int k = 1; k < turns; ++k) {
            const glm::quat turn = glm::angleAxis(glm::two_pi<float>() * float(k) / float(turns), axis);
            const auto turn_world = [&](glm::vec3 p) {
                return world_from_layer(layer, centre + turn * (layer_from_world(layer, p) - centre));
            };
            for (size_t i = 0; i < base; ++i) {
                PaintSegment c = copies[i];
                c.p0 = turn_world(copies[i].p0);
                c.p1 = turn_world(copies[i].p1);
                c.orientation = glm::normalize(layer.orientation *
                                               (turn * layer_from_world(layer, copies[i].orientation)));
                copies.push_back(c);
            }
        }
    }
    std::vector<pv_stroke> strokes;
    strokes.reserve(copies.size());
    for (const PaintSegment& c : copies) strokes.push_back(layer_stroke(layer, c));
    return strokes;
}

}  // namespace pv::interchange
