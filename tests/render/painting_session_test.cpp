// The painting session headless: strokes through the menu-aware frame, the menu's actions
// carried out (brush, layers, undo), save and the recovery file on exit.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "polyvox/gl/headless_gl.h"
#include "polyvox/gl/png_writer.h"
#include "polyvox/interchange/session.h"
#include "polyvox/ui/sketchbook.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "support/test_runtime.h"
#include "unit/gltf_validator.h"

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
    // Leaving wrote the recovery file; the next start keeps it aside and offers it, and
    // --recover restores it.
    ASSERT_TRUE(fs::exists(docs.dir / "recovery.pvox"));
    {
        PaintingSession again(desc(docs.dir, 0.0));
        EXPECT_FALSE(again.earlier_recovery().empty());
        EXPECT_EQ(voxels(again), 0u);
    }
    PaintingSession recovered(desc(docs.dir, 0.0, true));
    EXPECT_GT(voxels(recovered), 100u);
    PV_EXPECT_VALID(recovered.engine().state());
}

// Paints one short stroke along x at height 1 m; `release_still`: the release frame does not move.
int64_t paint_stroke(PaintingSession& session, int64_t t, float x0, bool release_still = false) {
    float x = x0;
    for (int f = 0; f < 5; ++f, t += 11'000'000, x += 0.02f) {
        const FrameReport r = session.frame(input({x, 1.0f, -0.6f}, 1.0f, t), 0.011f);
        EXPECT_TRUE(r.errors.empty()) << r.errors.front();
    }
    session.frame(input({release_still ? x - 0.02f : x, 1.0f, -0.6f}, 0.0f, t), 0.011f);
    return t + 11'000'000;
}

// Presses the menu's focused rows down to the answer `choice` of the question page it shows.
void answer(PaintingSession& session, int choice) {
    ui::Menu& m = session.menu();
    ASSERT_EQ(m.page(), ui::Page::kQuestion);
    int index = -1;
    for (size_t i = 0; i < m.elements().size(); ++i)
        if (m.elements()[i].control == ui::Control::kAnswer && int(m.elements()[i].arg) == choice)
            index = int(i);
    ASSERT_GE(index, 0);
    const std::vector<ui::Action> actions = m.activate(index);
    ASSERT_EQ(actions.size(), 1u);
    // The session carries out what the menu returns on its next frame; here, directly.
    session.frame_actions(actions);
}

TEST(PaintingSession, UndoOnAFreshCanvasKeepsTheCanvas) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    const CommandResult r = session.engine().run(Undo{});
    EXPECT_FALSE(r.ok) << "the starting canvas is not an undo step";
    EXPECT_EQ(session.engine().layers().size(), 1u);
}

TEST(PaintingSession, AutosaveRunsAfterAStrokeReleasedWithTheBrushStill) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.2));
    int64_t t = paint_stroke(session, 0, -0.1f, true);
    // Nothing happens for a second: the timer alone must save.
    for (int f = 0; f < 40; ++f, t += 30'000'000) session.frame(input({0, 1.0f, -0.6f}, 0.0f, t), 0.03f);
    ASSERT_TRUE(fs::exists(session.recovery_path()));
    EXPECT_FALSE(session.dirty());
    EXPECT_EQ(session.engine().history().undo_count(), 1u) << "the stroke is one closed undo step";
}

TEST(PaintingSession, AnEarlierRecoveryFileIsNeverOverwrittenAndCanBeRestored) {
    gl::HeadlessGl gl;
    Documents docs;
    size_t first = 0;
    {
        PaintingSession one(desc(docs.dir, 0.0));
        paint_stroke(one, 0, -0.1f);
        first = voxels(one);
    }  // leaving writes recovery.pvox
    PaintingSession two(desc(docs.dir, 0.05));
    ASSERT_FALSE(two.earlier_recovery().empty());
    EXPECT_TRUE(fs::exists(two.earlier_recovery()));
    ASSERT_TRUE(two.menu().question()) << "the menu offers the earlier painting";
    // Session two paints elsewhere and autosaves: the earlier file is untouched.
    int64_t t = paint_stroke(two, 0, 0.2f);
    for (int f = 0; f < 4; ++f, t += 30'000'000) two.frame(input({0, 1.0f, -0.6f}, 0.0f, t), 0.03f);
    ASSERT_TRUE(fs::exists(two.recovery_path()));
    ASSERT_TRUE(fs::exists(two.earlier_recovery()));
    answer(two, 0);  // restore
    EXPECT_EQ(voxels(two), first);
    EXPECT_TRUE(two.earlier_recovery().empty());
}

