// The panel quad in the world lands where a pinhole camera puts it (issue 18, "labels drift"):
// the top and bottom edges of every button row in the panel's texture, and the panel's own top
// and bottom, are found in the image MenuPanel::draw_in_world drew at the pixel that an analytic
// projection of the panel's rectangle predicts (within 1.5 px), from the first row to the last;
// and every pixel shows the texel its ray hits, so the labels sit on their buttons. Seen head-on,
// and off to the lower left of a wide view, as the headset simulator shows the panel.
//
// The oracle is written here from the pose's centre, axes and size in metres and the camera's
// position, axes and field of view (placement.h: panel x right, y up, texture pixel (0, 0) at the
// top-left). It uses neither PanelPose::world_from_panel nor intersect_panel.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gl_fixture.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/ui/menu_panel.h"

namespace pv::ui {
namespace {

using render::test::GlTest;

struct Camera {
    glm::vec3 eye{0.0f}, forward{0.0f, 0.0f, -1.0f}, up{0.0f, 1.0f, 0.0f};
    float fovy = 1.0f;  // radians
    int width = 0, height = 0;

    glm::vec3 right() const { return glm::normalize(glm::cross(forward, up)); }
    glm::vec3 true_up() const { return glm::cross(right(), glm::normalize(forward)); }
    float focal_pixels() const { return 0.5f * float(height) / std::tan(0.5f * fovy); }

    // What the code under test is given.
    gl::EyeView eye_view() const {
        gl::EyeView v;
        v.view = glm::lookAt(eye, eye + forward, up);
        v.projection = glm::perspective(fovy, float(width) / float(height), 0.05f, 100.0f);
        v.width = width;
        v.height = height;
        return v;
    }
    // Pinhole projection: window pixels, x right, y DOWN from the top-left corner.
    glm::vec2 project(glm::vec3 p) const {
        const glm::vec3 d = p - eye;
        const float z = glm::dot(d, glm::normalize(forward));
        const float f = focal_pixels();
        return {0.5f * float(width) + f * glm::dot(d, right()) / z,
                0.5f * float(height) - f * glm::dot(d, true_up()) / z};
    }
    // The ray through a pixel's centre (x right, y down).
    glm::vec3 ray(int x, int y) const {
        const float f = focal_pixels();
        return glm::normalize(forward) + right() * ((float(x) + 0.5f - 0.5f * float(width)) / f) -
               true_up() * ((float(y) + 0.5f - 0.5f * float(height)) / f);
    }
};

// The panel's rectangle from its pose, as placement.h defines it.
struct PanelRect {
    glm::vec3 centre, x_axis, y_axis, normal;
    glm::vec2 size;
    explicit PanelRect(const PanelPose& p)
        : centre(p.centre),
          x_axis(p.orientation * glm::vec3(1, 0, 0)),
          y_axis(p.orientation * glm::vec3(0, 1, 0)),
          normal(p.orientation * glm::vec3(0, 0, 1)),
          size(p.size) {}
    // (u, v) in [0, 1]^2 of the texture, v down from the top.
    glm::vec3 at(float u, float v) const {
        return centre + x_axis * ((u - 0.5f) * size.x) + y_axis * ((0.5f - v) * size.y);
    }
    std::optional<glm::vec2> uv_of_ray(glm::vec3 origin, glm::vec3 dir) const {
        const float t = glm::dot(centre - origin, normal) / glm::dot(dir, normal);
        if (!(t > 0.0f)) return std::nullopt;
        const glm::vec3 local = origin + t * dir - centre;
        return glm::vec2(glm::dot(local, x_axis) / size.x + 0.5f, 0.5f - glm::dot(local, y_axis) / size.y);
    }
};

// An RGBA8 image, rows bottom-up as GL returns them, read by (x, y down).
struct Image {
    int width, height;
    std::vector<uint8_t> rgba;
    const uint8_t* at(int x, int y_down) const {
        return &rgba[(size_t(height - 1 - y_down) * size_t(width) + size_t(x)) * 4];
    }
};

// A button's blue against the window's grey, at half the contrast (so a filtered edge counts
// where it is half way).
bool is_button(const uint8_t* p) { return int(p[2]) - int(p[0]) > 37; }
bool is_text(const uint8_t* p) { return p[0] > 150 && p[1] > 150 && p[2] > 150; }

struct Edge {
    float v;      // texture v (0 top, 1 bottom) of the boundary
    bool starts;  // going down: a button row starts (else it ends)
};

// The button rows' edges down the texture column at u.
std::vector<Edge> texture_edges(const Image& tex, float u) {
    std::vector<Edge> edges;
    const int x = int(u * float(tex.width));
    for (int y = 1; y < tex.height; ++y) {
        const bool above = is_button(tex.at(x, y - 1)), here = is_button(tex.at(x, y));
        if (above != here) edges.push_back({float(y) / float(tex.height), here});
    }
    return edges;
}

// Where, down the image column `col`, a transition of the given kind lies nearest to `y`
// (the boundary between pixel rows j - 1 and j is at j); nullopt when none within 6 px.
template <class Classify>
std::optional<float> nearest_transition(const Image& img, int col, float y, bool starts, Classify classify) {
    std::optional<float> best;
    const int lo = std::max(1, int(std::floor(y)) - 6), hi = std::min(img.height - 1, int(std::ceil(y)) + 6);
    for (int j = lo; j <= hi; ++j) {
        const bool above = classify(img.at(col, j - 1)), here = classify(img.at(col, j));
        if (above == here || here != starts) continue;
        if (!best || std::fabs(float(j) - y) < std::fabs(*best - y)) best = float(j);
    }
    return best;
}

// Where the projected panel line v = const crosses the centre of image column `col`.
float projected_row_y(const Camera& cam, const PanelRect& rect, float v, int col) {
    const glm::vec2 a = cam.project(rect.at(0.0f, v)), b = cam.project(rect.at(1.0f, v));
    return a.y + (float(col) + 0.5f - a.x) * (b.y - a.y) / (b.x - a.x);
}

class UiPanelProjection : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        panel_ = std::make_unique<MenuPanel>();
        MenuContext c;
        c.tools = {"add", "paint", "remove", "smooth"};
        c.tool = "add";
        menu_.set_context(c);
        menu_.navigate(NavEvent::kPress);  // open: rows down most of the panel
        panel_->render_texture(menu_, {}, 1.0f / 60.0f);
        texture_ = Image{panel_->width(), panel_->height(), panel_->read_texture()};
    }
    void TearDown() override {
        panel_.reset();
        GlTest::TearDown();
    }

