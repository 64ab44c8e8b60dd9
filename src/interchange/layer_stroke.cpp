// layer_stroke.cpp — from a world-space PaintSegment to the Tool Executer's pv_stroke in the
// layer's leaf-voxel coordinates, and the mirrored copies.
#include "polyvox/interchange/layer_stroke.h"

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
    std::vector<pv_stroke> strokes{layer_stroke(layer, segment)};
    if (layer.mirror) {
        PaintSegment mirrored = segment;
        // Reflect in the layer's frame: world -> layer, reflect, back.
        const auto reflect_world = [&](glm::vec3 p) {
            return world_from_layer(layer, reflect(*layer.mirror, layer_from_world(layer, p)));
        };
        mirrored.p0 = reflect_world(segment.p0);
        mirrored.p1 = reflect_world(segment.p1);
        mirrored.orientation = glm::normalize(
            layer.orientation * reflect(*layer.mirror, layer_from_world(layer, segment.orientation)));
        strokes.push_back(layer_stroke(layer, mirrored));
    }
    return strokes;
}

}  // namespace pv::interchange