TEST(PaintingSession, QuitAndOpenAskWhenThereAreUnsavedChanges) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    EXPECT_TRUE(session.ask_to_quit()) << "nothing to lose: quit at once";
    paint_stroke(session, 0, -0.1f);
    EXPECT_FALSE(session.ask_to_quit());
    EXPECT_FALSE(session.quit_confirmed());
    answer(session, 2);  // cancel
    EXPECT_FALSE(session.quit_confirmed());
    EXPECT_GT(voxels(session), 0u);

    // Open asks too; "save, then open" keeps the painting in the file it opens.
    session.frame_actions({ui::action::Open{}});
    answer(session, 0);
    EXPECT_TRUE(fs::exists(session.scene_path()));
    EXPECT_FALSE(session.unsaved());
    EXPECT_GT(voxels(session), 0u);

    paint_stroke(session, 100'000'000, 0.2f);
    EXPECT_FALSE(session.ask_to_quit());
    answer(session, 0);  // save and quit
    EXPECT_TRUE(session.quit_confirmed());
    EXPECT_FALSE(session.unsaved());
}

TEST(PaintingSession, ADeviceErrorInACommandIsReportedAndTheSessionGoesOn) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    session.runtime().inject_launch_failures("te_leaf", 1, CL_OUT_OF_RESOURCES);
    const FrameReport r = session.frame(input({0, 1.0f, -0.6f}, 1.0f, 0), 0.011f);
    ASSERT_FALSE(r.errors.empty()) << "the failed launch is a failed command";
    EXPECT_NE(r.errors.front().find("CL_OUT_OF_RESOURCES"), std::string::npos) << r.errors.front();
    EXPECT_FALSE(r.damaged) << "the rollback worked";
    session.frame(input({0, 1.0f, -0.6f}, 0.0f, 11'000'000), 0.011f);
    EXPECT_EQ(voxels(session), 0u) << "the failed segment was rolled back";
    PV_EXPECT_VALID(session.engine().state());
    paint_stroke(session, 30'000'000, -0.1f);
    EXPECT_GT(voxels(session), 0u) << "painting goes on after the error";
}

TEST(PaintingSession, AFailedRollbackStopsPaintingAndSavesTheRecoveryFile) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    paint_stroke(session, 0, -0.3f);
    ASSERT_TRUE(session.save_recovery()) << "an autosave of the good painting";
    session.runtime().inject_launch_failures("te_leaf,journal_rollback", 2,
                                             CL_OUT_OF_RESOURCES);  // the rollback fails too
    const FrameReport r = session.frame(input({0, 1.0f, -0.6f}, 1.0f, 100'000'000), 0.011f);
    session.runtime().inject_launch_failures("", 0, CL_SUCCESS);
    ASSERT_TRUE(r.damaged);
    EXPECT_TRUE(session.engine().damaged());
    EXPECT_NE(r.errors.front().find("rollback failed"), std::string::npos) << r.errors.front();
    EXPECT_NE(r.errors.front().find("validator"), std::string::npos) << r.errors.front();
    // The damaged tree is not written over the last good autosave (the writer refuses broken trees).
    ASSERT_TRUE(fs::exists(session.recovery_path()));
    bool told = false;
    for (const ui::Toast& t : session.menu().toasts())
        told = told || t.text.find("damaged") != std::string::npos;
    EXPECT_TRUE(told) << "the artist is told";
    session.frame(input({0, 1.0f, -0.6f}, 0.0f, 111'000'000), 0.011f);
    const FrameReport again = session.frame(input({0.1f, 1.0f, -0.6f}, 1.0f, 122'000'000), 0.011f);
    ASSERT_FALSE(again.errors.empty()) << "painting is refused from now on";
    EXPECT_NE(again.errors.front().find("damaged"), std::string::npos) << again.errors.front();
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

// 100 dabs of an 8 cm brush into a depth-7 layer of 1 cm voxels: 28,927 nodes, painted one small
// stroke at a time so no stroke needs much more than it keeps. In a 40,000-node buffer that leaves
// 28 % free: below docs/memory.md's "low" (35 %), above "critical" (10 %), with no growth or cull
// on the way (the replay's retry loop never ran short).
fs::path dots_script(const fs::path& dir, uint64_t capacity, uint64_t max_capacity) {
    std::string commands =
        R"({"new_layer": {"name": "Dots", "position": [-0.64, 0.36, -0.64], "voxel_size": 0.01, "depth": 7}},
           {"brush": {"tool": "add", "size": 0.08, "colour": [0.9, 0.45, 0.2, 1]}})";
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j)
            commands += R"(, {"stroke": {"points": [[)" + std::to_string(-0.5 + 0.1 * i) + ", 1.0, " +
                        std::to_string(-0.5 + 0.1 * j) + "]]}}";
    const fs::path path = dir / "dots.json";
    fs::create_directories(dir);
    std::ofstream(path) << R"({"polyvox_replay": 1, "memory": {"capacity_nodes": )" << capacity
                        << R"(, "max_capacity_nodes": )" << max_capacity << R"(}, "commands": [)" << commands
                        << "]}";
    return path;
}

