// menu.cpp — the menu model: pages built from the MenuContext, focus, navigation, Actions, toasts.
//
// Sections: helpers · pages (build_page) · navigation · values · toasts and colours · PadNavigator.
#include "polyvox/ui/menu.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pv::ui {

namespace {

constexpr float kMinExtent = 0.005f, kMaxExtent = 0.5f;
constexpr float kMinVoxel = 0.0005f, kMaxVoxel = 0.05f;
constexpr int kMinDepth = 4, kMaxDepth = 16;  // within PV_MIN_DEPTH..PV_MAX_DEPTH, and sensible

std::string fmt(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

std::string mib(uint64_t bytes) { return fmt("%.1f MiB", double(bytes) / (1024.0 * 1024.0)); }

Element back() {
    Element e;
    e.kind = ElementKind::kBack;
    e.control = Control::kBack;
    e.label = "< Back";
    return e;
}

Element page_node(Page target, const char* label) {
    Element e;
    e.kind = ElementKind::kPage;
    e.control = Control::kOpenPage;
    e.target = target;
    e.label = std::string(label) + " >";
    return e;
}

Element button(Control control, std::string label) {
    Element e;
    e.kind = ElementKind::kButton;
    e.control = control;
    e.label = std::move(label);
    return e;
}

Element toggle(Control control, const char* label, bool on) {
    Element e;
    e.kind = ElementKind::kToggle;
    e.control = control;
    e.on = on;
    e.label = std::string(label) + (on ? ": on" : ": off");
    return e;
}

Element choice(Control control, const char* label, std::vector<std::string> options, int index) {
    Element e;
    e.kind = ElementKind::kChoice;
    e.control = control;
    e.options = std::move(options);
    e.choice = index;
    e.label = std::string(label) + ": " + e.options[size_t(index)];
    return e;
}

Element slider(Control control, const char* label, float value, float min, float max, float step,
               bool log_steps, const char* format) {
    Element e;
    e.kind = ElementKind::kSlider;
    e.control = control;
    e.label = label;
    e.value = value;
    e.min = min;
    e.max = max;
    e.step = step;
    e.log_steps = log_steps;
    e.format = format;
    return e;
}

Element int_slider(Control control, const char* label, int value, int min, int max) {
    Element e = slider(control, label, float(value), float(min), float(max), 1.0f, false, "%.0f");
    e.integer = true;
    return e;
}

Element text(Control control, std::string line) {
    Element e;
    e.kind = ElementKind::kText;
    e.control = control;
    e.label = std::move(line);
    return e;
}

Element disabled(Element e, std::string note) {
    e.enabled = false;
    e.note = std::move(note);
    return e;
}

const char* page_key(Page page) {
    switch (page) {
        case Page::kInactive:
            return "inactive";
        case Page::kTop:
            return "top";
        case Page::kTools:
            return "tools";
        case Page::kBrush:
            return "brush";
        case Page::kColour:
            return "colour";
        case Page::kLayers:
            return "layers";
        case Page::kLayer:
            return "layer";
        case Page::kEdit:
            return "edit";
        case Page::kFile:
            return "file";
        case Page::kMemory:
            return "memory";
        case Page::kSettings:
            return "settings";
        case Page::kView:
            return "view";
        case Page::kImport:
            return "import";
        case Page::kQuestion:
            return "question";
    }
    return "?";
}

}  // namespace

const char* to_string(Page page) { return page_key(page); }

const char* to_string(NavEvent event) {
    switch (event) {
        case NavEvent::kUp:
            return "up";
        case NavEvent::kDown:
            return "down";
        case NavEvent::kLeft:
            return "left";
        case NavEvent::kRight:
            return "right";
        case NavEvent::kPress:
            return "press";
    }
    return "?";
}

// ---- pages ------------------------------------------------------------------------------------

Menu::Menu() { rebuild(); }

const LayerInfo* Menu::layer(uint32_t id) const {
    for (const LayerInfo& l : context_.layers)
        if (l.id.value == id) return &l;
    return nullptr;
}

void Menu::build_page(Page page, uint32_t arg) {
    std::vector<Element>& out = elements_;
    const MenuContext& c = context_;
    const Brush& b = c.brush;
    auto add = [&](Element e, std::string key) {
        e.key = std::string(page_key(page)) + "/" + key;
        out.push_back(std::move(e));
    };
    auto common = [&] {
        add(toggle(Control::kRotationLock, "Rotation lock", c.settings.rotation_lock), "rotation_lock");
        add(button(Control::kMovePanel, "Move panel"), "move_panel");
    };
    if (page != Page::kInactive) add(back(), "back");
    switch (page) {
        case Page::kInactive:
            add(button(Control::kOpenMenu, "Open menu"), "open_menu");
            common();
            break;
        case Page::kTop:
            common();
            add(page_node(Page::kTools, "Tools"), "tools");
            add(page_node(Page::kBrush, "Brush"), "brush");
            add(page_node(Page::kLayers, "Layers"), "layers");
            add(page_node(Page::kView, "View"), "view");
            add(page_node(Page::kEdit, "Edit"), "edit");
            add(page_node(Page::kFile, "File"), "file");
            add(page_node(Page::kMemory, "Memory"), "memory");
            add(page_node(Page::kSettings, "Settings"), "settings");
            break;
        case Page::kTools:
            if (c.tools.empty()) add(text(Control::kNone, "No tools found in kernels/tools"), "none");
            for (size_t i = 0; i < c.tools.size(); ++i) {
                Element e = button(Control::kTool, c.tools[i] + (c.tools[i] == c.tool ? "  (current)" : ""));
                e.arg = uint32_t(i);
                add(std::move(e), c.tools[i]);
            }
            break;
        case Page::kBrush: {
            const bool lock = b.extent_locked;
            add(toggle(Control::kBrushLock, "Width/height/depth locked", lock), "lock");
            add(slider(Control::kBrushWidth, lock ? "Size (m)" : "Width (m)", b.extent.x, kMinExtent,
                       kMaxExtent, 1.2f, true, "%.3f"),
                "width");
            add(slider(Control::kBrushHeight, "Height (m)", b.extent.y, kMinExtent, kMaxExtent, 1.2f, true,
                       "%.3f"),
                "height");
            add(slider(Control::kBrushDepth, "Depth (m)", b.extent.z, kMinExtent, kMaxExtent, 1.2f, true,
                       "%.3f"),
                "depth");
            if (const LayerInfo* l = context_.selected ? layer(context_.selected->value) : nullptr) {
                // What the size means in the painting: a small tip on a fine layer paints detail.
                char line[96];
                // The brush is sized at the hand; the world may be shown scaled (View page).
                std::snprintf(line, sizeof line, "= %.0f voxels across in %s",
                              double(b.extent.x / (l->voxel_size * c.view.scale)), l->name.c_str());
                add(text(Control::kNone, line), "voxels");
            }
            add(choice(Control::kBrushShape, "Tip", {"ellipsoid", "box"}, int(b.shape)), "shape");
            add(choice(Control::kBrushResponse, "Trigger response", {"constant", "linear", "soft"},
                       int(b.response)),
                "response");
            add(slider(Control::kBrushWeight, "Weight", b.weight, 0.0f, 1.0f, 0.05f, false, "%.2f"),
                "weight");
            // The current tool's own parameters, from its file's header.
            for (size_t i = 0; i < c.tool_params.size(); ++i) {
                const ToolParamInfo& p = c.tool_params[i];
                Element e = slider(Control::kToolParam, p.name.c_str(), p.value, p.min, p.max,
                                   (p.max - p.min) / 20.0f, false, "%.2f");
                e.arg = uint32_t(i);
                e.note = p.description;
                add(std::move(e), "param_" + p.name);
            }
            if (const LayerInfo* l = context_.selected ? layer(context_.selected->value) : nullptr) {
                add(choice(Control::kMirror, "Mirror",
                           {"off", "across x", "across y", "across z", "placed (trigger places it)"},
                           l->mirror_axis < 0 || l->mirror_axis > 3 ? 0 : l->mirror_axis + 1),
                    "mirror");
                add(int_slider(Control::kRadial, "Radial copies", l->radial_copies, 1, 16), "radial");
            }
            Element colour = page_node(Page::kColour, "Colour");
            colour.colour = b.colour;
            add(std::move(colour), "colour");
            break;
        }
        case Page::kColour:
            add(slider(Control::kHue, "Hue", hsv_.x * 360.0f, 0.0f, 360.0f, 10.0f, false, "%.0f"), "hue");
            add(slider(Control::kSaturation, "Saturation", hsv_.y, 0.0f, 1.0f, 0.05f, false, "%.2f"),
                "saturation");
            add(slider(Control::kValue, "Value", hsv_.z, 0.0f, 1.0f, 0.05f, false, "%.2f"), "value");
            add(button(Control::kPickColour, "Pick from the painting (then the trigger)"), "pick");
            if (recent_.empty()) add(text(Control::kNone, "No recent colours yet"), "recent");
            for (size_t i = 0; i < recent_.size(); ++i) {
                Element e;
                e.kind = ElementKind::kSwatch;
                e.control = Control::kRecentColour;
                e.arg = uint32_t(i);
                e.colour = recent_[i];
                e.label = "Recent " + std::to_string(i + 1);
                add(std::move(e), "recent" + std::to_string(i));
            }
            break;
        case Page::kLayers:
            add(button(Control::kNewLayer, "New layer"), "new");
            add(slider(Control::kNewLayerVoxelSize, "New: voxel size (m)", new_voxel_size_, kMinVoxel,
                       kMaxVoxel, 1.25f, true, "%.4f"),
                "new_voxel_size");
            add(int_slider(Control::kNewLayerDepth, "New: depth", new_depth_, kMinDepth, kMaxDepth),
                "new_depth");
            for (const LayerInfo& l : c.layers) {
                const bool selected = c.selected && *c.selected == l.id;
                Element e = page_node(
                    Page::kLayer, ((selected ? "* " : "") + l.name + (l.visible ? "" : " (hidden)")).c_str());
                e.control = Control::kLayer;
                e.arg = l.id.value;
                add(std::move(e), "layer" + std::to_string(l.id.value));
            }
            break;
        case Page::kLayer: {
            const LayerInfo* l = layer(arg);
            if (!l) break;
            const bool selected = c.selected && *c.selected == l->id;
            Element select = button(Control::kLayerSelect, selected ? "Selected" : "Select");
            add(std::move(select), "select");
            add(toggle(Control::kLayerVisible, "Visible", l->visible), "visible");
            add(slider(Control::kLayerVoxelSize, "Voxel size (m)", l->voxel_size, kMinVoxel, kMaxVoxel, 1.25f,
                       true, "%.4f"),
                "voxel_size");
            Element depth = int_slider(Control::kLayerDepth, "Depth", l->depth, kMinDepth, kMaxDepth);
            add(c.backends.layer_depth ? depth
                                       : disabled(depth, "changing a layer's depth is not supported yet"),
                "depth");
            add(button(Control::kLayerDelete, "Delete layer"), "delete");
            for (Element& e : out) e.arg = arg;
            break;
        }
        case Page::kEdit: {
            Element undo = button(Control::kUndo, "Undo"), redo = button(Control::kRedo, "Redo");
            add(std::move(undo), "undo");
            add(std::move(redo), "redo");
            break;
        }
        case Page::kFile: {
            Element save = button(Control::kSave, "Save"), open = button(Control::kOpen, "Open"),
                    exp = button(Control::kExport, "Export");
            add(std::move(save), "save");
            add(std::move(open), "open");
            add(std::move(exp), "export");
            add(page_node(Page::kImport, "Import a mesh"), "import");
            break;
        }
        case Page::kImport: {
            if (c.mesh_files.empty())
                add(text(Control::kNone, "No mesh files in " + c.documents +
                                             ": put .obj, .glb, .gltf, "
                                             ".ply or .stl files there"),
                    "none");
            for (size_t i = 0; i < c.mesh_files.size(); ++i) {
                const std::string& path = c.mesh_files[i];
                Element e = button(Control::kImportMesh, path.substr(path.find_last_of('/') + 1));
                e.arg = uint32_t(i);
                e.note = "a new layer in front of you, at its real size";
                add(std::move(e), "mesh_" + std::to_string(i));
            }
            break;
        }
        case Page::kMemory: {
            const MemoryStatus& m = c.memory;
            Element bar;
            bar.kind = ElementKind::kBar;
            bar.control = Control::kMemoryBar;
            bar.fraction = m.capacity_bytes ? float(double(m.used_bytes) / double(m.capacity_bytes)) : 0.0f;
            bar.label = "used " + mib(m.used_bytes) + " of " + mib(m.capacity_bytes) +
                        fmt(" (%.1f %%)", double(bar.fraction) * 100.0);
            add(std::move(bar), "bar");
            add(text(Control::kMemoryLine, "heap sets: " + std::to_string(m.heap_sets) +
                                               ", free nodes per set " + std::to_string(m.min_set_length) +
                                               ".." + std::to_string(m.max_set_length)),
                "sets");
            if (m.level == MemoryLevel::kLow)
                add(text(Control::kMemoryLine, "Warning: memory low; the buffer grows between strokes"),
                    "low");
            if (m.level == MemoryLevel::kCritical)
                add(text(Control::kMemoryLine, "Warning: memory critical; large strokes may be refused"),
                    "critical");
            if (c.history_max_bytes)
                add(text(Control::kMemoryLine, "undo history: " + std::to_string(c.history_entries) +
                                                   " steps, " + mib(c.history_bytes) + " of " +
                                                   mib(c.history_max_bytes)),
                    "history");
            if (m.needs_balancing)
                add(text(Control::kMemoryLine, "Note: heap sets unbalanced; balancing is due"), "balance");
            if (m.level == MemoryLevel::kOk && !m.needs_balancing)
                add(text(Control::kMemoryLine, "No warnings"), "ok");
            break;
        }
        case Page::kView: {
            char line[64];
            std::snprintf(line, sizeof line, "The world at %.2fx its size", double(c.view.scale));
            add(text(Control::kNone, line), "scale");
            add(choice(Control::kGrabTarget, "Grips move", {"the world", "the selected layer"},
                       c.view.grab_layer ? 1 : 0),
                "grab");
            add(toggle(Control::kFreeTurn, "Two grips turn freely", c.view.free_turn), "free_turn");
            add(button(Control::kResetView, "Reset view"), "reset");
            break;
        }
        case Page::kSettings:
            add(toggle(Control::kRotationLock, "Rotation lock", c.settings.rotation_lock), "rotation_lock");
            add(choice(Control::kDominantHand, "Dominant hand", {"left", "right"},
                       int(c.settings.dominant_hand)),
                "dominant_hand");
            add(slider(Control::kPanelDistance, "Panel distance (m)", c.settings.distance, kMinPanelDistance,
                       kMaxPanelDistance, 0.05f, false, "%.2f"),
                "distance");
            add(slider(Control::kPanelScale, "Panel scale", c.settings.scale, kMinPanelScale, kMaxPanelScale,
                       0.1f, false, "%.1f"),
                "scale");
            break;
        case Page::kQuestion:
            if (!question_) break;
            add(text(Control::kNone, question_->text), "text");
            for (size_t i = 0; i < question_->answers.size(); ++i) {
                Element e = button(Control::kAnswer, question_->answers[i]);
                e.arg = uint32_t(i);
                add(std::move(e), "answer" + std::to_string(i));
            }
            break;
    }
}

void Menu::rebuild() {
    elements_.clear();
    if (stack_.empty()) {
        build_page(Page::kInactive, 0);
        inactive_focus_ = std::clamp(inactive_focus_, 0, int(elements_.size()) - 1);
        return;
    }
    build_page(stack_.back().page, stack_.back().arg);
    stack_.back().focus = std::clamp(stack_.back().focus, 0, int(elements_.size()) - 1);
}

void Menu::set_context(const MenuContext& context) {
    context_ = context;
    if (!new_layer_set_ && context_.selected)
        if (const LayerInfo* l = layer(context_.selected->value)) {
            new_voxel_size_ = l->voxel_size;
            new_depth_ = l->depth;
        }
    sync_hsv();
    // A Layer page whose layer is gone goes back to the Layers page.
    while (!stack_.empty() && stack_.back().page == Page::kLayer && !layer(stack_.back().arg))
        stack_.pop_back();
    rebuild();
}

void Menu::sync_hsv() {
    const glm::vec3 rgb(context_.brush.colour);
    const glm::vec3 mine = hsv_to_rgb(hsv_);
    // Keep our own HSV while it still gives the brush's colour: hue is lost at zero saturation.
    if (glm::any(glm::greaterThan(glm::abs(mine - rgb), glm::vec3(1e-3f)))) hsv_ = rgb_to_hsv(rgb);
}

Page Menu::page() const { return stack_.empty() ? Page::kInactive : stack_.back().page; }

std::optional<LayerId> Menu::page_layer() const {
    if (stack_.empty() || stack_.back().page != Page::kLayer) return std::nullopt;
    return LayerId{stack_.back().arg};
}

std::vector<Page> Menu::path() const {
    std::vector<Page> p;
    for (const Frame& f : stack_) p.push_back(f.page);
    return p;
}

int Menu::focus() const { return stack_.empty() ? inactive_focus_ : stack_.back().focus; }

void Menu::set_focus(int index) {
    index = std::clamp(index, 0, int(elements_.size()) - 1);
    (stack_.empty() ? inactive_focus_ : stack_.back().focus) = index;
}

std::string Menu::title() const {
    switch (page()) {
        case Page::kInactive:
            return "PolyVox";
        case Page::kTop:
            return "Menu";
        case Page::kTools:
            return "Tools";
        case Page::kBrush:
            return "Brush";
        case Page::kColour:
            return "Brush colour";
        case Page::kLayers:
            return "Layers";
        case Page::kLayer: {
            const LayerInfo* l = layer(stack_.back().arg);
            return "Layer " + (l ? l->name : std::string("?"));
        }
        case Page::kEdit:
            return "Edit";
        case Page::kFile:
            return "File";
        case Page::kMemory:
            return "Memory";
        case Page::kSettings:
            return "Settings";
        case Page::kView:
            return "View";
        case Page::kImport:
            return "Import a mesh";
        case Page::kQuestion:
            return "Question";
    }
    return "?";
}

// ---- navigation -------------------------------------------------------------------------------

void Menu::push(Page page, uint32_t arg) {
    if (page == Page::kColour) colour_on_entry_ = context_.brush.colour;
    stack_.push_back(Frame{page, arg, 0});
    rebuild();
}

void Menu::pop() {
    if (stack_.empty()) return;
    if (stack_.back().page == Page::kColour && context_.brush.colour != colour_on_entry_)
        remember_colour(context_.brush.colour);
    stack_.pop_back();
    rebuild();
}

void Menu::close() {
    while (!stack_.empty() && stack_.back().page != Page::kQuestion) pop();
}

void Menu::open() {
    if (!stack_.empty()) return;
    push(Page::kTop, 0);
}

void Menu::ask(Question question) {
    question_ = std::move(question);
    while (!stack_.empty()) pop();
    push(Page::kQuestion, question_->id);
    set_focus(question_->answers.empty() ? 0 : 2);  // the first answer (after Back and the text)
}

std::vector<Action> Menu::answer(int choice) {
    if (!question_) return {};
    const uint32_t id = question_->id;
    question_.reset();
    while (!stack_.empty()) pop();
    return {action::Answer{id, choice}};
}

std::vector<Action> Menu::navigate(NavEvent event) {
    const Element e = focused();  // a copy: acting on it rebuilds elements_
    const bool adjustable = e.enabled && (e.kind == ElementKind::kSlider || e.kind == ElementKind::kChoice);
    switch (event) {
        case NavEvent::kUp:
            set_focus(focus() - 1);
            return {};
        case NavEvent::kDown:
            set_focus(focus() + 1);
            return {};
        case NavEvent::kLeft:
            if (adjustable) return adjust(e, -1);
            if (page() == Page::kQuestion) return answer(-1);
            pop();
            return {};
        case NavEvent::kRight:
            if (adjustable) return adjust(e, +1);
            if (e.kind == ElementKind::kPage) return press(e);
            return {};
        case NavEvent::kPress:
            return press(e);
    }
    return {};
}

std::vector<Action> Menu::activate(int index) {
    if (index < 0 || index >= int(elements_.size())) return {};
    set_focus(index);
    return press(Element(elements_[size_t(index)]));
}

std::vector<Action> Menu::press(const Element& e) {
    if (!e.enabled) {
        toast(Severity::kInfo, e.note);
        return {};
    }
    const MenuContext& c = context_;
    switch (e.control) {
        case Control::kBack:
            if (page() == Page::kQuestion) return answer(-1);
            pop();
            return {};
        case Control::kAnswer:
            return answer(int(e.arg));
        case Control::kOpenMenu:
            push(Page::kTop, 0);
            return {};
        case Control::kOpenPage:
            push(e.target, 0);
            return {};
        case Control::kLayer:
            push(Page::kLayer, e.arg);
            return {};
        case Control::kRotationLock: {
            context_.settings.rotation_lock = !c.settings.rotation_lock;
            rebuild();
            return {action::SetRotationLock{context_.settings.rotation_lock}};
        }
        case Control::kMovePanel:
            return {action::MovePanel{}};
        case Control::kFreeTurn:
            context_.view.free_turn = !c.view.free_turn;
            rebuild();
            return {action::SetFreeTurn{context_.view.free_turn}};
        case Control::kResetView:
            return {action::ResetView{}};
        case Control::kTool: {
            context_.tool = c.tools[e.arg];
            rebuild();
            return {action::SetTool{context_.tool}};
        }
        case Control::kBrushLock: {
            Brush b = c.brush;
            b.extent_locked = !b.extent_locked;
            return set_brush(b);
        }
        case Control::kBrushShape:
        case Control::kBrushResponse:
        case Control::kDominantHand:
        case Control::kMirror:
        case Control::kGrabTarget:
            return adjust(e, +1);
        case Control::kRecentColour: {
            Brush b = c.brush;
            b.colour = recent_[e.arg];
            return set_brush(b);
        }
        case Control::kPickColour:
            close();  // out of the way of the tip
            return {action::ArmDropper{}};
        case Control::kNewLayer:
            return {action::NewLayer{new_voxel_size_, new_depth_, std::nullopt}};
        case Control::kLayerSelect: {
            context_.selected = LayerId{e.arg};
            rebuild();
            return {action::SelectLayer{LayerId{e.arg}}};
        }
        case Control::kLayerVisible: {
            const bool visible = !layer(e.arg)->visible;
            for (LayerInfo& l : context_.layers)
                if (l.id.value == e.arg) l.visible = visible;
            rebuild();
            return {action::SetLayerVisible{LayerId{e.arg}, visible}};
        }
        case Control::kLayerDelete: {
            const LayerId id{e.arg};
            std::erase_if(context_.layers, [&](const LayerInfo& l) { return l.id == id; });
            if (context_.selected && *context_.selected == id) context_.selected.reset();
            pop();
            return {action::DeleteLayer{id}};
        }
        case Control::kUndo:
            return {action::Undo{}};
        case Control::kRedo:
            return {action::Redo{}};
        case Control::kSave:
            return {action::Save{}};
        case Control::kOpen:
            return {action::Open{}};
        case Control::kExport:
            return {action::Export{}};
        case Control::kImportMesh:
            if (e.arg >= c.mesh_files.size()) return {};
            close();  // the new layer appears in front of the artist: out of its way
            return {action::ImportMesh{c.mesh_files[e.arg], std::nullopt}};
        default:
            return {};  // sliders, bars and text: nothing to press
    }
}

// ---- values -----------------------------------------------------------------------------------

std::vector<Action> Menu::adjust(const Element& e, int direction) {
    if (e.kind == ElementKind::kChoice) {
        const int n = int(e.options.size());
        return apply_value(e, float(((e.choice + direction) % n + n) % n));
    }
    float v =
        e.log_steps ? e.value * std::pow(e.step, float(direction)) : e.value + e.step * float(direction);
    // Additive steps land on multiples of the step, so repeated presses give round numbers.
    if (!e.log_steps) v = std::round(v / e.step) * e.step;
    return apply_value(e, v);
}

std::vector<Action> Menu::set_value(int index, float value) {
    if (index < 0 || index >= int(elements_.size())) return {};
    set_focus(index);
    const Element e = elements_[size_t(index)];
    if (!e.enabled || e.kind != ElementKind::kSlider) return {};
    return apply_value(e, value);
}

std::vector<Action> Menu::set_brush(const Brush& brush) {
    context_.brush = brush;
    sync_hsv();
    rebuild();
    return {action::SetBrush{brush}};
}

std::vector<Action> Menu::apply_value(const Element& e, float value) {
    if (e.kind == ElementKind::kSlider) {
        value = std::clamp(value, e.min, e.max);
        if (e.integer) value = std::round(value);
        if (value == e.value) return {};
    }
    const int index = int(value);
    Brush b = context_.brush;
    auto extent = [&](int axis) {
        if (b.extent_locked) {
            const float k = value / std::max(b.extent[axis], 1e-6f);
            b.extent = glm::clamp(b.extent * k, glm::vec3(kMinExtent), glm::vec3(kMaxExtent));
            b.extent[axis] = value;
        } else {
            b.extent[axis] = value;
        }
        return set_brush(b);
    };
    auto colour = [&](int channel) {
        glm::vec3 hsv = hsv_;
        hsv[channel] = channel == 0 ? std::fmod(value / 360.0f, 1.0f) : value;
        hsv_ = hsv;
        b.colour = glm::vec4(hsv_to_rgb(hsv), b.colour.a);
        context_.brush = b;
        rebuild();
        return std::vector<Action>{action::SetBrush{b}};
    };
    auto layer_value = [&](auto apply) {
        for (LayerInfo& l : context_.layers)
            if (l.id.value == e.arg) apply(l);
        rebuild();
    };
    switch (e.control) {
        case Control::kBrushWidth:
            return extent(0);
        case Control::kBrushHeight:
            return extent(1);
        case Control::kBrushDepth:
            return extent(2);
        case Control::kBrushShape:
            b.shape = TipShape(index);
            return set_brush(b);
        case Control::kBrushResponse:
            b.response = WeightResponse(index);
            return set_brush(b);
        case Control::kBrushWeight:
            b.weight = value;
            return set_brush(b);
        case Control::kMirror:
        case Control::kRadial: {
            const LayerInfo* l = context_.selected ? layer(context_.selected->value) : nullptr;
            if (l == nullptr) return {};
            if (e.control == Control::kMirror && index == 4) {
                close();  // out of the way of the tip
                return {action::PlaceMirror{}};
            }
            action::SetSymmetry sym{l->mirror_axis, l->radial_copies};
            if (e.control == Control::kMirror) sym.mirror_axis = index >= 1 && index <= 3 ? index - 1 : -1;
            if (e.control == Control::kRadial) sym.radial_copies = int(value);
            return {sym};
        }
        case Control::kHue:
            return colour(0);
        case Control::kSaturation:
            return colour(1);
        case Control::kValue:
            return colour(2);
        case Control::kNewLayerVoxelSize:
            new_voxel_size_ = value;
            new_layer_set_ = true;
            rebuild();
            return {};
        case Control::kNewLayerDepth:
            new_depth_ = int(value);
            new_layer_set_ = true;
            rebuild();
            return {};
        case Control::kLayerVoxelSize:
            layer_value([&](LayerInfo& l) { l.voxel_size = value; });
            return {action::SetLayerVoxelSize{LayerId{e.arg}, value}};
        case Control::kLayerDepth:
            layer_value([&](LayerInfo& l) { l.depth = int(value); });
            return {action::SetLayerDepth{LayerId{e.arg}, int(value)}};
        case Control::kDominantHand: {
            const input::Hand hand = index == 0 ? input::Hand::kLeft : input::Hand::kRight;
            context_.settings.dominant_hand = hand;
            rebuild();
            return {action::SetDominantHand{hand}};
        }
        case Control::kToolParam: {
            if (e.arg >= context_.tool_params.size()) return {};
            ToolParamInfo& p = context_.tool_params[e.arg];
            p.value = std::clamp(value, p.min, p.max);
            rebuild();
            return {action::SetToolParam{e.arg, p.value}};
        }
        case Control::kGrabTarget:
            context_.view.grab_layer = index == 1;
            rebuild();
            return {action::SetGrabTarget{context_.view.grab_layer}};
        case Control::kPanelDistance:
            context_.settings.distance = value;
            rebuild();
            return {action::SetPanelDistance{value}};
        case Control::kPanelScale:
            context_.settings.scale = value;
            rebuild();
            return {action::SetPanelScale{value}};
        default:
            return {};
    }
}

// ---- toasts and colours -----------------------------------------------------------------------

void Menu::toast(Severity severity, std::string text, float lifetime_s) {
    toasts_.push_back(Toast{severity, std::move(text), lifetime_s});
    if (toasts_.size() > kMaxToasts) toasts_.erase(toasts_.begin());
}

void Menu::tick(float dt_s) {
    for (Toast& t : toasts_) t.remaining_s -= dt_s;
    std::erase_if(toasts_, [](const Toast& t) { return t.remaining_s <= 0.0f; });
}

void Menu::remember_colour(glm::vec4 colour) {
    std::erase_if(recent_, [&](const glm::vec4& c) {
        return glm::all(glm::lessThan(glm::abs(c - colour), glm::vec4(1e-3f)));
    });
    recent_.insert(recent_.begin(), colour);
    if (recent_.size() > kMaxRecentColours) recent_.resize(kMaxRecentColours);
    if (page() == Page::kColour) rebuild();
}

void Menu::set_recent_colours(std::vector<glm::vec4> colours) {
    if (colours.size() > kMaxRecentColours) colours.resize(kMaxRecentColours);
    recent_ = std::move(colours);
    if (page() == Page::kColour) rebuild();
}

glm::vec3 rgb_to_hsv(glm::vec3 c) {
    const float mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b}), d = mx - mn;
    float h = 0.0f;
    if (d > 0.0f) {
        if (mx == c.r)
            h = std::fmod((c.g - c.b) / d, 6.0f);
        else if (mx == c.g)
            h = (c.b - c.r) / d + 2.0f;
        else
            h = (c.r - c.g) / d + 4.0f;
        h /= 6.0f;
        if (h < 0.0f) h += 1.0f;
    }
    return {h, mx > 0.0f ? d / mx : 0.0f, mx};
}

