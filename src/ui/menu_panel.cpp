// menu_panel.cpp — Dear ImGui (1.86, libimgui-dev) drawing of the menu model, into a texture drawn
// as a quad in the world, or straight onto the desktop window.
//
// Sections: context scope · construction · the ImGui frame (build) · texture · world quad · screen.
#include "polyvox/ui/menu_panel.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include "polyvox/gl/gl_check.h"
#include "polyvox/gl/saved_draw_state.h"
#include "polyvox/gl/shader_program.h"

namespace pv::ui {

namespace {

// FNV-1a over everything the panel draws: equal looks draw equal pixels (a toast's time left is
// left out: the panel shows its text, not its age).
class LookHash {
public:
    void bytes(const void* data, size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ull;
    }
    template <class T>
    void value(const T& v) {
        bytes(&v, sizeof v);
    }
    void text(const std::string& s) {
        value(s.size());
        bytes(s.data(), s.size());
    }
    uint64_t get() const { return h_; }

private:
    uint64_t h_ = 14695981039346656037ull;
};

uint64_t panel_look(const Menu& menu, const PointerInput& pointer) {
    LookHash h;
    h.value(menu.state());
    h.value(menu.page());
    h.value(menu.focus());
    h.text(menu.title());
    for (const Element& e : menu.elements()) {
        h.value(e.kind);
        h.text(e.label);
        h.value(e.enabled);
        h.text(e.note);
        h.value(e.on);
        h.value(e.choice);
        for (const std::string& o : e.options) h.text(o);
        h.value(e.value);
        h.value(e.min);
        h.value(e.max);
        h.value(e.colour);
        h.value(e.fraction);
        if (e.format) h.text(e.format);
    }
    for (const Toast& t : menu.toasts()) {
        h.value(t.severity);
        h.text(t.text);
    }
    h.value(pointer.hovering);
    if (pointer.hovering) {
        h.value(pointer.pixel);
        h.value(pointer.down);
        h.value(pointer.wheel);
    }
    return h.get();
}

// Makes our ImGui context current for a scope and puts back whatever was current before.
class ContextScope {
public:
    explicit ContextScope(ImGuiContext* ours) : previous_(ImGui::GetCurrentContext()) {
        ImGui::SetCurrentContext(ours);
    }
    ~ContextScope() { ImGui::SetCurrentContext(previous_); }
    ContextScope(const ContextScope&) = delete;
    ContextScope& operator=(const ContextScope&) = delete;

private:
    ImGuiContext* previous_;
};

constexpr const char* kQuadVertex = R"(#version 450 core
uniform mat4 clip_from_panel;  // clip from the panel's unit square [-0.5, 0.5]^2
out vec2 uv;
void main() {
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);  // a strip: (0,0) (1,0) (0,1) (1,1)
    uv = corner;  // v = 1 at the panel's top, which is ImGui's first row
    gl_Position = clip_from_panel * vec4(corner - 0.5, 0.0, 1.0);
}
)";

constexpr const char* kQuadFragment = R"(#version 450 core
layout(binding = 0) uniform sampler2D panel;  // premultiplied RGBA
in vec2 uv;
out vec4 colour;
void main() {
    vec4 t = texture(panel, uv);
    if (t.a < 1.0 / 255.0) discard;  // outside ImGui's windows: neither colour nor depth
    colour = gl_FrontFacing ? t : vec4(0.12, 0.12, 0.14, 1.0) * t.a;  // the back is a plain plate
}
)";

ImVec4 to_imvec(glm::vec4 c) { return ImVec4(c.r, c.g, c.b, c.a); }

}  // namespace

// ---- construction -----------------------------------------------------------------------------

