#include "polyvox/ui/desktop_interface.h"

#include <glad/gl.h>
// glad's header first: GLFW_INCLUDE_NONE keeps GLFW from pulling in the system GL header.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "polyvox/gl/gl_check.h"
#include "polyvox/gl/png_writer.h"
#include "polyvox/input/desktop_shortcuts.h"

namespace pv::ui {
namespace {

ImVec4 rgb(const unsigned char (&c)[3], float a = 1.0f) {
    return ImVec4(float(c[0]) / 255.0f, float(c[1]) / 255.0f, float(c[2]) / 255.0f, a);
}

constexpr ImGuiWindowFlags kPinned = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;

std::string level_name(MemoryLevel level) {
    return level == MemoryLevel::kCritical ? "critical" : level == MemoryLevel::kLow ? "low" : "ok";
}

std::string voxel_size_text(float metres) {
    char text[32];
    if (metres < 0.01f)
        std::snprintf(text, sizeof text, "%.1f mm", double(metres) * 1000.0);
    else
        std::snprintf(text, sizeof text, "%.1f cm", double(metres) * 100.0);
    return text;
}

void copy_text(char* field, size_t size, const std::string& text) {
    std::snprintf(field, size, "%s", text.c_str());
}

}  // namespace

DesktopInterface::DesktopInterface(GLFWwindow* window) : window_(window) {
    ImGuiContext* previous = ImGui::GetCurrentContext();
    imgui_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(imgui_);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed: nothing to remember between runs
    io.LogFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.0f;
    style.FrameRounding = 3.0f;
    // install_callbacks: ImGui's handlers call the window's own, set before this.
    if (!ImGui_ImplGlfw_InitForOpenGL(window, true)) {
        ImGui::DestroyContext(imgui_);
        ImGui::SetCurrentContext(previous);
        throw gl::GlError("ImGui_ImplGlfw_InitForOpenGL failed");
    }
    if (!ImGui_ImplOpenGL3_Init("#version 450")) {
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext(imgui_);
        ImGui::SetCurrentContext(previous);
        throw gl::GlError("ImGui_ImplOpenGL3_Init(\"#version 450\") failed");
    }
}

DesktopInterface::~DesktopInterface() {
    ImGui::SetCurrentContext(imgui_);
    for (auto& [path, t] : thumbnails_) glDeleteTextures(1, &t.texture);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(imgui_);
}

void DesktopInterface::new_frame() {
    ImGui::SetCurrentContext(imgui_);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

bool DesktopInterface::wants_mouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool DesktopInterface::wants_keyboard() const { return ImGui::GetIO().WantTextInput; }

void DesktopInterface::open_dialog(Dialog dialog, const std::string& name) {
    dialog_ = dialog;
    copy_text(name_field_, sizeof name_field_, name);
    entries_.clear();  // listed afresh when the dialog is drawn
    meshes_.clear();
}

bool DesktopInterface::close_top() {
    if (dialog_ != Dialog::kNone) {
        dialog_ = Dialog::kNone;
        return true;
    }
    if (help_) {
        help_ = false;
        return true;
    }
    return false;
}

bool DesktopInterface::animating(const Menu& menu) const { return !menu.toasts().empty(); }

DesktopRequests DesktopInterface::build(Menu& menu, const DesktopStatus& status) {
    DesktopRequests out;
    menu_bar(menu, status, out);
    tools_panel(menu, status, out);
    side_panel(menu, status, out);
    if (memory_open_) memory_window(menu);
    status_bar(menu, status);
    messages(menu);
    if (help_) help_overlay();
    if (dialog_ == Dialog::kImport)
        import_dialog(status, out);
    else if (dialog_ != Dialog::kNone)
        dialog(status, out);
    question(menu, out);
    return out;
}

void DesktopInterface::render() {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    gl::check_gl("DesktopInterface::render", __FILE__, __LINE__);
}

void DesktopInterface::skip_render() { ImGui::EndFrame(); }

void DesktopInterface::menu_bar(Menu& menu, const DesktopStatus& status, DesktopRequests& out) {
    if (!ImGui::BeginMainMenuBar()) return;
    const MenuContext& c = menu.context();
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("New", "Ctrl+N")) out.actions.push_back(action::NewPainting{});
        if (ImGui::MenuItem("Open...", "Ctrl+O")) open_dialog(Dialog::kOpen);
        if (ImGui::MenuItem("Save", "Ctrl+S")) out.actions.push_back(action::Save{});
        if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) open_dialog(Dialog::kSaveAs, status.painting);
        ImGui::Separator();
        if (ImGui::MenuItem("Import a mesh...")) open_dialog(Dialog::kImport);
        if (ImGui::MenuItem("Export GLB")) out.actions.push_back(action::Export{});
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Esc")) out.quit = true;
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        if (ImGui::MenuItem("Undo", "Ctrl+Z", false, c.history_entries > 0))
            out.actions.push_back(action::Undo{});
        if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z")) out.actions.push_back(action::Redo{});
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        if (ImGui::MenuItem("Frame the painting", "F")) out.frame = true;
        if (ImGui::MenuItem("Memory", nullptr, memory_open_)) memory_open_ = !memory_open_;
        if (ImGui::MenuItem("Help", "F1", help_)) help_ = !help_;
        ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Help")) help_ = !help_;
    ImGui::EndMainMenuBar();
}

