// layer.h — one SVO placed in the world: the design's geometric element, a grid with its own
// transform, voxel size and depth (design 4.5). Conventions as the renderer's (view.h):
//     p_world = position + orientation * (voxel_size * p_layer)
// where p_layer is in the SVO's leaf voxels (leaf (i, j, k) spans [i, i + 1) ...).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "polyvox/core/layer_id.h"
#include "polyvox/voxel_state/voxel_state.h"

namespace pv::interchange {

// A plane in the layer's own coordinates (so it moves with the layer): every stroke segment is
// also painted reflected across it.
struct MirrorPlane {
    glm::vec3 point{0.0f};
    glm::vec3 normal{1.0f, 0.0f, 0.0f};  // need not be unit length; not zero
};

// Radial symmetry about an axis of the layer, in its leaf-voxel coordinates like MirrorPlane:
// every segment is painted `copies` times, each turned 360°/copies further about the axis (with a
// mirror plane too, each copy is also mirrored). 1: off. A session setting: scene files do not
// hold it (they hold the mirror plane).
inline constexpr int kMaxRadialCopies = 16;
struct RadialSymmetry {
    int copies = 1;
    glm::vec3 point{0.0f};
    glm::vec3 axis{0.0f, 1.0f, 0.0f};  // need not be unit length; not zero
};

struct Layer {
    LayerId id;  // stable for the session; commands name layers by it
    std::string name;
    SvoId svo;
    glm::vec3 position{0.0f};
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
    float voxel_size = 0.005f;  // metres per leaf voxel at the SVO's current depth
    bool visible = true;
    std::optional<MirrorPlane> mirror;
    RadialSymmetry radial;
};

glm::vec3 layer_from_world(const Layer& layer, glm::vec3 world);
glm::vec3 world_from_layer(const Layer& layer, glm::vec3 p);
glm::quat layer_from_world(const Layer& layer, glm::quat world);

// p reflected across the plane, and an orientation whose axes are reflected (for tips that are
// symmetric about their own axes, as ellipsoids and boxes are, this is again a rotation).
glm::vec3 reflect(const MirrorPlane& plane, glm::vec3 p);
glm::quat reflect(const MirrorPlane& plane, glm::quat q);

}  // namespace pv::interchange