MenuPanel::MenuPanel(const MenuPanelDesc& desc)
    : width_(desc.width > 0 ? desc.width : kPanelPixelsX),
      height_(desc.height > 0 ? desc.height : kPanelPixelsY) {
    gl::require_gl45_core();

    quad_ = gl::build_program({
        {GL_VERTEX_SHADER, {kQuadVertex, {"src/ui/menu_panel.cpp (panel quad vertex shader)"}}},
        {GL_FRAGMENT_SHADER, {kQuadFragment, {"src/ui/menu_panel.cpp (panel quad fragment shader)"}}},
    });
    clip_from_panel_ = gl::uniform_location(quad_.get(), "clip_from_panel");
    GLuint vao = 0;
    PV_CHECK_GL(glCreateVertexArrays(1, &vao));
    vao_ = gl::GlVertexArray(vao);

    const int levels = 1 + int(std::floor(std::log2(float(std::max(width_, height_)))));
    GLuint tex = 0;
    PV_CHECK_GL(glCreateTextures(GL_TEXTURE_2D, 1, &tex));
    colour_ = gl::GlTexture(tex);
    PV_CHECK_GL(glTextureStorage2D(tex, levels, GL_RGBA8, width_, height_));
    PV_CHECK_GL(glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR));
    PV_CHECK_GL(glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_LINEAR));
    PV_CHECK_GL(glTextureParameteri(tex, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE));
    PV_CHECK_GL(glTextureParameteri(tex, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE));
    GLuint fbo = 0;
    PV_CHECK_GL(glCreateFramebuffers(1, &fbo));
    fbo_ = gl::GlFramebuffer(fbo);
    PV_CHECK_GL(glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, tex, 0));
    if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw gl::GlError("MenuPanel: the " + std::to_string(width_) + "x" + std::to_string(height_) +
                          " RGBA8 panel framebuffer is incomplete");

    IMGUI_CHECKVERSION();
    ImGuiContext* previous = ImGui::GetCurrentContext();
    imgui_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(imgui_);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // nothing written into the working directory
    io.LogFilename = nullptr;
    ImFontConfig font;
    font.SizePixels = desc.font_pixels > 0.0f ? desc.font_pixels : 20.0f;
    io.Fonts->AddFontDefault(&font);
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.Colors[ImGuiCol_WindowBg].w = 1.0f;  // opaque: the panel hides what is behind it
    style.WindowRounding = 6.0f;
    style.FrameRounding = 4.0f;
    style.FramePadding = ImVec2(10.0f, 6.0f);
    style.ItemSpacing = ImVec2(8.0f, 8.0f);
    const bool ok = ImGui_ImplOpenGL3_Init("#version 450");
    ImGui::SetCurrentContext(previous);
    if (!ok) throw gl::GlError("ImGui_ImplOpenGL3_Init(\"#version 450\") failed");
}

MenuPanel::~MenuPanel() {
    ContextScope scope(imgui_);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(imgui_);
}

// ---- the ImGui frame --------------------------------------------------------------------------