void DesktopInterface::tools_panel(Menu& menu, const DesktopStatus& status, DesktopRequests& out) {
    const MenuContext& c = menu.context();
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float top = ImGui::GetFrameHeight();
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x, vp->Pos.y + top));
    ImGui::SetNextWindowSize(ImVec2(kToolsWidth, vp->Size.y - top - ImGui::GetFrameHeight() - 6.0f));
    ImGui::Begin("Tools", nullptr, kPinned);
    tool_buttons_.clear();
    for (size_t i = 0; i < c.tools.size(); ++i) {
        const bool current = c.tools[i] == c.tool;
        if (current) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        char label[96];
        if (i < 9)
            std::snprintf(label, sizeof label, "%zu  %s", i + 1, c.tools[i].c_str());
        else
            std::snprintf(label, sizeof label, "   %s", c.tools[i].c_str());
        if (ImGui::Button(label, ImVec2(-1.0f, 28.0f))) out.actions.push_back(action::SetTool{c.tools[i]});
        const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
        tool_buttons_.push_back({c.tools[i], glm::vec2(0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y))});
        if (current) ImGui::PopStyleColor();
    }
    ImGui::Separator();
    ImGui::TextUnformatted("Brush");
    ImGui::PushItemWidth(kToolsWidth - 78.0f);
    Brush b = c.brush;
    bool changed = false;
    float size = b.extent.x;
    if (ImGui::SliderFloat("size m", &size, 0.002f, 0.5f, "%.3f", ImGuiSliderFlags_Logarithmic)) {
        const float k = size / std::max(b.extent.x, 1e-6f);
        b.extent = b.extent_locked ? glm::vec3(size) : b.extent * k;
        changed = true;
    }
    ImGui::Text("%.0f voxels across", double(b.extent.x / std::max(status.selected_voxel_size, 1e-9f)));
    int shape = b.shape == TipShape::kBox ? 1 : 0;
    if (ImGui::Combo("shape", &shape, "ball\0box\0")) {
        b.shape = shape == 1 ? TipShape::kBox : TipShape::kEllipsoid;
        changed = true;
    }
    if (ImGui::SliderFloat("strength", &b.weight, 0.0f, 1.0f, "%.2f")) changed = true;
    int response = int(b.response);
    if (ImGui::Combo("trigger", &response, "constant\0linear\0soft\0")) {
        b.response = WeightResponse(response);
        changed = true;
    }
    if (changed) out.actions.push_back(action::SetBrush{b});
    // The selected layer's symmetry: every stroke is painted in each copy, one undo.
    for (const LayerInfo& l : c.layers) {
        if (!c.selected || l.id != *c.selected) continue;
        ImGui::Separator();
        ImGui::TextUnformatted("Symmetry");
        action::SetSymmetry sym{l.mirror_axis, l.radial_copies};
        // 3: a plane placed by a click (through the tip, across the view's right axis).
        int mirror = l.mirror_axis >= 0 && l.mirror_axis <= 3 ? l.mirror_axis + 1 : 0;
        bool sym_changed = false;
        if (ImGui::Combo("mirror", &mirror,
                         "off\0across x\0across y\0across z\0placed (click places it)\0")) {
            if (mirror == 4) {
                out.actions.push_back(action::PlaceMirror{});
            } else {
                sym.mirror_axis = mirror - 1;
                sym_changed = true;
            }
        }
        int radial = l.radial_copies;
        if (ImGui::SliderInt("radial", &radial, 1, 16)) {
            sym.radial_copies = radial;
            sym_changed = true;
        }
        if (sym_changed) out.actions.push_back(sym);
    }
    // The current tool's own parameters (its file's @param lines), as the headset's Brush page has.
    ImGui::Separator();
    if (c.tool_params.empty()) ImGui::TextDisabled("(no parameters for %s)", c.tool.c_str());
    for (size_t i = 0; i < c.tool_params.size(); ++i) {
        const ToolParamInfo& p = c.tool_params[i];
        float value = p.value;
        if (ImGui::SliderFloat(p.name.c_str(), &value, p.min, p.max, "%.2f"))
            out.actions.push_back(action::SetToolParam{uint32_t(i), value});
        if (ImGui::IsItemHovered() && !p.description.empty()) ImGui::SetTooltip("%s", p.description.c_str());
    }
    ImGui::PopItemWidth();
    ImGui::End();
}

