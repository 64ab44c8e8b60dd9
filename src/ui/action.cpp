#include "polyvox/ui/action.h"

#include <cstdio>
#include <type_traits>

namespace pv::ui {

namespace {
std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}
}  // namespace

std::string describe(const Action& action) {
    return std::visit(
        [](const auto& a) -> std::string {
            using T = std::decay_t<decltype(a)>;
            if constexpr (std::is_same_v<T, action::SetTool>)
                return "set_tool " + a.name;
            else if constexpr (std::is_same_v<T, action::SetBrush>)
                return "set_brush extent " + num(a.brush.extent.x) + "," + num(a.brush.extent.y) + "," +
                       num(a.brush.extent.z) + (a.brush.extent_locked ? " locked" : " separate") + " shape " +
                       num(int(a.brush.shape)) + " response " + num(int(a.brush.response)) + " weight " +
                       num(a.brush.weight) + " colour " + num(a.brush.colour.r) + "," +
                       num(a.brush.colour.g) + "," + num(a.brush.colour.b);
            else if constexpr (std::is_same_v<T, action::NewLayer>)
                return "new_layer voxel_size " + num(a.voxel_size) + " depth " + num(a.depth);
            else if constexpr (std::is_same_v<T, action::SelectLayer>)
                return "select_layer " + num(a.layer.value);
            else if constexpr (std::is_same_v<T, action::DeleteLayer>)
                return "delete_layer " + num(a.layer.value);
            else if constexpr (std::is_same_v<T, action::SetLayerVisible>)
                return "set_layer_visible " + num(a.layer.value) + (a.visible ? " true" : " false");
            else if constexpr (std::is_same_v<T, action::SetLayerVoxelSize>)
                return "set_layer_voxel_size " + num(a.layer.value) + " " + num(a.voxel_size);
            else if constexpr (std::is_same_v<T, action::SetLayerDepth>)
                return "set_layer_depth " + num(a.layer.value) + " " + num(a.depth);
            else if constexpr (std::is_same_v<T, action::SetRotationLock>)
                return std::string("set_rotation_lock ") + (a.on ? "true" : "false");
            else if constexpr (std::is_same_v<T, action::MovePanel>)
                return "move_panel";
            else if constexpr (std::is_same_v<T, action::SetDominantHand>)
                return std::string("set_dominant_hand ") + input::to_string(a.hand);
            else if constexpr (std::is_same_v<T, action::SetPanelDistance>)
                return "set_panel_distance " + num(a.metres);
            else if constexpr (std::is_same_v<T, action::SetPanelScale>)
                return "set_panel_scale " + num(a.scale);
            else if constexpr (std::is_same_v<T, action::Undo>)
                return "undo";
            else if constexpr (std::is_same_v<T, action::Redo>)
                return "redo";
            else if constexpr (std::is_same_v<T, action::Save>)
                return "save";
            else if constexpr (std::is_same_v<T, action::Open>)
                return "open";
            else if constexpr (std::is_same_v<T, action::Answer>)
                return "answer " + num(a.question) + " " + std::to_string(a.choice);
            else if constexpr (std::is_same_v<T, action::SaveAs>)
                return "save_as " + a.name;
            else if constexpr (std::is_same_v<T, action::OpenFile>)
                return "open_file " + a.name;
            else if constexpr (std::is_same_v<T, action::NewPainting>)
                return "new_painting";
            else if constexpr (std::is_same_v<T, action::SetSymmetry>)
                return "set_symmetry mirror " + num(a.mirror_axis) + " radial " + num(a.radial_copies);
            else if constexpr (std::is_same_v<T, action::ArmDropper>)
                return "arm_dropper";
            else if constexpr (std::is_same_v<T, action::PlaceMirror>)
                return "place_mirror";
            else if constexpr (std::is_same_v<T, action::SetGrabTarget>)
                return std::string("set_grab_target ") + (a.layer ? "layer" : "world");
            else if constexpr (std::is_same_v<T, action::SetFreeTurn>)
                return std::string("set_free_turn ") + (a.on ? "true" : "false");
            else if constexpr (std::is_same_v<T, action::ResetView>)
                return "reset_view";
            else if constexpr (std::is_same_v<T, action::SetToolParam>)
                return "set_tool_param " + num(a.index) + " " + num(a.value);
            else if constexpr (std::is_same_v<T, action::ImportMesh>)
                return "import_mesh " + a.path;
            else if constexpr (std::is_same_v<T, action::RenameLayer>)
                return "rename_layer " + num(a.layer.value) + " " + a.name;
            else
                return "export";
        },
        action);
}

}  // namespace pv::ui