std::vector<Action> MenuPanel::build(Menu& menu, const PointerInput& pointer, int display_w, int display_h,
                                     float dt_s) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(display_w), float(display_h));
    io.DeltaTime = dt_s > 0.0f ? dt_s : 1.0f / 60.0f;
    io.MousePos = pointer.hovering ? ImVec2(pointer.pixel.x, pointer.pixel.y) : ImVec2(-FLT_MAX, -FLT_MAX);
    io.MouseDown[0] = pointer.down;
    io.MouseWheel = pointer.wheel;

    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();

    const bool active = menu.state() == MenuState::kActive;
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
    // Inactive: the panel's width, as tall as its rows; active: the whole panel. The height is
    // worked out here, not auto-fitted, because ImGui hides an auto-fitted window's first frame.
    float window_h = float(height_);
    if (!active) {
        const ImGuiStyle& style = ImGui::GetStyle();
        window_h =
            style.WindowPadding.y * 2.0f + ImGui::GetTextLineHeightWithSpacing() + style.ItemSpacing.y + 1.0f;
        for (const Element& e : menu.elements())
            window_h += ImGui::GetFrameHeightWithSpacing() +
                        (e.enabled ? 0.0f : ImGui::GetTextLineHeightWithSpacing());
        window_h = std::min(window_h - style.ItemSpacing.y, float(height_));
    }
    ImGui::SetNextWindowSize(ImVec2(float(width_), window_h));
    ImGui::Begin("##polyvox_menu", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
    ImGui::TextUnformatted(menu.title().c_str());
    ImGui::Separator();

    const std::vector<Element>& elements = menu.elements();
    const int focus = menu.focus();
    const bool focus_moved = focus != last_focus_ || menu.page() != last_page_;
    rects_.assign(elements.size(), glm::vec4(0.0f));
    int clicked = -1, dragged = -1;
    float dragged_value = 0.0f;
    for (int i = 0; i < int(elements.size()); ++i) {
        const Element& e = elements[size_t(i)];
        ImGui::PushID(i);
        if (!e.enabled) ImGui::BeginDisabled();
        const ImVec2 full(-FLT_MIN, 0.0f);
        switch (e.kind) {
            case ElementKind::kBack:
            case ElementKind::kButton:
            case ElementKind::kToggle:
            case ElementKind::kChoice:
                if (ImGui::Button(e.label.c_str(), full)) clicked = i;
                break;
            case ElementKind::kPage:
                if (e.colour.a > 0.0f) {
                    const float side = ImGui::GetFrameHeight();
                    ImGui::ColorButton("##swatch", to_imvec(e.colour), ImGuiColorEditFlags_NoTooltip,
                                       ImVec2(side, side));
                    ImGui::SameLine();
                }
                if (ImGui::Button(e.label.c_str(), full)) clicked = i;
                break;
            case ElementKind::kSlider: {
                float v = e.value;
                const std::string format = e.label + ": " + e.format;
                ImGui::SetNextItemWidth(-FLT_MIN);
                const ImGuiSliderFlags flags =
                    ImGuiSliderFlags_AlwaysClamp | (e.log_steps ? ImGuiSliderFlags_Logarithmic : 0);
                if (ImGui::SliderFloat("##slider", &v, e.min, e.max, format.c_str(), flags)) {
                    dragged = i;
                    dragged_value = v;
                }
                break;
            }
            case ElementKind::kSwatch:
                if (ImGui::ColorButton(e.label.c_str(), to_imvec(e.colour), 0,
                                       ImVec2(-FLT_MIN, ImGui::GetFrameHeight())))
                    clicked = i;
                break;
            case ElementKind::kBar:
                ImGui::ProgressBar(e.fraction, ImVec2(-FLT_MIN, 0.0f), e.label.c_str());
                break;
            case ElementKind::kText:
                ImGui::TextWrapped("%s", e.label.c_str());
                break;
        }
        const ImVec2 item_min = ImGui::GetItemRectMin(), item_max = ImGui::GetItemRectMax();
        rects_[size_t(i)] = glm::vec4(item_min.x, item_min.y, item_max.x, item_max.y);
        if (!e.enabled) {
            ImGui::EndDisabled();
            ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
            ImGui::TextWrapped("%s", e.note.c_str());
            ImGui::PopStyleColor();
        }
        if (i == focus) {
            // The trackpad's focus: a bright frame, kept in view.
            ImGui::GetWindowDrawList()->AddRect(ImVec2(item_min.x - 3, item_min.y - 3),
                                                ImVec2(item_max.x + 3, item_max.y + 3),
                                                IM_COL32(255, 205, 60, 255), 4.0f, 0, 3.0f);
            if (focus_moved) ImGui::SetScrollHereY(0.5f);
        }
        ImGui::PopID();
    }
    const auto window_rect = [] {
        const ImVec2 p = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
        return glm::vec4(p.x, p.y, p.x + size.x, p.y + size.y);
    };
    windows_.assign(1, window_rect());
    ImGui::End();

    if (!menu.toasts().empty()) {
        ImGui::SetNextWindowPos(ImVec2(0.0f, float(height_)), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
        ImGui::SetNextWindowSize(ImVec2(float(width_), 0.0f));
        ImGui::Begin("##polyvox_toasts", nullptr,
                     ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                         ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
                         ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_AlwaysAutoResize);
        for (const Toast& t : menu.toasts()) {
            const ImVec4 colour = t.severity == Severity::kError     ? ImVec4(1.0f, 0.45f, 0.40f, 1.0f)
                                  : t.severity == Severity::kWarning ? ImVec4(1.0f, 0.80f, 0.35f, 1.0f)
                                                                     : ImVec4(0.85f, 0.90f, 1.0f, 1.0f);
            ImGui::PushStyleColor(ImGuiCol_Text, colour);
            ImGui::TextWrapped("%s", t.text.c_str());
            ImGui::PopStyleColor();
        }
        windows_.push_back(window_rect());
        ImGui::End();
    }
    ImGui::Render();

    last_focus_ = focus;
    last_page_ = menu.page();
    // Act after drawing: acting rebuilds the menu's elements.
    std::vector<Action> actions;
    if (dragged >= 0) actions = menu.set_value(dragged, dragged_value);
    if (clicked >= 0) {
        std::vector<Action> more = menu.activate(clicked);
        actions.insert(actions.end(), more.begin(), more.end());
    }
    return actions;
}

// ---- texture ----------------------------------------------------------------------------------

std::vector<Action> MenuPanel::render_texture(Menu& menu, const PointerInput& pointer, float dt_s) {
    const uint64_t look = panel_look(menu, pointer);
    if (look != last_look_ || redraws_ == 0) {
        last_look_ = look;
        settle_ = kSettleFrames;
    } else if (settle_ == 0) {
        skipped_dt_s_ += std::max(dt_s, 0.0f);
        return {};
    }
    --settle_;
    ++redraws_;
    dt_s = std::max(dt_s, 0.0f) + skipped_dt_s_;
    skipped_dt_s_ = 0.0f;
    ContextScope scope(imgui_);
    GLint previous_fbo = 0, viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fbo);
    glGetIntegerv(GL_VIEWPORT, viewport);

    ImGui::GetIO().MouseDrawCursor = pointer.hovering;  // the laser's dot, drawn into the texture
    std::vector<Action> actions = build(menu, pointer, width_, height_, dt_s);

    const GLfloat clear[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    PV_CHECK_GL(glClearNamedFramebufferfv(fbo_.get(), GL_COLOR, 0, clear));
    PV_CHECK_GL(glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_.get()));
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    PV_CHECK_GL(glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous_fbo)));
    PV_CHECK_GL(glViewport(viewport[0], viewport[1], viewport[2], viewport[3]));
    PV_CHECK_GL(glGenerateTextureMipmap(colour_.get()));
    return actions;
}

