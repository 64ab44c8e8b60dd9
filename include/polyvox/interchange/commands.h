// commands.h — what the Interchange asks of the engine (design 4.5.2), as plain data so that a
// session can be logged, replayed and tested without a GPU. Positions are world metres.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "polyvox/gpu/stroke.h"
#include "polyvox/interchange/layer.h"

namespace pv::interchange {

// The artist's brush: which tool, and the tip it paints with.
struct Brush {
    std::string tool = "add";
    glm::vec3 extent{0.02f};  // full width, height, depth of the tip, metres
    uint32_t shape = PV_TIP_ELLIPSOID;
    glm::vec4 colour{1.0f};  // linear 0..1 RGBA
    glm::vec4 params{0.0f};  // tool parameters (docs/tools.md)
};

// One segment of a stroke: the tip swept from p0 to p1 with one orientation.
struct PaintSegment {
    LayerId layer;
    Brush brush;
    glm::vec3 p0{0.0f}, p1{0.0f};
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // tip axes -> world
    float weight = 1.0f;
    float speed = 0.0f;  // metres per second
    uint32_t phase = PV_PHASE_MIDDLE;
};

struct CreateLayer {
    std::string name;
    glm::vec3 position{0.0f};
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
    float voxel_size = 0.005f;
    uint32_t depth = PV_DEFAULT_DEPTH;
};
struct DeleteLayer {
    LayerId layer;
};
struct SelectLayer {
    LayerId layer;
};
struct TransformLayer {
    LayerId layer;
    glm::vec3 position{0.0f};
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
    float voxel_size = 0.005f;
};
struct SetLayerVisible {
    LayerId layer;
    bool visible = true;
};
struct SetMirror {
    LayerId layer;
    std::optional<MirrorPlane> plane;
};
struct SetRadial {
    LayerId layer;
    RadialSymmetry radial;  // copies 1 (off) .. kMaxRadialCopies
};
struct SetBrush {
    Brush brush;
};
struct Undo {};
struct Redo {};

// Only what the Engine runs. Saving, opening and exporting are the session's (session.h): they
// read or write files around the Engine, and the Engine knows no files.
using Command = std::variant<PaintSegment, CreateLayer, DeleteLayer, SelectLayer, TransformLayer,
                             SetLayerVisible, SetMirror, SetRadial, SetBrush, Undo, Redo>;

// "paint segment (layer 1, add) ...": for logs and test failures.
std::string describe(const Command& command);

}  // namespace pv::interchange