size_t toasts_with(PaintingSession& s, const std::string& text) {
    size_t n = 0;
    for (const ui::Toast& t : s.menu().toasts()) n += t.text.find(text) != std::string::npos;
    return n;
}

TEST(PaintingSession, MemoryGrowsBetweenStrokesWhenItIsLowAndSaysSo) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSessionDesc d = desc(docs.dir, 0.0);
    d.script = dots_script(docs.dir, 40000, 0).string();
    PaintingSession session(d);
    ASSERT_EQ(session.engine().state().capacity(), 40000u) << "the script itself needed no growth";
    ASSERT_EQ(session.engine().memory().report().level, MemoryLevel::kLow);
    // No stroke, no failed segment: the session's own watch must grow the buffer.
    int64_t t = 0;
    for (int f = 0; f < 50; ++f, t += 11'000'000) session.frame(input({0, 1.0f, -0.6f}, 0.0f, t), 0.011f);
    EXPECT_GE(session.engine().state().capacity(), 80000u) << "grown by the growth factor (2)";
    EXPECT_EQ(session.engine().memory().report().level, MemoryLevel::kOk);
    EXPECT_EQ(toasts_with(session, "grew from"), 1u) << "the artist is told";
}

TEST(PaintingSession, MemoryThatCannotGrowIsAnnouncedOnceBeforeAnyCull) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSessionDesc d = desc(docs.dir, 0.0);
    d.script = dots_script(docs.dir, 40000, 40000).string();
    PaintingSession session(d);
    ASSERT_EQ(session.engine().memory().report().level, MemoryLevel::kLow);
    int64_t t = 0;
    for (int f = 0; f < 200; ++f, t += 11'000'000) session.frame(input({0, 1.0f, -0.6f}, 0.0f, t), 0.011f);
    EXPECT_EQ(session.engine().state().capacity(), 40000u) << "capped by max_capacity_nodes";
    EXPECT_EQ(toasts_with(session, "cannot grow"), 1u)
        << "a warning before a cull, not one every half second";
    EXPECT_EQ(toasts_with(session, "save your work"), 1u);
    EXPECT_EQ(session.engine().layers().front().voxel_size, 0.01f) << "nothing was culled by watching";
}

}  // namespace
}  // namespace pv::interchange

// ---- The desktop's File menu and layers (docs/desktop.md) ------------------------------------

namespace pv::interchange {
namespace {

TEST(PaintingSessionFiles, SaveAsNamesThePaintingAndWritesItsThumbnail) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    paint_stroke(session, 0, -0.1f);
    session.frame_actions({ui::action::SaveAs{"ball study"}});
    EXPECT_EQ(session.painting_name(), "ball study");
    EXPECT_TRUE(fs::exists(docs.dir / "ball study.pvox"));
    EXPECT_FALSE(session.unsaved());
    // The thumbnail: 160 x 160, and not one flat colour (the stroke is in it).
    const gl::PngImage png = gl::read_png_rgba8((docs.dir / "ball study.png").string());
    ASSERT_EQ(png.width, 160);
    ASSERT_EQ(png.height, 160);
    size_t differing = 0;
    for (size_t i = 0; i + 3 < png.rgba.size(); i += 4)
        differing +=
            png.rgba[i] != png.rgba[0] || png.rgba[i + 1] != png.rgba[1] || png.rgba[i + 2] != png.rgba[2];
    EXPECT_GT(differing, 100u) << "the thumbnail shows nothing";
    // The sketchbook lists it, and Export writes beside it under its name.
    const std::vector<ui::SketchbookEntry> book = ui::list_sketchbook(docs.dir);
    ASSERT_EQ(book.size(), 1u);
    EXPECT_EQ(book[0].name, "ball study");
    EXPECT_EQ(book[0].thumbnail, docs.dir / "ball study.png");
    session.frame_actions({ui::action::Export{}});
    EXPECT_TRUE(fs::exists(docs.dir / "ball study.glb"));
    pv::test::expect_valid_gltf((docs.dir / "ball study.glb").string());
}

TEST(PaintingSessionFiles, NamesThatAreNotPaintingsAreRefusedAndNothingIsWritten) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    paint_stroke(session, 0, -0.1f);
    const std::vector<std::string> names = {
        "", "../outside", "a/b", ".hidden", "recovery", "recovery-2", std::string(101, 'x'), "tab\there"};
    for (const std::string& bad : names) {
        session.frame_actions({ui::action::SaveAs{bad}});
        EXPECT_EQ(session.painting_name(), "painting") << "\"" << bad << "\" was taken";
        EXPECT_TRUE(session.unsaved());
    }
    EXPECT_FALSE(fs::exists(docs.dir / "outside.pvox"));
    EXPECT_FALSE(fs::exists(docs.dir.parent_path() / "outside.pvox"));
    EXPECT_TRUE(ui::list_sketchbook(docs.dir).empty());
}

