// view.h — what the renderer draws and from where: SVO instances, brush previews, eye views.
//
// Frames: T_world_svo maps an SVO's own voxel coordinates (leaf voxel (i, j, k) spans
// [i, i+1) x [j, j+1) x [k, k+1), the SVO spans [0, 2^depth)^3) into world metres:
//     p_world = position + orientation * (voxel_size * p_svo)
// so `position` is where the SVO's corner (0, 0, 0) sits. World is right-handed, y up.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "polyvox/gl/eye_view.h"
#include "polyvox/gpu/stroke.h"
#include "polyvox/voxel_state/voxel_state.h"

namespace pv::render {

// One SVO placed in the world. Its depth and root come from the VoxelState.
struct SvoInstance {
    SvoId svo;
    glm::vec3 position{0.0f};
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // (w, x, y, z): identity
    float voxel_size = 0.01f;                       // metres per leaf voxel
};

glm::mat4 world_from_svo(const SvoInstance& svo);

// The tip of a controller's brush: what a stroke at this pose would touch.
struct BrushPreview {
    glm::vec3 position{0.0f};                       // world, the tip's centre
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // tip axes -> world
    glm::vec3 extent{0.05f};                        // full width, height, depth in metres
    uint32_t shape = PV_TIP_ELLIPSOID;              // PV_TIP_ELLIPSOID or PV_TIP_BOX
    glm::vec4 colour{1.0f};                         // the brush colour (alpha is ignored)
};

// A symmetry of a layer, drawn see-through while it is on so the artist sees where the copies
// go: a mirror plane (a square as wide as the SVO, centred at `point`, across `direction`) or a
// radial axis (a line through `point` along `direction`). In the SVO's voxel coordinates.
struct SymmetryGuide {
    int svo = 0;  // index into FrameDesc::svos
    bool axis = false;
    glm::vec3 point{0.0f};
    glm::vec3 direction{1.0f, 0.0f, 0.0f};  // need not be unit length; not zero
};

// One eye (gl/eye_view.h): the renderer draws what a View sees.
using View = gl::EyeView;

// A view looking from `eye` at `target` with vertical field of view `fovy` (radians).
View look_at(glm::vec3 eye, glm::vec3 target, float fovy, int width, int height, float near = 0.05f,
             float far = 1000.0f);

// Distance of the near plane, read back from a GL perspective projection.
float near_distance(const glm::mat4& projection);

// The angle one pixel subtends (vertically), which is the cone's spread per unit distance.
float pixel_angle(const View& view);

struct FrameDesc {
    std::vector<SvoInstance> svos;
    int selected = -1;                  // index into svos whose box outline is drawn; -1 none
    std::vector<BrushPreview> brushes;  // one per controller
    std::vector<SymmetryGuide> guides;  // the selected layer's mirror plane and radial axis
    bool grid = true;                   // the floor grid at y = 0
    glm::vec4 background{0.08f, 0.09f, 0.11f, 1.0f};
    int output = 0;                // PV_OUTPUT_SHADED or PV_OUTPUT_VISITS
    bool full_resolution = false;  // trace at scale 1 whatever the frame's adaptive scale (a thumbnail)
};

// Near and far plane distances for an eye (metres).
struct ClipPlanes {
    float near = 0.05f;
    float far = 100.0f;
};
// Planes that hold the whole scene seen from `eye`: far just beyond the farthest corner of any
// SVO's box, at least kMinFarPlane (the floor grid, the hands and the menu live within it); near
// at least `min_near`, pushed out only as far as a 24-bit depth buffer needs (far / 1e5), so a
// painting a kilometre across renders whole and a brush at the hand is never cut.
inline constexpr float kMinFarPlane = 100.0f;
ClipPlanes clip_planes_for(const FrameDesc& frame, const VoxelState& state, glm::vec3 eye,
                           float min_near = 0.05f);
// A GL perspective projection (symmetric or an OpenXR frustum) with its near and far planes
// replaced: only the two terms that depend on them change, so the field of view is kept.
glm::mat4 with_clip_planes(glm::mat4 projection, ClipPlanes planes);

}  // namespace pv::render
