// menu_panel.h — the thin Dear ImGui layer over the menu model: draws a Menu with ImGui into a
// fixed-size texture (kPanelPixelsX x kPanelPixelsY), then that texture as a quad in the world for
// each eye, with depth test and depth write, so painting in front of the panel hides it. In desktop
// mode the same menu is drawn straight into the bound framebuffer.
//
// Needs a current GL 4.5 core context (HeadlessGl or WindowGl, glad loaded). Owns its own ImGui
// context, so it does not disturb any other ImGui use; the context that was current is restored.
//
// Per frame (VR):
//     auto actions = panel.render_texture(menu, laser_pointer(pose, hand, trigger), dt);
//     for each eye: renderer.draw(view, frame); panel.draw_in_world(view, pose);
// Per frame (desktop), after the scene:
//     auto actions = panel.render_on_screen(menu, mouse, width, height, dt);
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "polyvox/gl/eye_view.h"
#include "polyvox/gl/gl_handle.h"
#include "polyvox/ui/menu.h"
#include "polyvox/ui/placement.h"

struct ImGuiContext;

namespace pv::ui {

struct MenuPanelDesc {
    int width = 0;          // 0: kPanelPixelsX
    int height = 0;         // 0: kPanelPixelsY
    float font_pixels = 0;  // 0: 20 (readable at 0.6 m on a 0.32 m wide panel)
};

class MenuPanel {
public:
    // Throws gl::GlError without a current GL 4.5 core context, BuildError when the
    // quad's shader does not build.
    explicit MenuPanel(const MenuPanelDesc& desc = {});
    ~MenuPanel();
    MenuPanel(const MenuPanel&) = delete;
    MenuPanel& operator=(const MenuPanel&) = delete;

    // Draws `menu` into the panel texture (cleared to transparent) with `pointer` as ImGui's mouse,
    // and returns what clicks and drags asked for (the menu's own navigate() covers the trackpad).
    // Leaves the framebuffer binding and viewport as they were. When nothing the panel shows has
    // changed (the menu's page, focus, elements and toasts, and the pointer) for kSettleFrames
    // frames, the texture is kept as it is and nothing is drawn: a closed menu in the headset
    // costs nothing per frame. `redraws()` counts the frames that did draw.
    std::vector<Action> render_texture(Menu& menu, const PointerInput& pointer, float dt_s);
    static constexpr int kSettleFrames = 3;  // ImGui settles (scrolling, sizes) a frame or two late
    uint64_t redraws() const { return redraws_; }

    // Draws the texture as the panel at `pose` into the bound framebuffer's `view` viewport: depth
    // test LESS and depth write on, premultiplied blending; fully transparent texels are discarded
    // (no depth), and the back face shows as a dark plate. Restores the GL state it changes.
    void draw_in_world(const gl::EyeView& view, const PanelPose& pose) const;

    // Desktop mode: draws the menu into the bound framebuffer (width x height pixels, the mouse in
    // its pixels, y down) in a panel-sized window at the top-left.
    std::vector<Action> render_on_screen(Menu& menu, const PointerInput& mouse, int width, int height,
                                         float dt_s);

    GLuint texture() const { return colour_.get(); }
    int width() const { return width_; }
    int height() const { return height_; }
    // Where the last frame drew each of menu.elements(): (min x, min y, max x, max y) in panel pixels,
    // y down (what a laser must hit to click it; for haptics on hover and for tests).
    const std::vector<glm::vec4>& element_rects() const { return rects_; }
    // Whether the last frame drew anything at this panel pixel (y down): its windows (the menu,
    // the messages). Where it did not, the quad is transparent and a laser passes through it,
    // so the trigger there paints instead of clicking.
    bool covers(glm::vec2 pixel) const;
    // The texture's pixels, bottom-up rows, premultiplied RGBA8 (tests and debugging).
    std::vector<uint8_t> read_texture() const;

private:
    std::vector<Action> build(Menu& menu, const PointerInput& pointer, int display_w, int display_h,
                              float dt_s);

    int width_, height_;
    ImGuiContext* imgui_ = nullptr;
    gl::GlTexture colour_;
    gl::GlFramebuffer fbo_;
    gl::GlProgram quad_;
    gl::GlVertexArray vao_;
    GLint clip_from_panel_ = -1;
    std::vector<glm::vec4> rects_;
    std::vector<glm::vec4> windows_;  // the last frame's window rectangles, like rects_
    int last_focus_ = -1;
    Page last_page_ = Page::kInactive;
    uint64_t last_look_ = 0;  // panel_look() of the last frame drawn
    int settle_ = 0;          // frames still to draw after the look last changed
    float skipped_dt_s_ = 0.0f;
    uint64_t redraws_ = 0;
};

}  // namespace pv::ui