TEST(PaintingSessionFiles, OpenFileOpensByNameAndAsksFirstWhenThereAreUnsavedChanges) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    paint_stroke(session, 0, -0.1f);
    session.frame_actions({ui::action::SaveAs{"first"}});
    const size_t first = voxels(session);
    session.frame_actions({ui::action::NewPainting{}});  // saved: no question
    EXPECT_EQ(session.engine().layers().size(), 1u);
    EXPECT_EQ(voxels(session), 0u) << "a new painting is an empty canvas";
    EXPECT_NE(session.painting_name(), "first");
    paint_stroke(session, 100'000'000, 0.1f);
    paint_stroke(session, 200'000'000, 0.2f);
    ASSERT_TRUE(session.unsaved());
    session.frame_actions({ui::action::OpenFile{"first"}});
    ASSERT_TRUE(session.menu().question().has_value()) << "opening over unsaved changes asks";
    answer(session, 1);  // open without saving
    EXPECT_EQ(session.painting_name(), "first");
    EXPECT_EQ(voxels(session), first);
    // A painting that is not there: an error, and the painting stays as it is.
    session.frame_actions({ui::action::OpenFile{"missing"}});
    EXPECT_EQ(session.painting_name(), "first");
    EXPECT_EQ(voxels(session), first);
}

TEST(PaintingSessionFiles, ANewPaintingOverUnsavedChangesAsksAndTakesAFreeName) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    paint_stroke(session, 0, -0.1f);
    session.frame_actions({ui::action::Save{}});  // painting.pvox
    paint_stroke(session, 100'000'000, 0.1f);
    session.frame_actions({ui::action::NewPainting{}});
    ASSERT_TRUE(session.menu().question().has_value());
    answer(session, 2);  // cancel
    EXPECT_GT(voxels(session), 0u);
    session.frame_actions({ui::action::NewPainting{}});
    answer(session, 1);  // without saving
    EXPECT_EQ(voxels(session), 0u);
    EXPECT_EQ(session.painting_name(), "painting-2") << "painting.pvox is taken";
    EXPECT_FALSE(session.unsaved());
}

TEST(PaintingSessionFiles, LayersAreRenamedAndNewOnesTakeTheCanvasSizeWhereAsked) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    const Layer canvas = session.engine().layers().front();
    const uint32_t depth = session.engine().state().depth(canvas.svo);
    session.frame_actions({ui::action::RenameLayer{canvas.id, "Head"}});
    EXPECT_EQ(session.engine().layers().front().name, "Head");
    session.frame_actions({ui::action::RenameLayer{canvas.id, std::string("bad\nname")}});
    EXPECT_EQ(session.engine().layers().front().name, "Head") << "a control character is refused";
    const glm::vec3 centre(0.3f, 1.2f, -0.9f);
    session.frame_actions({ui::action::NewLayer{canvas.voxel_size, int(depth), centre}});
    ASSERT_EQ(session.engine().layers().size(), 2u);
    const Layer& added = session.engine().layers().back();
    EXPECT_EQ(session.engine().state().depth(added.svo), depth);
    EXPECT_FLOAT_EQ(added.voxel_size, canvas.voxel_size);
    const float half = 0.5f * canvas.voxel_size * float(1u << depth);  // the box's centre, by hand
    EXPECT_NEAR(added.position.x + half, centre.x, 1e-5f);
    EXPECT_NEAR(added.position.y + half, centre.y, 1e-5f);
    EXPECT_NEAR(added.position.z + half, centre.z, 1e-5f);
}