void DesktopInterface::side_panel(Menu& menu, const DesktopStatus& status, DesktopRequests& out) {
    const MenuContext& c = menu.context();
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float top = ImGui::GetFrameHeight();
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x - kSidePanelWidth, vp->Pos.y + top));
    ImGui::SetNextWindowSize(ImVec2(kSidePanelWidth, vp->Size.y - top - ImGui::GetFrameHeight() - 6.0f));
    ImGui::Begin("Colour and layers", nullptr, kPinned);

    Brush b = c.brush;
    float colour[3] = {b.colour.r, b.colour.g, b.colour.b};
    ImGui::SetNextItemWidth(kSidePanelWidth - 30.0f);
    if (ImGui::ColorPicker3("##colour", colour,
                            ImGuiColorEditFlags_PickerHueWheel | ImGuiColorEditFlags_NoSidePreview |
                                ImGuiColorEditFlags_NoInputs)) {
        b.colour = glm::vec4(colour[0], colour[1], colour[2], 1.0f);
        out.actions.push_back(action::SetBrush{b});
    }
    if (ImGui::IsItemDeactivatedAfterEdit())
        menu.remember_colour(glm::vec4(colour[0], colour[1], colour[2], 1.0f));
    const auto& recent = menu.recent_colours();
    for (size_t i = 0; i < recent.size(); ++i) {
        if (i > 0) ImGui::SameLine();
        ImGui::PushID(int(i));
        const glm::vec4 r = recent[i];
        if (ImGui::ColorButton("##recent", ImVec4(r.r, r.g, r.b, 1.0f), ImGuiColorEditFlags_NoTooltip,
                               ImVec2(24.0f, 24.0f))) {
            b.colour = r;
            out.actions.push_back(action::SetBrush{b});
        }
        ImGui::PopID();
    }
    if (ImGui::Button(status.picking_colour ? "Click the painting..."
                                            : "Pick a colour from the painting (I)"))
        out.pick_colour = true;

    ImGui::Separator();
    ImGui::TextUnformatted("Layers");
    for (const LayerInfo& l : c.layers) {
        ImGui::PushID(int(l.id.value));
        bool visible = l.visible;
        if (ImGui::Checkbox("##visible", &visible))
            out.actions.push_back(action::SetLayerVisible{l.id, visible});
        ImGui::SameLine();
        const bool selected = c.selected && *c.selected == l.id;
        char label[160];
        std::snprintf(label, sizeof label, "%s  (%s, %d^3)", l.name.c_str(),
                      voxel_size_text(l.voxel_size).c_str(), 1 << l.depth);
        if (ImGui::Selectable(label, selected, 0, ImVec2(kSidePanelWidth - 80.0f, 0.0f)))
            out.actions.push_back(action::SelectLayer{l.id});
        ImGui::SameLine();
        if (ImGui::SmallButton("x")) out.actions.push_back(action::DeleteLayer{l.id});
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("delete the layer (Ctrl+Z brings it back)");
        ImGui::PopID();
    }
    if (ImGui::Button("New layer")) {
        const LayerInfo* sel = nullptr;
        for (const LayerInfo& l : c.layers)
            if (c.selected && l.id == *c.selected) sel = &l;
        out.actions.push_back(action::NewLayer{sel ? sel->voxel_size : menu.new_layer_voxel_size(),
                                               sel ? sel->depth : menu.new_layer_depth(),
                                               status.new_layer_centre});
    }
    if (c.selected) {
        for (const LayerInfo& l : c.layers) {
            if (l.id != *c.selected) continue;
            if (layer_name_of_ != l.id) {
                copy_text(layer_name_, sizeof layer_name_, l.name);
                layer_name_of_ = l.id;
            }
            ImGui::SetNextItemWidth(kSidePanelWidth - 90.0f);
            if (ImGui::InputText("rename", layer_name_, sizeof layer_name_,
                                 ImGuiInputTextFlags_EnterReturnsTrue) &&
                layer_name_[0] != '\0')
                out.actions.push_back(action::RenameLayer{l.id, layer_name_});
        }
    }
    ImGui::End();
}