bool MenuPanel::covers(glm::vec2 pixel) const {
    for (const glm::vec4& w : windows_)
        if (pixel.x >= w.x && pixel.y >= w.y && pixel.x < w.z && pixel.y < w.w) return true;
    return false;
}

std::vector<uint8_t> MenuPanel::read_texture() const {
    std::vector<uint8_t> pixels(size_t(width_) * size_t(height_) * 4);
    PV_CHECK_GL(glGetTextureImage(colour_.get(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(pixels.size()),
                                  pixels.data()));
    return pixels;
}

// ---- world quad -------------------------------------------------------------------------------

void MenuPanel::draw_in_world(const gl::EyeView& view, const PanelPose& pose) const {
    const gl::SavedDrawState saved("MenuPanel::draw_in_world");
    GLint texture = 0, active_texture = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active_texture);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);

    const glm::mat4 clip_from_panel = view.projection * view.view * pose.world_from_panel();
    glViewport(view.x, view.y, view.width, view.height);
    glUseProgram(quad_.get());
    glUniformMatrix4fv(clip_from_panel_, 1, GL_FALSE, &clip_from_panel[0][0]);
    glBindTextureUnit(0, colour_.get());
    glBindVertexArray(vao_.get());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    gl::check_gl("MenuPanel::draw_in_world", __FILE__, __LINE__);

    glBindTexture(GL_TEXTURE_2D, GLuint(texture));
    glActiveTexture(GLenum(active_texture));
    saved.restore();
}

// ---- screen -----------------------------------------------------------------------------------

std::vector<Action> MenuPanel::render_on_screen(Menu& menu, const PointerInput& mouse, int width, int height,
                                                float dt_s) {
    ContextScope scope(imgui_);
    GLint viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_VIEWPORT, viewport);
    ImGui::GetIO().MouseDrawCursor = false;  // the desktop has its own cursor
    std::vector<Action> actions = build(menu, mouse, width, height, dt_s);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    PV_CHECK_GL(glViewport(viewport[0], viewport[1], viewport[2], viewport[3]));
    return actions;
}

}  // namespace pv::ui