TEST(PaintingSessionFiles, AMeshImportsAsANewSelectedLayerCentredWhereAsked) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    paint_stroke(session, 0, -0.1f);
    const size_t before = voxels(session);
    const glm::vec3 centre(0.0f, 1.0f, -0.6f);
    // A unit cube written by hand (tests/fuzz/mesh_seeds/cube.obj), voxelised at the canvas's depth.
    session.frame_actions({ui::action::ImportMesh{
        std::string(POLYVOX_SOURCE_DIR) + "/tests/fuzz/mesh_seeds/cube.obj", centre}});
    ASSERT_EQ(session.engine().layers().size(), 2u) << "the painting keeps its layer";
    const Layer& cube = session.engine().layers().back();
    EXPECT_EQ(session.engine().selected(), cube.id);
    EXPECT_EQ(cube.name, "cube");
    const float half = 0.5f * cube.voxel_size * float(1u << session.engine().state().depth(cube.svo));
    EXPECT_NEAR(glm::length(cube.position + glm::vec3(half) - centre), 0.0f, 1e-4f);
    EXPECT_GT(voxels(session), before + 1000u);
    PV_EXPECT_VALID(session.engine().state());
    // A file that is not a mesh: an error message, nothing changes.
    session.frame_actions({ui::action::ImportMesh{(docs.dir / "settings.json").string(), centre}});
    EXPECT_EQ(session.engine().layers().size(), 2u);
}

// The headset has no file dialog: File > Import a mesh lists the mesh files of the documents
// folder, and pressing one puts it 0.7 m in front of the head as a new layer.
TEST(PaintingSessionFiles, TheHeadsetsImportPageListsTheMeshesAndPutsOneInFront) {
    gl::HeadlessGl gl;
    Documents docs;
    fs::create_directories(docs.dir);
    fs::copy_file(fs::path(POLYVOX_SOURCE_DIR) / "tests/fuzz/mesh_seeds/cube.obj", docs.dir / "Cube.OBJ");
    std::ofstream(docs.dir / "notes.txt") << "not a mesh\n";
    PaintingSession session(desc(docs.dir, 0.0));
    const auto press = [&](const std::string& key) {
        ui::Menu& m = session.menu();
        for (size_t i = 0; i < m.elements().size(); ++i)
            if (m.elements()[i].key == key) {
                session.frame_actions(m.activate(int(i)));
                // A frame: the session's context for the page just opened (the folder is read).
                session.frame(input({0.0f, 1.3f, -0.6f}, 0.0f, 0), 0.011f);
                return true;
            }
        return false;
    };
    session.frame(input({0.0f, 1.3f, -0.6f}, 0.0f, 0), 0.011f);  // the head at (0, 1.6, 0.4), facing -z
    session.menu().open();
    ASSERT_TRUE(press("top/file"));
    ASSERT_TRUE(press("file/import"));
    std::vector<std::string> rows;
    for (const ui::Element& e : session.menu().elements())
        if (e.key.rfind("import/mesh_", 0) == 0) rows.push_back(e.label);
    EXPECT_EQ(rows, std::vector<std::string>{"Cube.OBJ"}) << "the text file is not listed";
    ASSERT_TRUE(press("import/mesh_0"));
    ASSERT_EQ(session.engine().layers().size(), 2u);
    const Layer& cube = session.engine().layers().back();
    EXPECT_EQ(session.engine().selected(), cube.id);
    const float half = 0.5f * cube.voxel_size * float(1u << session.engine().state().depth(cube.svo));
    const glm::vec3 expected(0.0f, 1.6f, 0.4f - 0.7f);  // 0.7 m ahead of the head, at its height
    EXPECT_LT(glm::length(cube.position + glm::vec3(half) - expected), 1e-4f);
    EXPECT_EQ(session.menu().state(), ui::MenuState::kInactive) << "the menu makes way for the new layer";
}

TEST(PaintingSessionFiles, OpeningAPaintingBringsBackItsBrushAndRecentColours) {
    gl::HeadlessGl gl;
    Documents docs;
    const glm::vec4 red(0.8f, 0.1f, 0.1f, 1.0f), green(0.1f, 0.7f, 0.2f, 1.0f);
    {
        PaintingSession session(desc(docs.dir, 0.0));
        session.menu().remember_colour(red);
        session.menu().remember_colour(green);  // most recent first: green, red
        ui::Brush b = session.menu().context().brush;
        b.extent = glm::vec3(0.08f);
        b.colour = green;
        session.frame_actions({ui::action::SetBrush{b}});
        paint_stroke(session, 0, -0.1f);
        session.frame_actions({ui::action::SaveAs{"colours"}});
    }
    PaintingSessionDesc d = desc(docs.dir, 0.0);
    d.script = (docs.dir / "colours.pvox").string();
    PaintingSession reopened(d);
    const std::vector<glm::vec4>& recent = reopened.menu().recent_colours();
    ASSERT_GE(recent.size(), 2u);
    EXPECT_LT(glm::length(recent[0] - green), 1e-3f);
    EXPECT_LT(glm::length(recent[1] - red), 1e-3f);
    reopened.frame(input({0.0f, 1.3f, -0.6f}, 0.0f, 0), 0.011f);  // the menu's context follows the session
    EXPECT_NEAR(reopened.menu().context().brush.extent.x, 0.08f, 1e-5f);
    EXPECT_LT(glm::length(reopened.menu().context().brush.colour - green), 1e-3f);
}