void DesktopInterface::memory_window(const Menu& menu) {
    const MemoryStatus& m = menu.context().memory;
    ImGui::SetNextWindowSize(ImVec2(320.0f, 0.0f), ImGuiCond_FirstUseEver);
    ImGui::Begin("Memory", &memory_open_, ImGuiWindowFlags_NoSavedSettings);
    const float used = m.capacity_bytes ? float(double(m.used_bytes) / double(m.capacity_bytes)) : 0.0f;
    char text[96];
    std::snprintf(text, sizeof text, "%.1f of %.1f MiB", double(m.used_bytes) / 1048576.0,
                  double(m.capacity_bytes) / 1048576.0);
    ImGui::ProgressBar(used, ImVec2(-1.0f, 0.0f), text);
    ImGui::Text("level: %s", level_name(m.level).c_str());
    ImGui::Text("heap sets: %u (free nodes per set %u..%u)", m.heap_sets, m.min_set_length, m.max_set_length);
    ImGui::Text("undo history: %u strokes, %.1f of %.1f MiB", menu.context().history_entries,
                double(menu.context().history_bytes) / 1048576.0,
                double(menu.context().history_max_bytes) / 1048576.0);
    ImGui::End();
}

void DesktopInterface::status_bar(const Menu& menu, const DesktopStatus& status) {
    const MenuContext& c = menu.context();
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float h = ImGui::GetFrameHeight() + 6.0f;
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x, vp->Pos.y + vp->Size.y - h));
    ImGui::SetNextWindowSize(ImVec2(vp->Size.x, h));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, rgb(kStatusBarRgb));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8.0f, 3.0f));
    ImGui::Begin("##status", nullptr, kPinned | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
    std::string layer = "no layer";
    for (const LayerInfo& l : c.layers)
        if (c.selected && l.id == *c.selected) layer = l.name;
    const float used =
        c.memory.capacity_bytes ? float(double(c.memory.used_bytes) / double(c.memory.capacity_bytes)) : 0.0f;
    char text[512];
    std::snprintf(
        text, sizeof text,
        "%.1f fps (trace %.0f%%%s)  |  tool: %s  |  layer: %s  |  memory: %s, %.0f%% used  |  %s: %s  "
        "|  F1: help",
        double(status.fps), double(status.render_scale) * 100.0, status.adapting ? ", adapting" : "",
        c.tool.c_str(), layer.c_str(), level_name(c.memory.level).c_str(), double(used) * 100.0,
        status.painting.c_str(), status.unsaved ? "unsaved" : "saved");
    status_text_ = text;
    ImGui::TextUnformatted(text);
    ImGui::End();
    ImGui::PopStyleVar(2);
    ImGui::PopStyleColor();
}

void DesktopInterface::messages(const Menu& menu) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    float y = vp->Pos.y + ImGui::GetFrameHeight() + 8.0f;
    int n = 0;
    for (const Toast& t : menu.toasts()) {
        static const unsigned char kWarning[3] = {120, 90, 20};
        static const unsigned char kInfo[3] = {45, 60, 80};
        const ImVec4 bg = t.severity == Severity::kError     ? rgb(kErrorRgb)
                          : t.severity == Severity::kWarning ? rgb(kWarning)
                                                             : rgb(kInfo);
        ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + 0.5f * vp->Size.x, y), ImGuiCond_Always,
                                ImVec2(0.5f, 0.0f));
        ImGui::SetNextWindowSizeConstraints(ImVec2(200.0f, 0.0f),
                                            ImVec2(vp->Size.x - 2.0f * kSidePanelWidth, 400.0f));
        ImGui::PushStyleColor(ImGuiCol_WindowBg, bg);
        char id[32];
        std::snprintf(id, sizeof id, "##message%d", n++);
        ImGui::Begin(id, nullptr,
                     kPinned | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_AlwaysAutoResize |
                         ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoInputs);
        ImGui::PushTextWrapPos(vp->Size.x - 2.0f * kSidePanelWidth - 20.0f);
        ImGui::TextUnformatted(t.text.c_str());
        ImGui::PopTextWrapPos();
        y += ImGui::GetWindowHeight() + 4.0f;
        ImGui::End();
        ImGui::PopStyleColor();
    }
}