    Image draw(const Camera& cam, const PanelPose& pose) const {
        gl::OffscreenTarget target(cam.width, cam.height);
        target.bind();
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        panel_->draw_in_world(cam.eye_view(), pose);
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        return Image{cam.width, cam.height, target.read_rgba()};
    }

    // Every row edge of the texture, at two columns clear of the labels, is found in the image where
    // the projection puts it; so are the panel's top (v = 0) and bottom (v = 1).
    void expect_edges_where_projected(const Camera& cam, const PanelPose& pose, const Image& img,
                                      const std::string& what) const {
        const PanelRect rect(pose);
        for (float u : {0.15f, 0.85f}) {
            const std::vector<Edge> edges = texture_edges(texture_, u);
            ASSERT_GE(edges.size(), 16u) << "the open menu's rows down the texture column at u = " << u;
            EXPECT_LT(edges.front().v, 0.1f) << "a row at the panel's top";
            EXPECT_GT(edges.back().v, 0.7f) << "and one far down the panel";
            for (const Edge& e : edges) {
                const int col = int(std::floor(cam.project(rect.at(u, e.v)).x));
                const float y = projected_row_y(cam, rect, e.v, col);
                const std::optional<float> found = nearest_transition(img, col, y, e.starts, is_button);
                ASSERT_TRUE(found.has_value()) << what << ": no row edge near the projected y " << y
                                               << " in column " << col << " (texture v " << e.v << ")";
                EXPECT_NEAR(*found, y, 1.5f) << what << ": the row edge at texture v " << e.v << " (u " << u
                                             << ", texel row " << e.v * float(texture_.height) << ")";
            }
            const auto covered = [](const uint8_t* p) { return p[3] > 127; };
            for (float v : {0.0f, 1.0f}) {
                const int col = int(std::floor(cam.project(rect.at(u, v)).x));
                const float y = projected_row_y(cam, rect, v, col);
                ASSERT_GT(y, 2.0f) << what << ": the panel's edge is inside the image";
                ASSERT_LT(y, float(img.height) - 2.0f) << what;
                const std::optional<float> found = nearest_transition(img, col, y, v == 0.0f, covered);
                ASSERT_TRUE(found.has_value())
                    << what << ": no panel edge near y " << y << " (v " << v << ")";
                EXPECT_NEAR(*found, y, 1.5f)
                    << what << (v == 0.0f ? ": the panel's top" : ": the panel's bottom");
            }
        }
    }

