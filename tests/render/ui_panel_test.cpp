// The menu panel on llvmpipe: ImGui draws the menu into the panel texture at its fixed size, a laser
// click on a drawn row acts on the model, the desktop path draws on screen, and the panel quad in
// the world takes part in the depth test with painted SVOs (in front: it hides them; behind: hidden).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "gl_fixture.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/gl/png_writer.h"
#include "polyvox/ui/menu_panel.h"
#include "render_fixture.h"

namespace pv::ui {
namespace {

using render::test::GlTest;
using render::test::GpuImage;
using render::test::RenderTest;

MenuContext context() {
    MenuContext c;
    c.tools = {"add", "paint", "remove", "smooth"};
    c.tool = "add";
    return c;
}

// PV_SAVE_RENDERS=1 writes the images next to the test binary, for a person to look at.
void save(const std::string& name, int w, int h, const std::vector<uint8_t>& rgba) {
    if (std::getenv("PV_SAVE_RENDERS") == nullptr) return;
    const std::string dir = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
    gl::write_png_rgba8(dir + "/" + name + ".png", w, h, rgba, true);
}

size_t opaque_pixels(const std::vector<uint8_t>& rgba) {
    size_t n = 0;
    for (size_t i = 3; i < rgba.size(); i += 4) n += rgba[i] > 0;
    return n;
}

TEST_F(GlTest, UiPanelTextureHasTheMenuAtItsFixedSize) {
    MenuPanel panel;
    EXPECT_EQ(panel.width(), kPanelPixelsX);
    EXPECT_EQ(panel.height(), kPanelPixelsY);
    GLint w = 0, h = 0;
    glGetTextureLevelParameteriv(panel.texture(), 0, GL_TEXTURE_WIDTH, &w);
    glGetTextureLevelParameteriv(panel.texture(), 0, GL_TEXTURE_HEIGHT, &h);
    EXPECT_EQ(w, 512);
    EXPECT_EQ(h, 640);

    Menu menu;
    menu.set_context(context());
    panel.render_texture(menu, {}, 1.0f / 60.0f);
    const std::vector<uint8_t> inactive = panel.read_texture();
    save("ui_panel_inactive", 512, 640, inactive);
    ASSERT_EQ(inactive.size(), size_t(512 * 640 * 4));
    const size_t total = size_t(512 * 640);
    const size_t small = opaque_pixels(inactive);
    EXPECT_GT(small, total / 20) << "the inactive panel shows its three rows";
    EXPECT_LT(small, total / 2) << "and is small";
    ASSERT_EQ(panel.element_rects().size(), 3u);
    for (const glm::vec4& r : panel.element_rects()) {
        EXPECT_GT(r.z - r.x, 400.0f) << "rows span the panel";
        EXPECT_GT(r.w - r.y, 20.0f);
        EXPECT_LT(r.w, 640.0f);
    }

    menu.navigate(NavEvent::kPress);
    panel.render_texture(menu, {}, 1.0f / 60.0f);
    const std::vector<uint8_t> active = panel.read_texture();
    save("ui_panel_active", 512, 640, active);
    EXPECT_GT(opaque_pixels(active), total * 95 / 100) << "the open menu fills the panel";
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlTest, UiPanelCoversOnlyWhereItDrewSoALaserPassesThroughTheRest) {
    MenuPanel panel;
    Menu menu;
    menu.set_context(context());
    for (int open = 0; open < 2; ++open) {
        if (open) menu.open();
        panel.render_texture(menu, {}, 1.0f / 60.0f);
        const std::vector<uint8_t> rgba = panel.read_texture();  // bottom-up rows
        // Down the middle of the panel: covered exactly where the texture is not transparent
        // (one step of slack at the window's edge).
        int mismatches = 0, covered = 0;
        for (int y = 1; y < 640; y += 8) {
            const uint8_t alpha = rgba[(size_t(639 - y) * 512 + 256) * 4 + 3];
            const bool drawn = panel.covers({256.0f, float(y)});
            mismatches += drawn != (alpha > 0);
            covered += drawn;
        }
        EXPECT_LE(mismatches, 1) << (open ? "open" : "inactive");
        if (open)
            EXPECT_GT(covered, 70) << "the open menu covers the panel";
        else
            EXPECT_LT(covered, 40) << "the inactive menu covers its few rows only";
    }
}

// The headset draws the panel every frame; its texture is drawn again only while what it shows
// changes (and kSettleFrames frames after), so a closed menu costs nothing per frame.
TEST_F(GlTest, UiPanelIsDrawnAgainOnlyWhenWhatItShowsChanges) {
    MenuPanel panel;
    Menu menu;
    menu.set_context(context());
    const float dt = 1.0f / 90.0f;
    const auto frames = [&](int n, PointerInput pointer = {}) {
        for (int i = 0; i < n; ++i) {
            menu.tick(dt);
            panel.render_texture(menu, pointer, dt);
        }
    };
    frames(20);
    EXPECT_EQ(panel.redraws(), uint64_t(MenuPanel::kSettleFrames)) << "the closed menu settled, then stopped";
    const size_t total = size_t(512 * 640);
    EXPECT_LT(opaque_pixels(panel.read_texture()), total / 2) << "the texture still shows the closed menu";

    menu.open();
    frames(1);
    EXPECT_EQ(panel.redraws(), uint64_t(MenuPanel::kSettleFrames) + 1) << "opening draws at once";
    EXPECT_GT(opaque_pixels(panel.read_texture()), total * 95 / 100) << "and the texture shows it open";
    frames(20);
    EXPECT_EQ(panel.redraws(), uint64_t(2 * MenuPanel::kSettleFrames));

    // A toast draws once it appears, not while its time runs down.
    menu.toast(Severity::kInfo, "saved", 5.0f);
    frames(20);
    EXPECT_EQ(panel.redraws(), uint64_t(3 * MenuPanel::kSettleFrames));

    // A laser moving over the panel draws every frame (ImGui's hover and the pointer's dot).
    const glm::vec4 row = panel.element_rects().at(1);
    for (int i = 0; i < 10; ++i)
        frames(1, PointerInput{true, {row.x + 10.0f + float(i), (row.y + row.w) / 2}, false, 0.0f});
    EXPECT_EQ(panel.redraws(), uint64_t(3 * MenuPanel::kSettleFrames + 10));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlTest, UiLaserClickOnARowActsOnTheMenu) {
    MenuPanel panel;
    Menu menu;
    menu.set_context(context());
    panel.render_texture(menu, {}, 1.0f / 60.0f);
    const glm::vec4 open = panel.element_rects()[0];  // "Open menu"
    const glm::vec2 at((open.x + open.z) / 2, (open.y + open.w) / 2);

    // Hover, press, release: ImGui clicks on release over the same row.
    std::vector<Action> actions;
    for (bool down : {false, true, false}) {
        std::vector<Action> a = panel.render_texture(menu, PointerInput{true, at, down, 0.0f}, 1.0f / 60.0f);
        actions.insert(actions.end(), a.begin(), a.end());
    }
    EXPECT_TRUE(actions.empty());
    EXPECT_EQ(menu.state(), MenuState::kActive) << "the laser opened the menu";

    // On the top page, click "Rotation lock" (row 1): a SetRotationLock comes back.
    panel.render_texture(menu, {}, 1.0f / 60.0f);
    const glm::vec4 lock = panel.element_rects()[1];
    const glm::vec2 at_lock((lock.x + lock.z) / 2, (lock.y + lock.w) / 2);
    actions.clear();
    for (bool down : {false, true, false}) {
        std::vector<Action> a =
            panel.render_texture(menu, PointerInput{true, at_lock, down, 0.0f}, 1.0f / 60.0f);
        actions.insert(actions.end(), a.begin(), a.end());
    }
    ASSERT_EQ(actions.size(), 1u);
    ASSERT_TRUE(std::holds_alternative<action::SetRotationLock>(actions[0])) << describe(actions[0]);
    EXPECT_TRUE(std::get<action::SetRotationLock>(actions[0]).on);

    // A press that starts off the panel and is released over a row is not a click.
    actions.clear();
    for (PointerInput p : {PointerInput{false, {}, true, 0.0f}, PointerInput{true, at_lock, true, 0.0f},
                           PointerInput{true, at_lock, false, 0.0f}}) {
        std::vector<Action> a = panel.render_texture(menu, p, 1.0f / 60.0f);
        actions.insert(actions.end(), a.begin(), a.end());
    }
    EXPECT_TRUE(actions.empty());
}

TEST_F(GlTest, UiEveryPageDrawsEveryRow) {
    MenuPanel panel;
    Menu menu;
    MenuContext c = context();
    c.layers = {{LayerId{3}, "base", true, 0.005f, 10}};
    c.memory.capacity_bytes = 64u << 20;
    c.memory.used_bytes = 40u << 20;
    c.memory.level = MemoryLevel::kLow;
    menu.set_context(c);
    menu.remember_colour({0.2f, 0.8f, 0.3f, 1.0f});
    menu.toast(Severity::kWarning, "Memory low: growing the Data Buffer");
    menu.navigate(NavEvent::kPress);
    const std::vector<Element> top = menu.elements();
    for (size_t i = 0; i < top.size(); ++i) {
        if (top[i].kind != ElementKind::kPage) continue;
        Menu m = menu;
        m.activate(int(i));
        panel.render_texture(m, {}, 1.0f / 60.0f);
        ASSERT_EQ(panel.element_rects().size(), m.elements().size()) << to_string(m.page());
        for (size_t k = 0; k < m.elements().size(); ++k) {
            const glm::vec4 r = panel.element_rects()[k];
            EXPECT_GT(r.z - r.x, 20.0f) << m.elements()[k].key;
            EXPECT_GT(r.w - r.y, 10.0f) << m.elements()[k].key;
            EXPECT_LE(r.z, float(kPanelPixelsX)) << m.elements()[k].key;
        }
        save(std::string("ui_panel_") + to_string(m.page()), 512, 640, panel.read_texture());
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlTest, UiDesktopModeDrawsTheMenuOnScreen) {
    constexpr int kW = 640, kH = 700;
    MenuPanel panel;
    Menu menu;
    menu.set_context(context());
    menu.navigate(NavEvent::kPress);
    render::test::Fbo fbo(kW, kH);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    panel.render_on_screen(menu, {}, kW, kH, 1.0f / 60.0f);
    const std::vector<uint8_t> rgba = fbo.read_rgba();
    size_t inside = 0, outside = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const bool lit = rgba[(size_t(y) * kW + size_t(x)) * 4 + 3] > 0;
            // Rows are bottom-up: the panel is the top-left 512 x 640.
            const bool in_panel = x < kPanelPixelsX && y >= kH - kPanelPixelsY;
            (in_panel ? inside : outside) += lit;
        }
    EXPECT_GT(inside, size_t(kPanelPixelsX * kPanelPixelsY * 9 / 10));
    EXPECT_EQ(outside, 0u);
}

// ---- the panel in the world, against painted geometry ----------------------------------------

constexpr int kW = 96, kH = 64;

struct Shot {
    std::vector<uint8_t> rgba;
    std::vector<float> depth;
};

class UiPanelWorld : public RenderTest {
protected:
    Shot shoot(const render::View& view, const render::FrameDesc& frame, const PanelPose* pose) {
        gl::OffscreenTarget target(kW, kH);
        target.bind();
        renderer_->upload();
        renderer_->draw(view, frame);
        if (pose) panel_->draw_in_world(view, *pose);
        renderer_->end_frame();
        return {target.read_rgba(), target.read_depth()};
    }
    void SetUp() override {
        RenderTest::SetUp();
        panel_ = std::make_unique<MenuPanel>();
        menu_.set_context(context());
        menu_.navigate(NavEvent::kPress);  // open: the whole panel is opaque
        panel_->render_texture(menu_, {}, 1.0f / 60.0f);
    }
    void TearDown() override {
        panel_.reset();
        RenderTest::TearDown();
    }
    static size_t index(const render::View& view, glm::vec3 world) {
        const glm::vec4 clip = view.projection * view.view * glm::vec4(world, 1.0f);
        const int x = int((clip.x / clip.w * 0.5f + 0.5f) * float(kW));
        const int y = int((clip.y / clip.w * 0.5f + 0.5f) * float(kH));
        return size_t(y) * kW + size_t(x);
    }