TEST(PaintingSessionQuickControls, TheDropperTakesTheColourAtTheTipAndPaintsNothing) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    const glm::vec4 teal(51.0f / 255.0f, 153.0f / 255.0f, 153.0f / 255.0f, 1.0f);  // whole bytes
    ui::Brush b = session.menu().context().brush;
    b.colour = teal;
    session.frame_actions({ui::action::SetBrush{b}});
    int64_t t = paint_stroke(session, 0, -0.1f);  // along x at y = 1, z = -0.6
    b.colour = glm::vec4(1.0f, 1.0f, 0.0f, 1.0f);
    session.frame_actions({ui::action::SetBrush{b}, ui::action::ArmDropper{}});
    const size_t painted = voxels(session);
    // The trigger with the tip on the stroke: the colour comes back, and no voxel is added.
    session.frame(input({-0.06f, 1.0f, -0.6f}, 1.0f, t += 11'000'000), 0.011f);
    session.frame(input({-0.04f, 1.0f, -0.6f}, 1.0f, t += 11'000'000), 0.011f);
    session.frame(input({-0.04f, 1.0f, -0.6f}, 0.0f, t += 11'000'000), 0.011f);
    EXPECT_EQ(voxels(session), painted) << "the dropper's press painted";
    const glm::vec4 now = session.engine().brush().colour;
    EXPECT_LT(glm::length(now - teal), 1e-3f) << now.r << "," << now.g << "," << now.b;
    // The next press paints again.
    paint_stroke(session, t + 11'000'000, 0.2f);
    EXPECT_GT(voxels(session), painted);
}

TEST(PaintingSessionQuickControls, AMirroredStrokePaintsBothSidesAsOneUndo) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    session.frame(input({0.0f, 1.3f, -0.6f}, 0.0f, 0), 0.011f);  // the menu's context has the layer
    session.frame_actions({ui::action::SetSymmetry{0, 1}});      // across x, through the canvas's centre
    ASSERT_TRUE(session.engine().layers().front().mirror.has_value());
    paint_stroke(session, 100'000'000, 0.2f);  // x from 0.2 m: right of the centre (x = 0) only
    const Layer& canvas = session.engine().layers().front();
    const uint32_t depth = session.engine().state().depth(canvas.svo);
    const std::vector<LeafVoxel> v =
        leaf_voxels(session.engine().state().snapshot(), session.engine().state().root(canvas.svo), depth);
    const uint32_t half = 1u << (depth - 1);
    size_t left = 0, right = 0;
    for (const LeafVoxel& x : v) (x.i < half ? left : right)++;
    EXPECT_GT(right, 100u);
    EXPECT_EQ(left, right) << "the mirrored copy is the stroke's reflection, voxel for voxel";
    session.frame_actions({ui::action::Undo{}});
    EXPECT_EQ(voxels(session), 0u) << "one undo takes both copies";
}

TEST(PaintingSessionQuickControls, APlacedMirrorGoesThroughTheTipAcrossTheControllersX) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    session.frame(input({0.0f, 1.3f, -0.6f}, 0.0f, 0), 0.011f);
    session.frame_actions({ui::action::PlaceMirror{}});
    // The press places the plane (the controller level: its x is the world's x), painting nothing.
    int64_t t = 11'000'000;
    session.frame(input({0.1f, 1.0f, -0.6f}, 1.0f, t += 11'000'000), 0.011f);
    session.frame(input({0.1f, 1.0f, -0.6f}, 0.0f, t += 11'000'000), 0.011f);
    EXPECT_EQ(voxels(session), 0u) << "placing the plane painted";
    const Layer& canvas = session.engine().layers().front();
    ASSERT_TRUE(canvas.mirror.has_value());
    // A stroke from x = 0.2 to 0.28 m, right of the plane x = 0.1: its copy lies from 0.0 to -0.08.
    paint_stroke(session, t + 11'000'000, 0.2f);
    const uint32_t depth = session.engine().state().depth(canvas.svo);
    const std::vector<LeafVoxel> v =
        leaf_voxels(session.engine().state().snapshot(), session.engine().state().root(canvas.svo), depth);
    size_t left = 0, right = 0;
    for (const LeafVoxel& x : v) {
        const float world_x = canvas.position.x + canvas.voxel_size * (float(x.i) + 0.5f);
        (world_x < 0.1f ? left : right)++;
        EXPECT_GT(world_x, -0.08f - 0.02f - 2.0f * canvas.voxel_size) << "beyond the copy's far end";
    }
    EXPECT_GT(right, 100u);
    EXPECT_NEAR(double(left), double(right), 0.05 * double(right)) << "the copy mirrors the stroke";
}