    // Each pixel on the panel shows the texel its ray hits, and each texel of a label is drawn
    // within a pixel of where its ray says.
    void expect_pixels_show_the_texels_their_rays_hit(const Camera& cam, const PanelPose& pose,
                                                      const Image& img, const std::string& what) const {
        const PanelRect rect(pose);
        size_t on_panel = 0, same = 0, text = 0, text_found = 0;
        for (int y = 1; y + 1 < img.height; ++y)
            for (int x = 1; x + 1 < img.width; ++x) {
                const std::optional<glm::vec2> uv = rect.uv_of_ray(cam.eye, cam.ray(x, y));
                if (!uv || uv->x < 0.01f || uv->x > 0.99f || uv->y < 0.01f || uv->y > 0.99f) continue;
                const uint8_t* want =
                    texture_.at(int(uv->x * float(texture_.width)), int(uv->y * float(texture_.height)));
                const uint8_t* got = img.at(x, y);
                ++on_panel;
                int diff = 0;
                for (int k = 0; k < 3; ++k) diff += std::abs(int(want[k]) - int(got[k]));
                same += diff <= 96;
                if (!is_text(want)) continue;
                ++text;
                bool near = false;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) near = near || is_text(img.at(x + dx, y + dy));
                text_found += near;
            }
        ASSERT_GT(on_panel, size_t(50000)) << what;
        ASSERT_GT(text, size_t(500)) << what << ": the labels' pixels";
        EXPECT_GT(double(same) / double(on_panel), 0.95) << what << ": " << same << " of " << on_panel;
        EXPECT_GT(double(text_found) / double(text), 0.9)
            << what << ": label pixels where their rays say, " << text_found << " of " << text;
    }

    std::unique_ptr<MenuPanel> panel_;
    Menu menu_;
    Image texture_{0, 0, {}};
};

TEST_F(UiPanelProjection, HeadOnTheRowsAndLabelsLandWhereTheProjectionPutsThem) {
    PanelPose pose;  // 0.32 x 0.4 m, turned 0.4 rad about +y, seen along its normal from 0.65 m
    pose.centre = {0.05f, 1.2f, -0.3f};
    pose.orientation = glm::angleAxis(0.4f, glm::vec3(0, 1, 0));
    const PanelRect rect(pose);
    Camera cam;
    cam.eye = pose.centre + rect.normal * 0.65f;
    cam.forward = -rect.normal;
    cam.fovy = glm::radians(40.0f);
    cam.width = 560;
    cam.height = 640;  // the panel about 545 px tall: near the texture's own 640
    const Image img = draw(cam, pose);
    expect_edges_where_projected(cam, pose, img, "head-on");
    expect_pixels_show_the_texels_their_rays_hit(cam, pose, img, "head-on");
}

TEST_F(UiPanelProjection, OffToTheSideTheRowsAndLabelsLandWhereTheProjectionPutsThem) {
    // The simulator's view: the head looks down -z with a 1 rad field of view, and the panel sits
    // 0.6 m away towards the lower left (the default direction, settings.h), facing the head. Its
    // rows converge on a vanishing point right of the image, so they slope, more so further down.
    PanelPose pose;
    pose.centre = glm::normalize(glm::vec3(-0.35f, -0.25f, -1.0f)) * 0.6f;
    const glm::vec3 z = glm::normalize(-pose.centre);
    const glm::vec3 x = glm::normalize(glm::cross(glm::vec3(0, 1, 0), z));
    pose.orientation = glm::quat_cast(glm::mat3(x, glm::cross(z, x), z));
    Camera cam;
    cam.forward = glm::normalize(glm::vec3(0.0f, -0.12f, -1.0f));  // a little down: the whole panel in view
    cam.fovy = 1.0f;
    cam.width = 1200;
    cam.height = 800;
    const Image img = draw(cam, pose);
    expect_edges_where_projected(cam, pose, img, "off to the side");
    expect_pixels_show_the_texels_their_rays_hit(cam, pose, img, "off to the side");
}

}  // namespace
}  // namespace pv::ui