void DesktopInterface::question(Menu& menu, DesktopRequests& out) {
    const auto& q = menu.question();
    if (!q) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + 0.5f * vp->Size.x, vp->Pos.y + 0.5f * vp->Size.y),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowFocus();
    ImGui::Begin("PolyVox asks", nullptr, kPinned | ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::PushTextWrapPos(480.0f);
    ImGui::TextUnformatted(q->text.c_str());
    ImGui::PopTextWrapPos();
    int chosen = -2;
    for (size_t i = 0; i < q->answers.size(); ++i)
        if (ImGui::Button(q->answers[i].c_str())) chosen = int(i);
    ImGui::End();
    if (chosen >= -1) {
        const std::vector<Action> a = menu.answer_question(chosen);
        out.actions.insert(out.actions.end(), a.begin(), a.end());
    }
}

void DesktopInterface::help_overlay() {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + 0.5f * vp->Size.x, vp->Pos.y + 0.5f * vp->Size.y),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.94f);
    ImGui::Begin("Help (F1 or H closes)", &help_, kPinned | ImGuiWindowFlags_AlwaysAutoResize);
    if (ImGui::BeginTable("controls", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        for (const input::MouseControl& m : input::desktop_mouse_controls()) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(m.control);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(m.what);
        }
        for (const input::Shortcut& s : input::desktop_shortcuts()) {
            if (s.command == input::DesktopCommand::kTool && s.tool > 1) continue;  // one row for 1-9
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(s.command == input::DesktopCommand::kTool ? "1 .. 9" : s.keys);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(s.what);
        }
        ImGui::EndTable();
    }
    ImGui::End();
}

unsigned DesktopInterface::thumbnail(const std::filesystem::path& png) {
    std::error_code ec;
    const long long stamp =
        static_cast<long long>(std::filesystem::last_write_time(png, ec).time_since_epoch().count());
    Thumbnail& t = thumbnails_[png];
    if (t.texture != 0 && t.stamp == stamp) return t.texture;
    try {
        const gl::PngImage image = gl::read_png_rgba8(png.string());
        if (t.texture == 0)
            PV_CHECK_GL(glCreateTextures(GL_TEXTURE_2D, 1, &t.texture));
        else {
            glDeleteTextures(1, &t.texture);
            PV_CHECK_GL(glCreateTextures(GL_TEXTURE_2D, 1, &t.texture));
        }
        PV_CHECK_GL(glTextureStorage2D(t.texture, 1, GL_RGBA8, image.width, image.height));
        PV_CHECK_GL(glTextureSubImage2D(t.texture, 0, 0, 0, image.width, image.height, GL_RGBA,
                                        GL_UNSIGNED_BYTE, image.rgba.data()));
        PV_CHECK_GL(glTextureParameteri(t.texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR));
        t.stamp = stamp;
    } catch (const std::exception&) {
        t.stamp = stamp;  // unreadable: shown without a picture, not retried every frame
        if (t.texture != 0) glDeleteTextures(1, &t.texture);
        t.texture = 0;
    }
    return t.texture;
}