glm::vec3 hsv_to_rgb(glm::vec3 hsv) {
    const float h = std::fmod(hsv.x, 1.0f) * 6.0f, s = hsv.y, v = hsv.z;
    const float c = v * s, x = c * (1.0f - std::fabs(std::fmod(h, 2.0f) - 1.0f)), m = v - c;
    glm::vec3 rgb;
    switch (int(h)) {
        case 0:
            rgb = {c, x, 0};
            break;
        case 1:
            rgb = {x, c, 0};
            break;
        case 2:
            rgb = {0, c, x};
            break;
        case 3:
            rgb = {0, x, c};
            break;
        case 4:
            rgb = {x, 0, c};
            break;
        default:
            rgb = {c, 0, x};
            break;
    }
    return rgb + glm::vec3(m);
}

// ---- brush weight ------------------------------------------------------------------------------

// ---- PadNavigator -----------------------------------------------------------------------------

std::vector<NavEvent> PadNavigator::update(input::PadDirection direction, bool click, float dt_s) {
    std::vector<NavEvent> out;
    if (click && !clicked_) out.push_back(NavEvent::kPress);
    clicked_ = click;
    const bool is_direction =
        direction == input::PadDirection::kUp || direction == input::PadDirection::kDown ||
        direction == input::PadDirection::kLeft || direction == input::PadDirection::kRight;
    // A press is a confirmation, not a step: while the pad is clicked the direction does not fire.
    if (!is_direction || click) {
        held_ = input::PadDirection::kNone;
        return out;
    }
    auto event = [](input::PadDirection d) {
        switch (d) {
            case input::PadDirection::kUp:
                return NavEvent::kUp;
            case input::PadDirection::kDown:
                return NavEvent::kDown;
            case input::PadDirection::kLeft:
                return NavEvent::kLeft;
            default:
                return NavEvent::kRight;
        }
    };
    if (direction != held_) {
        held_ = direction;
        held_s_ = 0.0f;
        next_repeat_s_ = repeat_delay_s;
        out.push_back(event(direction));
        return out;
    }
    held_s_ += dt_s;
    while (held_s_ >= next_repeat_s_) {
        out.push_back(event(direction));
        next_repeat_s_ += repeat_interval_s;
    }
    return out;
}

}  // namespace pv::ui