TEST(PaintingSessionNavigation, TheGripDragsTheDrawnWorldNotTheLayer) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    const glm::vec3 before = session.engine().layers().front().position;
    int64_t t = 0;
    for (int i = 0; i <= 30; ++i) {  // the left grip pulls 30 cm to the right (+x), 1 cm a frame
        input::InputFrame f = input({0.3f, 1.3f, -0.6f}, 0.0f, t += 11'000'000);
        input::HandInput& left = f.hand(input::Hand::kLeft);
        left.grip_valid = left.aim_valid = left.grip_click = true;
        left.grip.position = left.aim.position = {-0.3f + 0.01f * float(i), 1.0f, -0.4f};
        session.frame(f, 0.011f);
    }
    session.frame(input({0.3f, 1.3f, -0.6f}, 0.0f, t += 11'000'000), 0.011f);
    EXPECT_EQ(session.engine().layers().front().position, before) << "the layer did not move in the world";
    const render::FrameDesc drawn = session.scene();
    ASSERT_EQ(drawn.svos.size(), 1u);
    EXPECT_NEAR(glm::length(drawn.svos[0].position - (before + glm::vec3(0.3f, 0.0f, 0.0f))), 0.0f, 1e-4f)
        << "the layer is drawn where the world now is";
    session.frame_actions({ui::action::ResetView{}});
    EXPECT_NEAR(glm::length(session.scene().svos[0].position - before), 0.0f, 1e-6f) << "reset view";
}

TEST(PaintingSessionToolParams, AToolsDeclaredParametersAreSlidersThatReachItsStrokes) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    session.frame_actions({ui::action::SetTool{"smooth"}});
    // kernels/tools/smooth.cl: `// @param falloff 0 1 0.5 ...`, its only parameter.
    EXPECT_FLOAT_EQ(session.engine().brush().params[0], 0.5f) << "the tool's default reaches the engine";
    session.frame(input({0.0f, 1.3f, -0.6f}, 0.0f, 0), 0.011f);  // the menu's context now has the tool
    ui::Menu& m = session.menu();
    m.open();
    int brush_row = -1;
    for (size_t i = 0; i < m.elements().size(); ++i)
        if (m.elements()[i].key == "top/brush") brush_row = int(i);
    ASSERT_GE(brush_row, 0);
    session.frame_actions(m.activate(brush_row));
    int slider = -1;
    for (size_t i = 0; i < m.elements().size(); ++i)
        if (m.elements()[i].key == "brush/param_falloff") slider = int(i);
    ASSERT_GE(slider, 0) << "the Brush page has a falloff slider";
    EXPECT_FLOAT_EQ(m.elements()[size_t(slider)].value, 0.5f);
    session.frame_actions(m.set_value(slider, 0.2f));
    EXPECT_FLOAT_EQ(session.engine().brush().params[0], 0.2f);
    session.frame_actions({ui::action::SetTool{"add"}, ui::action::SetTool{"smooth"}});
    EXPECT_FLOAT_EQ(session.engine().brush().params[0], 0.2f) << "the artist's value is kept per tool";
}

// A data root whose tool folder a test may edit: kernels/ copied, include/ and shaders/ linked,
// POLYVOX_DATA_DIR pointing at it for the test's life.
struct EditableDataRoot {
    fs::path dir = fs::temp_directory_path() / ("polyvox_data_" + std::to_string(::getpid()));
    EditableDataRoot() {
        fs::remove_all(dir);
        fs::create_directories(dir);
        const fs::path source(POLYVOX_SOURCE_DIR);
        fs::copy(source / "kernels", dir / "kernels", fs::copy_options::recursive);
        fs::create_directory_symlink(source / "include", dir / "include");
        fs::create_directory_symlink(source / "shaders", dir / "shaders");
        setenv("POLYVOX_DATA_DIR", dir.c_str(), 1);
    }
    ~EditableDataRoot() {
        unsetenv("POLYVOX_DATA_DIR");
        fs::remove_all(dir);
    }
    void write_tool(const std::string& name, const std::string& text) const {
        std::ofstream(dir / "kernels" / "tools" / (name + ".cl"), std::ios::trunc) << text;
    }
    std::string read_tool(const std::string& name) const {
        std::ifstream in(dir / "kernels" / "tools" / (name + ".cl"));
        return std::string(std::istreambuf_iterator<char>(in), {});
    }
};

bool toasted(PaintingSession& session, const std::string& words) {
    for (const ui::Toast& t : session.menu().toasts())
        if (t.text.find(words) != std::string::npos) return true;
    return false;
}

