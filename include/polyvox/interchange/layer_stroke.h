// layer_stroke.h — a world-space PaintSegment as the Tool Executer takes it: a pv_stroke in the
// layer's leaf-voxel coordinates (layer.h), plus the copies its symmetry makes (mirror, radial).
#pragma once

#include <vector>

#include "polyvox/gpu/stroke.h"
#include "polyvox/interchange/commands.h"
#include "polyvox/interchange/layer.h"

namespace pv::interchange {

// The segment in the layer's leaf-voxel coordinates.
pv_stroke layer_stroke(const Layer& layer, const PaintSegment& segment);

// The segment, its reflection when the layer has a mirror plane, and each of those turned about
// the layer's radial axis (radial.copies - 1 more of each): every copy one stroke.
std::vector<pv_stroke> layer_strokes(const Layer& layer, const PaintSegment& segment);

}  // namespace pv::interchange
