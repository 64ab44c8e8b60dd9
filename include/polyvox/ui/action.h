// action.h — what the menu asks for (design document 4.4): plain values the Interchange turns into
// engine commands. The menu never changes the engine itself; it emits one Action per thing the
// artist did and shows whatever the next MenuContext says is true.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include <glm/glm.hpp>

#include "polyvox/core/layer_id.h"
#include "polyvox/input/input_frame.h"

namespace pv::ui {

// A layer (one SVO) as the UI names it; the Interchange maps it to its SvoId.

enum class TipShape : uint8_t { kEllipsoid = 0, kBox = 1 };  // PV_TIP_ELLIPSOID, PV_TIP_BOX

// How the trigger's travel (0..1) becomes the stroke's weight (the Interchange's stroke_weight()).
enum class WeightResponse : uint8_t {
    kConstant,  // weight, whatever the trigger (the trigger is only on/off)
    kLinear,    // weight * trigger
    kSoft,      // weight * trigger^2: fine control at light pressure
};

struct Brush {
    glm::vec3 extent{0.05f};    // full width, height, depth of the tip, metres
    bool extent_locked = true;  // changing one of the three scales all three
    TipShape shape = TipShape::kEllipsoid;
    WeightResponse response = WeightResponse::kLinear;
    float weight = 1.0f;                          // 0..1, the stroke weight at full trigger
    glm::vec4 colour{0.90f, 0.55f, 0.20f, 1.0f};  // linear RGBA 0..1
};

namespace action {
struct SetTool {
    std::string name;
};  // a tool of kernels/tools by name
struct SetBrush {
    Brush brush;
};  // the whole brush after one change
struct NewLayer {
    float voxel_size;
    int depth;
    std::optional<glm::vec3> centre;  // world; none: 0.7 m in front of the head
};
struct SelectLayer {
    LayerId layer;
};
struct DeleteLayer {
    LayerId layer;
};
struct SetLayerVisible {
    LayerId layer;
    bool visible;
};
struct SetLayerVoxelSize {
    LayerId layer;
    float voxel_size;
};  // metres per leaf voxel
struct SetLayerDepth {
    LayerId layer;
    int depth;
};  // only when MenuContext::backends.layer_depth
struct SetRotationLock {
    bool on;
};                    // ui::apply() handles it
struct MovePanel {};  // start the move mode: Placement::begin_move()
struct SetDominantHand {
    input::Hand hand;
};  // ui::apply() handles it
struct SetPanelDistance {
    float metres;
};  // ui::apply() handles it
struct SetPanelScale {
    float scale;
};  // ui::apply() handles it
struct Undo {};
struct Redo {};
struct Save {};
struct Open {};
struct Export {};
// The desktop's File menu and sketchbook (docs/desktop.md): a painting has a name; Save writes
// <documents>/<name>.pvox and a thumbnail <name>.png beside it.
struct SaveAs {
    std::string name;  // a file name without folder or extension
};
struct OpenFile {
    std::string name;  // a painting of the documents folder, by name
};
struct NewPainting {};
// The headset's dropper: the painting hand's next trigger press takes the colour of the painted
// voxel at the tip (and paints nothing).
struct ArmDropper {};
// The selected layer's symmetry: a mirror plane through its centre across axis `mirror_axis`
// (-1: none) and `radial_copies` (1: none) about the vertical axis through its centre.
struct SetSymmetry {
    int mirror_axis = -1;
    int radial_copies = 1;
};
// The painting hand's next trigger press places the selected layer's mirror plane: through the
// tip, facing along the controller's x axis (its left-right), so the plane is what the
// controller's face points along.
struct PlaceMirror {};
// What the grips move (interchange/controls.h GrabTarget): the world, or the selected layer.
struct SetGrabTarget {
    bool layer = false;
};
// Whether a two-hand world grab turns about every axis (true) or about the vertical only.
struct SetFreeTurn {
    bool on = false;
};
// The current tool's parameter `index` (its @param line's place) set to `value` (within range).
struct SetToolParam {
    uint32_t index = 0;
    float value = 0.0f;
};
// The world back where it was at the start: scale 1, not moved or turned.
struct ResetView {};
// A mesh file (mesh_import_extensions()) voxelised into a new layer of the selected layer's
// depth, at its real size, its box centred at `centre` (world; none: 0.7 m in front of the head,
// as a new layer is).
struct ImportMesh {
    std::string path;
    std::optional<glm::vec3> centre;
};
struct RenameLayer {
    LayerId layer;
    std::string name;
};
// The artist answered a question the menu asked (Menu::ask): `choice` indexes its answers; -1
// when they dismissed it with Back.
struct Answer {
    uint32_t question = 0;
    int choice = -1;
};
}  // namespace action

using Action =
    std::variant<action::SetTool, action::SetBrush, action::NewLayer, action::SelectLayer,
                 action::DeleteLayer, action::SetLayerVisible, action::SetLayerVoxelSize,
                 action::SetLayerDepth, action::SetRotationLock, action::MovePanel, action::SetDominantHand,
                 action::SetPanelDistance, action::SetPanelScale, action::Undo, action::Redo, action::Save,
                 action::Open, action::Export, action::Answer, action::SaveAs, action::OpenFile,
                 action::NewPainting, action::RenameLayer, action::ImportMesh, action::ArmDropper,
                 action::SetSymmetry, action::PlaceMirror, action::SetGrabTarget, action::SetFreeTurn,
                 action::ResetView, action::SetToolParam>;

// "set_tool add", "set_layer_visible 3 false", ...: for logs and test messages.
std::string describe(const Action& action);

}  // namespace pv::ui