TEST(PaintingSessionHotReload, AToolFileChangedWhileRunningIsRebuiltAndABrokenEditKeepsTheLastGoodBuild) {
    gl::HeadlessGl gl;
    Documents docs;
    const EditableDataRoot root;
    PaintingSession session(desc(docs.dir, 0.0));
    int64_t t = 0;
    auto look = [&] { session.frame(input({0.0f, 1.3f, -0.6f}, 0.0f, t += 11'000'000), 1.1f); };
    // A new tool file: listed and built within a second.
    root.write_tool("probe", root.read_tool("add"));
    look();
    look();  // the menu lists what the frame before found
    const auto& tools = session.menu().context().tools;
    EXPECT_NE(std::find(tools.begin(), tools.end(), "probe"), tools.end());
    EXPECT_TRUE(toasted(session, "rebuilt the tool probe"));
    session.frame_actions({ui::action::SetTool{"probe"}});
    t = paint_stroke(session, t, -0.1f);
    const size_t added = voxels(session);
    ASSERT_GT(added, 100u) << "probe adds, as add.cl does";
    // Edited into a remover: the next stroke removes.
    root.write_tool("probe", root.read_tool("remove"));
    look();
    t = paint_stroke(session, t, -0.1f);
    const size_t after_remove = voxels(session);
    EXPECT_LT(after_remove, added) << "the next stroke used the new code";
    // A broken edit: an error that names the file and a line, and the remover still paints.
    root.write_tool("probe",
                    "// @weight scales-tip\nint tool_descend(const pv_node* node) {\n    this is not C\n}\n");
    look();
    bool named = false;
    for (const ui::Toast& toast : session.menu().toasts())
        named = named || (toast.severity == ui::Severity::kError &&
                          toast.text.find("kernels/tools/probe.cl line 3") != std::string::npos);
    EXPECT_TRUE(named) << "no error naming probe.cl and its line";
    session.frame_actions({ui::action::SetTool{"add"}});
    t = paint_stroke(session, t, 0.2f);
    const size_t before_probe = voxels(session);
    session.frame_actions({ui::action::SetTool{"probe"}});
    paint_stroke(session, t, 0.2f);
    EXPECT_LT(voxels(session), before_probe) << "the last good build (the remover) still paints";
}

TEST(PaintingSessionQuickControls, TheMenuButtonOpensAndClosesTheMenu) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    ASSERT_EQ(session.menu().state(), ui::MenuState::kInactive);
    input::InputFrame f = input({0.0f, 1.0f, -0.6f}, 0.0f, 0);
    f.hand(input::Hand::kLeft).menu_click = true;
    session.frame(f, 0.011f);
    EXPECT_EQ(session.menu().state(), ui::MenuState::kActive);
    EXPECT_EQ(session.menu().page(), ui::Page::kTop);
    session.frame(f, 0.011f);  // still held: nothing more
    EXPECT_EQ(session.menu().state(), ui::MenuState::kActive);
    f.hand(input::Hand::kLeft).menu_click = false;
    session.frame(f, 0.011f);
    f.hand(input::Hand::kRight).menu_click = true;
    session.frame(f, 0.011f);
    EXPECT_EQ(session.menu().state(), ui::MenuState::kInactive);
}

TEST(PaintingSessionQuickControls, ThePaintingHandsPadUndoesAndRedoesWithATick) {
    gl::HeadlessGl gl;
    Documents docs;
    PaintingSession session(desc(docs.dir, 0.0));
    int64_t t = paint_stroke(session, 0, -0.1f);
    const size_t painted = voxels(session);
    ASSERT_GT(painted, 0u);
    auto click = [&](float x, bool down) {
        input::InputFrame f = input({0.0f, 1.3f, -0.6f}, 0.0f, t += 11'000'000);
        input::HandInput& h = f.hand(input::Hand::kRight);
        h.trackpad = {x, 0.0f};
        h.trackpad_touch = true;
        h.trackpad_click = down;
        return session.frame(f, 0.011f);
    };
    EXPECT_TRUE(click(-0.9f, true).tick);
    click(-0.9f, false);
    EXPECT_EQ(voxels(session), 0u) << "undone";
    EXPECT_EQ(session.menu().state(), ui::MenuState::kInactive) << "the pad's side did not open the menu";
    EXPECT_TRUE(click(0.9f, true).tick);
    click(0.9f, false);
    EXPECT_EQ(voxels(session), painted) << "redone";
    // With the menu open the pad is the menu's: a left click is Back (it closes the top page).
    session.menu().open();
    EXPECT_FALSE(click(-0.9f, true).tick);
    click(-0.9f, false);
    EXPECT_EQ(voxels(session), painted);
}

}  // namespace
}  // namespace pv::interchange