    std::unique_ptr<MenuPanel> panel_;
    Menu menu_;
};

TEST_F(UiPanelWorld, PanelInFrontOfThePaintingHidesItAndWritesDepth) {
    const render::Scene s = scene("sphere");  // a 0.9 m sphere centred at (0, 1, 0)
    const render::View view = render::look_at({0.0f, 1.0f, 2.0f}, {0.0f, 1.0f, 0.0f}, 0.9f, kW, kH);
    const render::FrameDesc frame = render::test::bare_frame(s);
    const Shot plain = shoot(view, frame, nullptr);

    PanelPose pose;  // 0.32 x 0.4 m, facing the camera, 0.8 m from it
    pose.centre = {0.0f, 1.0f, 1.2f};
    const Shot with = shoot(view, frame, &pose);
    save("ui_panel_in_front", kW, kH, with.rgba);

    const size_t c = index(view, pose.centre);
    EXPECT_GT(plain.rgba[c * 4 + 3], 200) << "the sphere is behind the panel's centre";
    EXPECT_NEAR(render::test::view_distance(view.projection, with.depth[c]), 0.8f, 0.01f)
        << "the panel's depth";
    EXPECT_LT(render::test::view_distance(view.projection, plain.depth[c]), 1.6f);
    int diff = 0;
    for (int k = 0; k < 3; ++k)
        diff += std::abs(int(with.rgba[c * 4 + size_t(k)]) - int(plain.rgba[c * 4 + size_t(k)]));
    EXPECT_GT(diff, 60) << "the panel, not the sphere, is seen";
    // Away from the panel the image is the plain one.
    const size_t corner = index(view, {0.9f, 0.45f, 0.0f});
    for (int k = 0; k < 4; ++k)
        EXPECT_EQ(with.rgba[corner * 4 + size_t(k)], plain.rgba[corner * 4 + size_t(k)]);
}

TEST_F(UiPanelWorld, PaintingInFrontOfThePanelHidesIt) {
    const render::Scene s = scene("sphere");
    const render::View view = render::look_at({0.0f, 1.0f, 2.0f}, {0.0f, 1.0f, 0.0f}, 0.9f, kW, kH);
    const render::FrameDesc frame = render::test::bare_frame(s);
    const Shot plain = shoot(view, frame, nullptr);

    PanelPose pose;  // 1.28 x 1.6 m through the sphere's centre plane: wider than the sphere
    pose.centre = {0.0f, 1.0f, 0.0f};
    pose.size = {1.28f, 1.6f};
    const Shot with = shoot(view, frame, &pose);
    save("ui_panel_behind", kW, kH, with.rgba);

    // At the sphere's centre the sphere's near surface (1.55 m) is in front of the panel (2 m).
    const size_t c = index(view, pose.centre);
    for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(int(with.rgba[c * 4 + size_t(k)]), int(plain.rgba[c * 4 + size_t(k)]), 1);
    EXPECT_NEAR(render::test::view_distance(view.projection, with.depth[c]), 1.55f, 0.05f);
    // Beside the sphere, inside the panel, the panel shows at its own depth.
    const size_t side = index(view, {0.58f, 1.0f, 0.0f});
    EXPECT_EQ(plain.rgba[side * 4 + 3], 0) << "nothing painted there";
    EXPECT_GT(with.rgba[side * 4 + 3], 200);
    EXPECT_NEAR(render::test::view_distance(view.projection, with.depth[side]), 2.0f, 0.02f);
    // Count: the panel covers pixels around the sphere, none inside its silhouette changed.
    size_t panel_only = 0, sphere_changed = 0;
    for (size_t i = 0; i < size_t(kW * kH); ++i) {
        const bool sphere = plain.rgba[i * 4 + 3] > 250;
        if (!sphere && with.rgba[i * 4 + 3] > 200) ++panel_only;
        if (sphere && std::abs(int(with.rgba[i * 4]) - int(plain.rgba[i * 4])) > 2) ++sphere_changed;
    }
    EXPECT_GT(panel_only, size_t(200));
    EXPECT_EQ(sphere_changed, 0u);
}

}  // namespace
}  // namespace pv::ui
