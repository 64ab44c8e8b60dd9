#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <cstdint>
#include <vector>

#include "gl_fixture.h"

namespace pv::render::test {
namespace {

TEST_F(GlTest, ImGuiOpenGl3DrawsAWindowIntoAnFbo) {
    constexpr int kW = 256, kH = 160;
    IMGUI_CHECKVERSION();
    ImGuiContext* context = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // tests must not write imgui.ini into the cwd
    io.DisplaySize = ImVec2(kW, kH);
    io.DeltaTime = 1.0f / 60.0f;
    ASSERT_TRUE(ImGui_ImplOpenGL3_Init("#version 450"));

    Fbo fbo(kW, kH);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const std::vector<uint8_t> before = fbo.read_rgba();

    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(8, 8));
    ImGui::SetNextWindowSize(ImVec2(200, 100));
    ImGui::Begin("PolyVox");
    ImGui::Button("Paint");
    ImGui::End();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    const std::vector<uint8_t> after = fbo.read_rgba();

    size_t changed = 0;
    for (size_t i = 0; i < after.size(); i += 4) {
        if (after[i] != before[i] || after[i + 1] != before[i + 1] || after[i + 2] != before[i + 2])
            ++changed;
    }
    // The 200x100 window background alone covers far more than this.
    EXPECT_GT(changed, 5000u);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(context);
}

}  // namespace
}  // namespace pv::render::test
