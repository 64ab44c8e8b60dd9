// The painting session headless: strokes through the menu-aware frame, the menu's actions
// carried out (brush, layers, undo), save and the recovery file on exit.
#include <gtest/gtest.h>

#include <filesystem>

#include "polyvox/gl/headless_gl.h"
#include "polyvox/interchange/session.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "support/test_runtime.h"

namespace pv::interchange {
namespace {

namespace fs = std::filesystem;

struct Documents {
    fs::path dir = fs::temp_directory_path() / ("polyvox_session_" + std::to_string(::getpid()));
    Documents() { fs::remove_all(dir); }
    ~Documents() { fs::remove_all(dir); }
};

input::InputFrame input(glm::vec3 tip, float trigger, int64_t t) {
    input::InputFrame f;
    f.focused = true;
    f.time_ns = t;
    f.head_valid = true;
    f.head.position = {0, 1.6f, 0.4f};
    input::HandInput& h = f.hand(input::Hand::kRight);
    h.aim_valid = h.grip_valid = true;
    h.aim.position = h.grip.position = tip + glm::vec3(0, 0, 0.06f);
    h.trigger = trigger;
    return f;
}

PaintingSessionDesc desc(const fs::path& dir, double autosave_s, bool recover = false) {
    PaintingSessionDesc d;
    d.documents = dir;
    d.settings_path = dir / "settings.json";
    d.autosave_s = autosave_s;
    d.recover = recover;
    return d;
}

size_t voxels(PaintingSession& s) {
    const VoxelStateSnapshot snap = s.engine().state().snapshot();
    size_t n = 0;
    for (const Layer& l : s.engine().layers())
        n += leaf_voxels(snap, s.engine().state().root(l.svo), s.engine().state().depth(l.svo)).size();
    return n;
}

TEST(PaintingSession, PaintsUndoesAndKeepsARecoveryFile) {
    gl::HeadlessGl gl;
    Documents docs;
    {
        PaintingSession session(desc(docs.dir, 0.0));
        ASSERT_EQ(session.engine().layers().size(), 1u) << "an empty canvas to start";
        int64_t t = 0;
        for (int f = 0; f < 8; ++f, t += 11'000'000) {
            const FrameReport r =
                session.frame(input({-0.1f + 0.03f * float(f), 1.0f, -0.6f}, 1.0f, t), 0.011f);
            EXPECT_TRUE(r.errors.empty()) << r.errors.front();
        }
        session.frame(input({0.15f, 1.0f, -0.6f}, 0.0f, t), 0.011f);  // release: the stroke ends
        const size_t painted = voxels(session);
        EXPECT_GT(painted, 100u);
        render::FrameDesc scene = session.scene();
        EXPECT_EQ(scene.svos.size(), 1u);
        EXPECT_EQ(scene.brushes.size(), 1u) << "the brush preview at the painting hand";

        // Undo through the engine, as the menu's Edit page does.
        ASSERT_TRUE(session.engine().run(Undo{}).ok);
        EXPECT_EQ(voxels(session), 0u);
        ASSERT_TRUE(session.engine().run(Redo{}).ok);
        EXPECT_EQ(voxels(session), painted);
        EXPECT_FALSE(fs::exists(session.recovery_path()));
    }
    // Leaving wrote the recovery file; the next start says so, and --recover restores it.
    ASSERT_TRUE(fs::exists(docs.dir / "recovery.pvox"));
    PaintingSession again(desc(docs.dir, 0.0));
    EXPECT_TRUE(again.recovery_newer_than_save());
    EXPECT_EQ(voxels(again), 0u);
    PaintingSession recovered(desc(docs.dir, 0.0, true));
    EXPECT_GT(voxels(recovered), 100u);
    PV_EXPECT_VALID(recovered.engine().state());
}

TEST(PaintingSession, AutosavesWhileThePaintingChanges) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.05));
    int64_t t = 0;
    for (int f = 0; f < 4; ++f, t += 30'000'000)
        session.frame(input({0.03f * float(f), 1.0f, -0.6f}, f < 3 ? 1.0f : 0.0f, t), 0.03f);
    EXPECT_TRUE(fs::exists(session.recovery_path())) << "autosave after 50 ms of changes";
}

}  // namespace
}  // namespace pv::interchange