void DesktopInterface::import_dialog(const DesktopStatus& status, DesktopRequests& out) {
    if (meshes_.empty()) {
        std::error_code ec;
        for (auto it = std::filesystem::directory_iterator(status.documents, ec);
             !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
            std::string ext = it->path().extension().string();
            for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
            if (std::find(status.mesh_extensions.begin(), status.mesh_extensions.end(), ext) !=
                status.mesh_extensions.end())
                meshes_.push_back(it->path());
        }
        std::sort(meshes_.begin(), meshes_.end());
    }
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + 0.5f * vp->Size.x, vp->Pos.y + 0.5f * vp->Size.y),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(560.0f, 360.0f));
    bool open = true;
    ImGui::Begin("Import a mesh as a new layer", &open, kPinned);
    std::string kinds;
    for (const std::string& e : status.mesh_extensions) kinds += (kinds.empty() ? "" : " ") + e;
    ImGui::TextWrapped(
        "A mesh file (%s), voxelised at the selected layer's depth and centred on it. "
        "The files in %s:",
        kinds.c_str(), status.documents.string().c_str());
    ImGui::BeginChild("meshes", ImVec2(0.0f, -2.0f * ImGui::GetFrameHeightWithSpacing()));
    if (meshes_.empty()) ImGui::TextDisabled("no mesh files there: type a path below");
    for (const std::filesystem::path& m : meshes_)
        if (ImGui::Selectable(m.filename().string().c_str(), m.string() == name_field_))
            copy_text(name_field_, sizeof name_field_, m.string());
    ImGui::EndChild();
    ImGui::SetNextItemWidth(420.0f);
    const bool enter =
        ImGui::InputText("file", name_field_, sizeof name_field_, ImGuiInputTextFlags_EnterReturnsTrue);
    if ((ImGui::Button("Import") || enter) && name_field_[0] != '\0') {
        out.actions.push_back(action::ImportMesh{name_field_, status.new_layer_centre});
        dialog_ = Dialog::kNone;
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) dialog_ = Dialog::kNone;
    ImGui::End();
    if (!open) dialog_ = Dialog::kNone;
}

void DesktopInterface::dialog(const DesktopStatus& status, DesktopRequests& out) {
    if (entries_.empty()) entries_ = list_sketchbook(status.documents);
    const bool saving = dialog_ == Dialog::kSaveAs;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + 0.5f * vp->Size.x, vp->Pos.y + 0.5f * vp->Size.y),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(520.0f, 440.0f));
    bool open = true;
    ImGui::Begin(saving ? "Save As - sketchbook" : "Open - sketchbook", &open, kPinned);
    ImGui::TextDisabled("%s", status.documents.string().c_str());
    if (saving) {
        ImGui::SetNextItemWidth(300.0f);
        if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
        const bool enter =
            ImGui::InputText("name", name_field_, sizeof name_field_, ImGuiInputTextFlags_EnterReturnsTrue);
        bool exists = false;
        for (const SketchbookEntry& e : entries_) exists = exists || e.name == name_field_;
        ImGui::SameLine();
        if ((ImGui::Button(exists && status.painting != name_field_ ? "Replace" : "Save") || enter) &&
            name_field_[0] != '\0') {
            out.actions.push_back(action::SaveAs{name_field_});
            dialog_ = Dialog::kNone;
        }
        if (exists && status.painting != name_field_)
            ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.3f, 1.0f),
                               "a painting of that name exists: saving replaces it");
    }
    ImGui::BeginChild("entries", ImVec2(0.0f, -ImGui::GetFrameHeightWithSpacing()));
    if (entries_.empty()) ImGui::TextDisabled("no paintings saved yet");
    for (const SketchbookEntry& e : entries_) {
        ImGui::PushID(e.name.c_str());
        const unsigned tex = e.thumbnail.empty() ? 0u : thumbnail(e.thumbnail);
        const ImVec2 start = ImGui::GetCursorPos();
        const bool clicked = ImGui::Selectable("##entry", false, 0, ImVec2(0.0f, 68.0f));
        ImGui::SetCursorPos(start);
        if (tex != 0)
            ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), ImVec2(64.0f, 64.0f));
        else
            ImGui::Dummy(ImVec2(64.0f, 64.0f));
        ImGui::SameLine();
        ImGui::BeginGroup();
        ImGui::TextUnformatted(e.name.c_str());
        ImGui::TextDisabled("%s", e.modified.c_str());
        ImGui::EndGroup();
        if (clicked) {
            if (saving) {
                copy_text(name_field_, sizeof name_field_, e.name);
            } else {
                out.actions.push_back(action::OpenFile{e.name});
                dialog_ = Dialog::kNone;
            }
        }
        ImGui::PopID();
    }
    ImGui::EndChild();
    if (ImGui::Button("Cancel")) dialog_ = Dialog::kNone;
    ImGui::End();
    if (!open) dialog_ = Dialog::kNone;
}

}  // namespace pv::ui
