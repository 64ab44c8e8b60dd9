#include "polyvox/interchange/commands.h"
#include "polyvox/core/overloaded.h"

#include <cstdio>

namespace pv::interchange {
namespace {

std::string vec(glm::vec3 v) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", v.x, v.y, v.z);
    return text;
}

}  // namespace

std::string describe(const Command& command) {
    return std::visit(
        Overloaded{
            [](const PaintSegment& c) {
                static const char* phases[] = {"begin", "middle", "end"};
                return "paint segment (layer " + to_string(c.layer) + ", " + c.brush.tool + ", " +
                       phases[c.phase <= PV_PHASE_END ? c.phase : 1] + ") " + vec(c.p0) + " -> " + vec(c.p1);
            },
            [](const CreateLayer& c) { return "new layer \"" + c.name + "\" at " + vec(c.position); },
            [](const DeleteLayer& c) { return "delete layer " + to_string(c.layer); },
            [](const SelectLayer& c) { return "select layer " + to_string(c.layer); },
            [](const TransformLayer& c) {
                return "move layer " + to_string(c.layer) + " to " + vec(c.position);
            },
            [](const SetLayerVisible& c) {
                return std::string(c.visible ? "show" : "hide") + " layer " + to_string(c.layer);
            },
            [](const SetMirror& c) {
                return "mirror on layer " + to_string(c.layer) + (c.plane ? " on" : " off");
            },
            [](const SetRadial& c) {
                return "radial symmetry on layer " + to_string(c.layer) + ": " +
                       std::to_string(c.radial.copies) + " copies";
            },
            [](const SetBrush& c) { return "brush " + c.brush.tool + " " + vec(c.brush.extent); },
            [](const Undo&) { return std::string("undo"); },
            [](const Redo&) { return std::string("redo"); },
        },
        command);
}

}  // namespace pv::interchange
