#include "polyvox/interchange/session.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "polyvox/core/overloaded.h"
#include "polyvox/gl/gl_check.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/gl/png_writer.h"
#include "polyvox/input/input_mapping.h"
#include "polyvox/interchange/mesh_export.h"
#include "polyvox/interchange/mesh_import.h"
#include "polyvox/interchange/mesh_simplify.h"
#include "polyvox/interchange/replay.h"
#include "polyvox/interchange/scene_io.h"
#include "polyvox/ui/settings.h"
#include "polyvox/voxel_state/content_bounds.h"

namespace pv::interchange {
namespace {

// The questions the session asks through the menu.
constexpr uint32_t kQuestionQuit = 1;
constexpr uint32_t kQuestionOpen = 2;
constexpr uint32_t kQuestionRecovery = 3;
constexpr uint32_t kQuestionNew = 4;
// How long past its interval an autosave waits for a stroke to end.
constexpr double kMaxAutosaveDelay_s = 10.0;
// How often the tool folder is looked at for hot reload.
constexpr double kToolCheckInterval_s = 1.0;

std::filesystem::path default_documents() {
    const char* home = std::getenv("HOME");
    return std::filesystem::path(home && *home ? home : ".") / "PolyVox";
}

// A 1.28 m canvas of 5 mm voxels in front of where the artist stands, its floor at 0.5 m.
void add_canvas(Engine& engine) {
    const CommandResult r = engine.run(CreateLayer{"Canvas", {-0.64f, 0.5f, -1.2f}, {1, 0, 0, 0}, 0.005f, 8});
    if (!r.ok) throw std::runtime_error("the first layer: " + r.error);
}

// The layer's centre in its own leaf-voxel coordinates.
glm::vec3 layer_centre(int depth) { return glm::vec3(0.5f * float(1u << depth)); }

// Which axis the layer's mirror plane crosses through its centre (0..2), -1 none, 3 another plane.
int symmetry_axis(const Layer& l, int depth) {
    if (!l.mirror) return -1;
    const glm::vec3 n = glm::normalize(l.mirror->normal);
    for (int a = 0; a < 3; ++a)
        if (std::abs(std::abs(n[a]) - 1.0f) < 1e-4f &&
            glm::length(l.mirror->point - layer_centre(depth)) < 1e-3f)
            return a;
    return 3;
}

glm::vec4 preview_colour(const Brush& brush) {
    if (brush.tool == "remove") return {0.95f, 0.12f, 0.10f, 1.0f};
    if (brush.tool == "smooth") return {0.30f, 0.65f, 1.0f, 1.0f};
    return brush.colour;
}

std::unique_ptr<Engine> make_engine(cl::Runtime& runtime, const std::string& script, SceneData* opened) {
    if (script.size() > 5 && script.substr(script.size() - 5) == ".pvox") {
        auto engine = std::make_unique<Engine>(runtime);
        *opened = open_scene_file(*engine, script);
        std::cout << "polyvox: opened " << script << " (" << engine->layers().size() << " layers)\n";
        return engine;
    }
    if (script.empty()) {
        auto engine = std::make_unique<Engine>(runtime);
        add_canvas(*engine);
        return engine;
    }
    const ReplayScript s = load_replay(script);
    auto engine = std::make_unique<Engine>(runtime, s.engine);
    std::ostringstream log;
    const ReplaySummary summary = replay(*engine, s, log, false);
    std::cerr << log.str();
    std::cout << "polyvox: started from " << script << " (" << summary.strokes << " strokes, "
              << summary.segments << " segments)\n";
    return engine;
}

Brush to_engine(const ui::Brush& b, const std::string& tool, glm::vec4 params) {
    Brush out;
    out.tool = tool;
    out.params = params;
    out.extent = b.extent;
    out.shape = b.shape == ui::TipShape::kBox ? PV_TIP_BOX : PV_TIP_ELLIPSOID;
    out.colour = b.colour;
    return out;
}

WeightResponse weight_response(const ui::Brush& b) {
    WeightResponse r;
    r.weight = b.weight;
    r.curve = b.response == ui::WeightResponse::kConstant ? WeightCurve::kConstant
              : b.response == ui::WeightResponse::kSoft   ? WeightCurve::kSoft
                                                          : WeightCurve::kLinear;
    return r;
}

}  // namespace

PaintingSession::PaintingSession(const PaintingSessionDesc& desc)
    : runtime_(std::make_unique<cl::Runtime>(cl::Runtime::create(desc.cl_device))),
      prebuilder_(desc.prebuild_tools ? std::make_unique<ToolPrebuilder>(*runtime_) : nullptr),
      engine_(make_engine(*runtime_, desc.script, &opened_at_start_)),
      loop_(*engine_),
      renderer_(engine_->state()),
      settings_path_(desc.settings_path.empty() ? ui::default_settings_path() : desc.settings_path),
      documents_(desc.documents.empty() ? default_documents() : desc.documents),
      autosave_s_(desc.autosave_s),
      recovery_(desc.recovery) {
    // The starting scene (an empty canvas, a script's painting, an opened file) is where undo stops.
    engine_->start_history_here();
    std::error_code ec;
    if (desc.recover) {
        // The newest autosave: this folder's recovery.pvox or one an earlier start moved aside.
        std::filesystem::path newest;
        for (const auto& entry : std::filesystem::directory_iterator(documents_, ec)) {
            const std::string name = entry.path().filename().string();
            if (name != "recovery.pvox" &&
                !(name.rfind("recovery-", 0) == 0 && entry.path().extension() == ".pvox"))
                continue;
            if (newest.empty() || entry.last_write_time(ec) > std::filesystem::last_write_time(newest, ec))
                newest = entry.path();
        }
        if (newest.empty())
            throw std::runtime_error("--recover: there is no recovery file in " + documents_.string());
        opened_at_start_ = open_scene_file(*engine_, newest.string());
        std::cout << "polyvox: restored the autosaved painting from " << newest << '\n';
        if (newest != recovery_path()) {
            dirty_ = unsaved_ = true;
            save_recovery();
            std::filesystem::remove(newest, ec);
        }
    } else if (recovery_ && std::filesystem::exists(recovery_path(), ec)) {
        // Never overwrite an earlier session's work: move it aside, under a name of its own, and
        // offer it (restore / keep for later / discard).
        const auto written = std::filesystem::last_write_time(recovery_path(), ec);
        const auto since_epoch = std::chrono::duration_cast<std::chrono::seconds>(
            std::chrono::file_clock::to_sys(written).time_since_epoch());
        const std::time_t t = std::time_t(since_epoch.count());
        std::tm tm{};
        gmtime_r(&t, &tm);
        char stamp[32];
        std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
        std::filesystem::path aside = documents_ / (std::string("recovery-") + stamp + ".pvox");
        for (int n = 2; std::filesystem::exists(aside, ec); ++n)
            aside = documents_ / (std::string("recovery-") + stamp + "-" + std::to_string(n) + ".pvox");
        std::filesystem::rename(recovery_path(), aside, ec);
        if (ec)
            throw std::runtime_error("the earlier session's recovery file " + recovery_path().string() +
                                     " could not be moved aside (" + ec.message() +
                                     "); it is left as it is: start with --recover, or move it yourself");
        earlier_recovery_ = aside;
        std::cout << "polyvox: an earlier session's autosaved painting is kept as " << aside
                  << "; the menu offers to restore it\n";
        menu_.ask({kQuestionRecovery,
                   "An earlier session's autosaved painting was found (" + std::string(stamp) + " UTC).",
                   {"Restore it (replaces this canvas)", "Keep it for later", "Discard it"}});
    }
    const ui::SettingsLoad loaded = ui::load_settings(settings_path_);
    settings_ = loaded.settings;
    if (!loaded.error.empty()) menu_.toast(ui::Severity::kWarning, loaded.error, 8.0f);
    placement_.set_settings(settings_);
    adopt_opened(opened_at_start_);  // a painting opened at start: its brush and colours (else the defaults)
    opened_at_start_ = {};
    if (desc.menu) {
        panel_ = std::make_unique<ui::MenuPanel>();
        laser_beam_ = std::make_unique<ui::LaserBeam>();
    }
    // The tool folder is read once: scanning it every frame would put file system calls on the
    // frame's path.
    for (const ToolInfo& t : list_tools()) tool_names_.push_back(t.name);
    ControlSettings controls;
    controls.painting_hand = settings_.dominant_hand;
    controls.weight = weight_response(ui_brush_);
    loop_.set_settings(controls);
    engine_->run(SetBrush{to_engine(ui_brush_, engine_->brush().tool, tool_params(engine_->brush().tool))});
}

PaintingSession::~PaintingSession() {
    try {
        // Not again when the last try failed, was reported, and no frame has run since (the
        // app's save at the end): the same write would fail the same way.
        if (dirty_ && failed_recovery_frame_ != frames_) save_recovery();
    } catch (const std::exception& e) {
        std::cerr << "polyvox: the recovery file could not be written: " << e.what() << '\n';
    }
}

void PaintingSession::save_to(const std::filesystem::path& path, const char* what) {
    std::filesystem::create_directories(path.parent_path());
    save_engine_scene(*engine_, path.string(), menu_.recent_colours());
    (void)what;
}

bool PaintingSession::save_recovery() {
    since_autosave_s_ = 0.0;
    if (!dirty_ || !recovery_) return false;
    try {
        save_to(recovery_path(), "recovery");
    } catch (...) {
        failed_recovery_frame_ = frames_;  // the caller reports it
        throw;
    }
    failed_recovery_frame_.reset();
    dirty_ = false;
    return true;
}

bool PaintingSession::ask_to_quit() {
    if (!unsaved_) {
        quit_confirmed_ = true;
        return true;
    }
    quit_confirmed_ = false;
    menu_.ask({kQuestionQuit,
               "The painting has changes you have not saved.",
               {"Save and quit", "Quit without saving", "Cancel"}});
    return false;
}

std::string PaintingSession::painting_name_problem(const std::string& name) {
    if (name.empty()) return "the name is empty";
    if (name.size() > 100) return "the name is longer than 100 characters";
    if (name.front() == '.') return "the name starts with a dot";
    if (name == "recovery" || name.rfind("recovery-", 0) == 0) return "recovery names are the autosave's";
    for (const char c : name)
        if (c == '/' || c == '\\' || (static_cast<unsigned char>(c) < 0x20))
            return "the name holds a slash or a control character";
    return "";
}

void PaintingSession::write_thumbnail() {
    // The painting from the front, as the sketchbook shows it. A failure costs only the picture.
    constexpr int kSize = 160;
    try {
        const auto [lo, hi] = visible_bounds();
        const glm::vec3 centre = 0.5f * (lo + hi);
        const float radius = std::max(0.5f * glm::length(hi - lo), 0.01f);
        const float fov = 0.8f;
        const glm::vec3 eye = centre + glm::vec3(0.0f, 0.25f, 1.0f) * (1.1f * radius / std::sin(0.5f * fov));
        GLint previous = 0;
        PV_CHECK_GL(glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous));
        gl::OffscreenTarget target(kSize, kSize);
        target.bind();
        render::FrameDesc frame = scene();
        frame.brushes.clear();
        frame.selected = -1;
        frame.grid = false;
        frame.full_resolution = true;
        renderer_.draw(render::look_at(eye, centre, fov, kSize, kSize, 0.01f, 100.0f * radius + 10.0f),
                       frame);
        const std::vector<uint8_t> rgba = target.read_rgba();
        PV_CHECK_GL(glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous)));
        gl::write_png_rgba8(thumbnail_path().string(), kSize, kSize, rgba, true);
    } catch (const std::exception& e) {
        menu_.toast(ui::Severity::kWarning,
                    std::string("the sketchbook thumbnail was not written: ") + e.what());
    }
}

void PaintingSession::adopt_opened(const SceneData& scene) {
    const Brush& b = engine_->brush();
    ui_brush_.extent = b.extent;
    ui_brush_.colour = b.colour;
    ui_brush_.shape = b.shape == PV_TIP_BOX ? ui::TipShape::kBox : ui::TipShape::kEllipsoid;
    if (!scene.palette.empty()) menu_.set_recent_colours(scene.palette);
}

void PaintingSession::import_mesh_now(const ui::action::ImportMesh& mesh) {
    try {
        ImportOptions options;
        if (const auto s = engine_->selected())
            if (const Layer* l = engine_->layer(*s)) options.depth = engine_->state().depth(l->svo);
        ImportedLayer imported = voxelise_mesh_file(mesh.path, options);
        // The painting as it is, with the new layer beside its layers: opening that replaces the
        // Voxel State, so the undo history starts again here.
        SceneData scene = capture_scene(*engine_, menu_.recent_colours());
        SceneLayer& layer = imported.layer;
        uint32_t next = 0;
        for (const SceneLayer& l : scene.layers) next = std::max(next, l.layer.id.value + 1);
        layer.layer.id = LayerId{next};
        if (mesh.centre) {
            const float half = 0.5f * layer.layer.voxel_size * float(1u << layer.depth);
            layer.layer.position = *mesh.centre - layer.layer.orientation * glm::vec3(half);
        }
        scene.selected = layer.layer.id;
        const std::string name = layer.layer.name;
        scene.layers.push_back(std::move(layer));
        open_scene_into(*engine_, scene);
        engine_->start_history_here();
        dirty_ = unsaved_ = true;
        menu_.toast(ui::Severity::kInfo,
                    "imported " + name + ": " + std::to_string(imported.voxels) + " voxels from " +
                        std::to_string(imported.triangles) + " triangles (undo starts again here)",
                    8.0f);
    } catch (const std::exception& e) {
        // Nothing changed: the file is voxelised and the scene checked before anything is replaced.
        menu_.toast(ui::Severity::kError, std::string("import failed: ") + e.what(), 10.0f);
    }
}

void PaintingSession::new_painting_now() {
    try {
        for (const Layer& l : std::vector<Layer>(engine_->layers())) engine_->run(DeleteLayer{l.id});
        add_canvas(*engine_);
        engine_->start_history_here();
        name_ = "painting";
        for (int n = 2; std::filesystem::exists(scene_path()); ++n) name_ = "painting-" + std::to_string(n);
        dirty_ = true;  // the recovery file follows the new painting
        unsaved_ = false;
        menu_.toast(ui::Severity::kInfo, "a new painting: " + name_);
    } catch (const std::exception& e) {
        menu_.toast(ui::Severity::kError, std::string("a new painting failed: ") + e.what(), 8.0f);
    }
}

bool PaintingSession::save_scene_now() {
    try {
        save_to(scene_path(), "save");
        write_thumbnail();
        dirty_ = unsaved_ = false;
        menu_.toast(ui::Severity::kInfo, "saved " + scene_path().string());
        return true;
    } catch (const std::exception& e) {
        menu_.toast(ui::Severity::kError, std::string("saving failed: ") + e.what(), 8.0f);
        return false;
    }
}

bool PaintingSession::open_scene_now() {
    try {
        adopt_opened(open_scene_file(*engine_, scene_path().string()));
        dirty_ = unsaved_ = false;
        menu_.toast(ui::Severity::kInfo, "opened " + scene_path().string());
        return true;
    } catch (const std::exception& e) {
        // The open scene is untouched: the file is checked before anything changes.
        menu_.toast(ui::Severity::kError, std::string("opening failed: ") + e.what(), 8.0f);
        return false;
    }
}

void PaintingSession::restore_earlier_recovery() {
    try {
        adopt_opened(open_scene_file(*engine_, earlier_recovery_.string()));
        // Into recovery.pvox at once, so the file moved aside can go without a gap.
        dirty_ = unsaved_ = true;
        save_recovery();
        std::error_code ec;
        std::filesystem::remove(earlier_recovery_, ec);
        menu_.toast(ui::Severity::kInfo, "restored the autosaved painting");
        std::cout << "polyvox: restored the autosaved painting from " << earlier_recovery_ << '\n';
        earlier_recovery_.clear();
    } catch (const std::exception& e) {
        menu_.toast(ui::Severity::kError, std::string("restoring failed: ") + e.what(), 8.0f);
    }
}

void PaintingSession::answer(const ui::action::Answer& a) {
    switch (a.question) {
        case kQuestionQuit:
            if (a.choice == 0 && save_scene_now()) quit_confirmed_ = true;
            if (a.choice == 1) quit_confirmed_ = true;
            break;
        case kQuestionOpen:
            if (a.choice == 0 && !save_scene_now()) break;
            if (a.choice == 0 || a.choice == 1) {
                const std::string before = name_;
                if (!pending_open_.empty()) name_ = pending_open_;
                if (!open_scene_now()) name_ = before;
            }
            pending_open_.clear();
            break;
        case kQuestionNew:
            if (a.choice == 0 && !save_scene_now()) break;
            if (a.choice == 0 || a.choice == 1) new_painting_now();
            break;
        case kQuestionRecovery:
            if (a.choice == 0) restore_earlier_recovery();
            if (a.choice == 2) {
                std::error_code ec;
                std::filesystem::remove(earlier_recovery_, ec);
                std::cout << "polyvox: discarded " << earlier_recovery_ << '\n';
                earlier_recovery_.clear();
            }
            break;
        default:
            break;
    }
}

namespace {

// The files of `folder` that the importer reads (mesh_import_extensions(), any case), sorted.
std::vector<std::string> mesh_files_in(const std::filesystem::path& folder) {
    std::vector<std::string> files;
    const std::vector<std::string>& kinds = mesh_import_extensions();
    std::error_code ec;
    for (auto it = std::filesystem::directory_iterator(folder, ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
        std::string ext = it->path().extension().string();
        for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        if (std::find(kinds.begin(), kinds.end(), ext) != kinds.end() && it->is_regular_file(ec))
            files.push_back(it->path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace

ui::MenuContext PaintingSession::menu_context() {
    ui::MenuContext c;
    c.tools = tool_names_;
    c.tool = engine_->brush().tool;
    for (const Layer& l : engine_->layers()) {
        const int depth = int(engine_->state().depth(l.svo));
        ui::LayerInfo info{l.id, l.name, l.visible, l.voxel_size, depth};
        info.mirror_axis = symmetry_axis(l, depth);
        info.radial_copies = l.radial.copies;
        c.layers.push_back(info);
    }
    if (const auto s = engine_->selected()) c.selected = *s;
    c.memory.capacity_bytes = memory_.capacity_bytes;
    c.memory.used_bytes = memory_.used_bytes;
    c.memory.heap_sets = memory_.heap_sets;
    c.memory.min_set_length = memory_.min_set_length;
    c.memory.max_set_length = memory_.max_set_length;
    c.memory.level = memory_.level == MemoryLevel::kCritical ? ui::MemoryLevel::kCritical
                     : memory_.level == MemoryLevel::kLow    ? ui::MemoryLevel::kLow
                                                             : ui::MemoryLevel::kOk;
    c.memory.needs_balancing = memory_.needs_balancing;
    c.history_bytes = engine_->history().bytes();
    c.history_max_bytes = engine_->history().max_bytes();
    c.history_entries = static_cast<uint32_t>(engine_->history().undo_count());
    c.brush = ui_brush_;
    c.settings = settings_;
    try {
        const ToolInfo& info = tool_info_cached(c.tool);
        const glm::vec4 values = tool_params(c.tool);
        for (size_t i = 0; i < info.params.size(); ++i) {
            const ToolParam& p = info.params[i];
            c.tool_params.push_back({p.name, p.min, p.max, values[int(i)], p.description});
        }
    } catch (const std::exception&) {
        // A tool whose file is gone or unreadable shows no parameters (painting says why).
    }
    c.view.scale = loop_.navigation().scale;
    c.view.grab_layer = loop_.settings().grab == GrabTarget::kLayer;
    c.view.free_turn = loop_.settings().free_turn;
    // The Import page's list: the folder is read once each time the File pages are shown, not
    // every frame.
    const bool on_file_pages = menu_.state() == ui::MenuState::kActive &&
                               (menu_.page() == ui::Page::kFile || menu_.page() == ui::Page::kImport);
    if (on_file_pages && !mesh_files_listed_) mesh_files_ = mesh_files_in(documents_);
    mesh_files_listed_ = on_file_pages;
    c.mesh_files = mesh_files_;
    c.documents = documents_.string();
    return c;
}

std::vector<Command> PaintingSession::carry_out(const std::vector<ui::Action>& actions,
                                                const input::InputFrame& input) {
    std::vector<Command> out;
    // 0.7 m in front of the head at its height, in the room, then into the world as it is shown.
    const auto in_front_of_head = [&] {
        const glm::vec3 forward =
            input.head_valid ? input.head.orientation * glm::vec3(0, 0, -1) : glm::vec3(0, 0, -1);
        const glm::vec3 head = input.head_valid ? input.head.position : glm::vec3(0, 1.5f, 0);
        return world_from_stage(loop_.navigation(),
                                head + 0.7f * glm::normalize(glm::vec3(forward.x, 0.0f, forward.z) + 1e-6f));
    };
    for (const ui::Action& a : actions) {
        if (ui::apply(a, settings_)) {
            placement_.set_settings(settings_);
            ControlSettings controls = loop_.settings();
            controls.painting_hand = settings_.dominant_hand;
            loop_.set_settings(controls);
            if (const std::string error = ui::save_settings(settings_path_, settings_); !error.empty())
                menu_.toast(ui::Severity::kWarning, error);
            continue;
        }
        std::visit(
            Overloaded{
                [&](const ui::action::SetTool& t) {
                    out.emplace_back(std::in_place_type<SetBrush>,
                                     SetBrush{to_engine(ui_brush_, t.name, tool_params(t.name))});
                },
                [&](const ui::action::SetBrush& b) {
                    ui_brush_ = b.brush;
                    ControlSettings controls = loop_.settings();
                    controls.weight = weight_response(ui_brush_);
                    loop_.set_settings(controls);
                    out.emplace_back(std::in_place_type<SetBrush>,
                                     SetBrush{to_engine(ui_brush_, engine_->brush().tool,
                                                        tool_params(engine_->brush().tool))});
                },
                [&](const ui::action::NewLayer& l) {
                    // Centred where asked, or in front of the head; axis-aligned.
                    const glm::vec3 centre = l.centre ? *l.centre : in_front_of_head();
                    const float half = 0.5f * l.voxel_size * float(1u << l.depth);
                    out.emplace_back(
                        std::in_place_type<CreateLayer>,
                        CreateLayer{
                            "", centre - glm::vec3(half), {1, 0, 0, 0}, l.voxel_size, uint32_t(l.depth)});
                },
                [&](const ui::action::SelectLayer& l) {
                    out.emplace_back(std::in_place_type<SelectLayer>, SelectLayer{l.layer});
                },
                [&](const ui::action::DeleteLayer& l) {
                    out.emplace_back(std::in_place_type<DeleteLayer>, DeleteLayer{l.layer});
                },
                [&](const ui::action::SetLayerVisible& l) {
                    out.emplace_back(std::in_place_type<SetLayerVisible>,
                                     SetLayerVisible{l.layer, l.visible});
                },
                [&](const ui::action::SetLayerVoxelSize& l) {
                    if (const Layer* layer = engine_->layer(l.layer))
                        out.emplace_back(
                            std::in_place_type<TransformLayer>,
                            TransformLayer{layer->id, layer->position, layer->orientation, l.voxel_size});
                },
                [&](const ui::action::SetLayerDepth&) {
                    menu_.toast(ui::Severity::kInfo, "changing a layer's depth is not available yet");
                },
                [&](const ui::action::MovePanel&) { placement_.begin_move(); },
                [&](const ui::action::Undo&) { out.emplace_back(std::in_place_type<Undo>, Undo{}); },
                [&](const ui::action::Redo&) { out.emplace_back(std::in_place_type<Redo>, Redo{}); },
                // Files: here, above the Engine (the scene library depends on it).
                [&](const ui::action::Save&) { save_scene_now(); },
                [&](const ui::action::Open&) {
                    if (!unsaved_) return (void)open_scene_now();
                    pending_open_.clear();
                    menu_.ask({kQuestionOpen,
                               "Opening replaces the painting, which has changes you have not saved.",
                               {"Save, then open", "Open without saving", "Cancel"}});
                },
                [&](const ui::action::Answer& q) { answer(q); },
                [&](const ui::action::SaveAs& s) {
                    if (const std::string problem = painting_name_problem(s.name); !problem.empty())
                        return menu_.toast(ui::Severity::kError, "not saved: " + problem, 8.0f);
                    const std::string before = name_;
                    name_ = s.name;
                    if (!save_scene_now()) name_ = before;
                },
                [&](const ui::action::OpenFile& f) {
                    if (const std::string problem = painting_name_problem(f.name); !problem.empty())
                        return menu_.toast(ui::Severity::kError, "not opened: " + problem, 8.0f);
                    if (!unsaved_) {
                        const std::string before = name_;
                        name_ = f.name;
                        if (!open_scene_now()) name_ = before;  // the painting is still the old one
                        return;
                    }
                    pending_open_ = f.name;
                    menu_.ask({kQuestionOpen,
                               "Opening " + f.name +
                                   " replaces the painting, which has changes you have not saved.",
                               {"Save, then open", "Open without saving", "Cancel"}});
                },
                [&](const ui::action::RenameLayer& r) {
                    if (const std::string why = engine_->rename_layer(r.layer, r.name); !why.empty())
                        return menu_.toast(ui::Severity::kError, "not renamed: " + why, 8.0f);
                    dirty_ = unsaved_ = true;
                },
                [&](const ui::action::ImportMesh& m) {
                    ui::action::ImportMesh placed = m;
                    if (!placed.centre) placed.centre = in_front_of_head();
                    import_mesh_now(placed);
                },
                [&](const ui::action::SetSymmetry& sym) {
                    const auto id = engine_->selected();
                    const Layer* l = id ? engine_->layer(*id) : nullptr;
                    if (l == nullptr) return;
                    const glm::vec3 centre = layer_centre(int(engine_->state().depth(l->svo)));
                    std::optional<MirrorPlane> plane;
                    if (sym.mirror_axis >= 0 && sym.mirror_axis <= 2) {
                        glm::vec3 n(0.0f);
                        n[sym.mirror_axis] = 1.0f;
                        plane = MirrorPlane{centre, n};
                    } else if (sym.mirror_axis == 3) {
                        plane = l->mirror;  // a plane placed otherwise (a script) stays
                    }
                    out.emplace_back(std::in_place_type<SetMirror>, SetMirror{l->id, plane});
                    out.emplace_back(
                        std::in_place_type<SetRadial>,
                        SetRadial{l->id, RadialSymmetry{sym.radial_copies, centre, {0.0f, 1.0f, 0.0f}}});
                },
                [&](const ui::action::PlaceMirror&) {
                    mirror_armed_ = true;
                    dropper_armed_ = false;
                    menu_.toast(ui::Severity::kInfo,
                                "mirror: put the tip where the plane goes and press the trigger (on the "
                                "desktop: click); the plane lies across the controller's or the view's "
                                "right axis");
                },
                [&](const ui::action::SetGrabTarget& g) {
                    ControlSettings controls = loop_.settings();
                    controls.grab = g.layer ? GrabTarget::kLayer : GrabTarget::kWorld;
                    loop_.set_settings(controls);
                },
                [&](const ui::action::SetFreeTurn& t) {
                    ControlSettings controls = loop_.settings();
                    controls.free_turn = t.on;
                    loop_.set_settings(controls);
                },
                [&](const ui::action::SetToolParam& p) {
                    const std::string& tool = engine_->brush().tool;
                    const ToolInfo& info = tool_info_cached(tool);
                    if (p.index >= info.params.size()) return;
                    const ToolParam& declared = info.params[p.index];
                    tool_params(tool);  // the tool's values exist (its defaults, the first time)
                    param_values_[tool][int(p.index)] = std::clamp(p.value, declared.min, declared.max);
                    out.emplace_back(std::in_place_type<SetBrush>,
                                     SetBrush{to_engine(ui_brush_, tool, tool_params(tool))});
                },
                [&](const ui::action::ResetView&) {
                    loop_.reset_view();
                    menu_.toast(ui::Severity::kInfo, "the world is back at its own size and place");
                },
                [&](const ui::action::ArmDropper&) {
                    dropper_armed_ = true;
                    mirror_armed_ = false;
                    menu_.toast(ui::Severity::kInfo,
                                "dropper: put the tip on the painting and press the trigger");
                },
                [&](const ui::action::NewPainting&) {
                    if (!unsaved_) return new_painting_now();
                    menu_.ask({kQuestionNew,
                               "A new painting replaces this one, which has changes you have not saved.",
                               {"Save, then start anew", "Start anew without saving", "Cancel"}});
                },
                [&](const ui::action::Export&) {
                    try {
                        std::filesystem::create_directories(export_path().parent_path());
                        // Simplified as far as a deviation of one voxel allows: the surface is only
                        // known to a voxel, so nothing the painting holds is lost.
                        std::vector<Mesh> meshes = scene_meshes(capture_scene(*engine_));
                        size_t before = 0, after = 0;
                        for (Mesh& m : meshes) {
                            const SimplifyReport r = simplify_mesh(m, menu_export_simplify(m.voxel_size));
                            before += r.triangles_before;
                            after += r.triangles_after;
                        }
                        write_meshes(export_path().string(), meshes);
                        menu_.toast(ui::Severity::kInfo, "exported " + export_path().string() + ": " +
                                                             std::to_string(after) + " triangles (" +
                                                             std::to_string(before) + " before simplifying)");
                    } catch (const std::exception& e) {
                        menu_.toast(ui::Severity::kError, std::string("export failed: ") + e.what(), 8.0f);
                    }
                },
                [&](const auto&) {},
            },
            a);
    }
    return out;
}

FrameReport PaintingSession::frame(const input::InputFrame& input, float dt_s) {
    ++frames_;
    menu_.set_context(menu_context());
    menu_.tick(dt_s);
    std::vector<ui::Action> actions;
    // The controller shortcuts (quick_controls.h): the menu button, and undo / redo on the
    // painting hand's pad while the menu is closed.
    const input::Hand painting = settings_.dominant_hand;
    const input::Hand other = painting == input::Hand::kLeft ? input::Hand::kRight : input::Hand::kLeft;
    const bool menu_was_open = menu_.state() == ui::MenuState::kActive;
    ui::QuickEvents quick;
    if (input.focused)
        quick =
            quick_.update(input.hand(painting), input.hand(other), menu_was_open, loop_.stroke_open(), dt_s);
    if (quick.toggle_menu) menu_was_open ? menu_.close() : menu_.open();
    // The trackpads drive the menu: focus with directions, a press confirms. The painting hand's
    // pad sides are the undo / redo shortcuts while the menu is closed.
    for (int h = 0; h < input::kHandCount; ++h) {
        const input::HandInput& hand = input.hands[h];
        const bool shortcut = h == int(painting) && !menu_was_open && ui::QuickControls::on_side(hand);
        const input::PadDirection dir =
            input.focused && !shortcut
                ? input::pad_direction(hand.trackpad, hand.trackpad_touch || hand.trackpad_click)
                : input::PadDirection::kNone;
        for (ui::NavEvent e : pads_[h].update(dir, input.focused && !shortcut && hand.trackpad_click, dt_s)) {
            const std::vector<ui::Action> a = menu_.navigate(e);
            actions.insert(actions.end(), a.begin(), a.end());
        }
    }
    // The panel follows the head; in move mode, the dominant hand carries it until its trigger.
    const input::HandInput& dominant = input.hand(settings_.dominant_hand);
    if (input.head_valid) panel_pose_ = placement_.update(input.head);
    MenuFocus focus;
    if (placement_.moving()) {
        focus.panel_moving = true;  // the trigger places the panel; it does not paint
        placement_.update_move(dominant.aim);
        if (dominant.trigger > 0.6f && input.head_valid) {
            placement_.end_move(input.head);
            settings_ = placement_.settings();
            if (const std::string error = ui::save_settings(settings_path_, settings_); !error.empty())
                menu_.toast(ui::Severity::kWarning, error);
        }
    }
    // The laser: while it is on the panel, the trigger clicks the menu instead of painting.
    pointer_ = ui::laser_pointer(panel_pose_, dominant, dominant.trigger > 0.55f);
    // No panel in the world (the desktop window), or a laser through its transparent part (below
    // the inactive menu's few rows): nothing to click, so the trigger paints.
    if (!panel_ || !panel_->covers(pointer_.pixel)) pointer_.hovering = false;
    if (panel_) {
        const std::vector<ui::Action> a = panel_->render_texture(menu_, pointer_, dt_s);
        actions.insert(actions.end(), a.begin(), a.end());
    }
    focus.pointer_on_panel = pointer_.hovering;
    // The drawn laser: while the menu is open, or while it points at the panel (which then has
    // the trigger); to the panel, or a short reach that fades, so it never hides the painting.
    laser_.reset();
    if (panel_ && dominant.aim_valid && (pointer_.hovering || menu_.state() == ui::MenuState::kActive)) {
        const auto hit = pointer_.hovering ? ui::laser_hit(panel_pose_, dominant.aim) : std::nullopt;
        laser_ = Laser{dominant.aim.position, dominant.aim.orientation * glm::vec3(0.0f, 0.0f, -1.0f),
                       hit ? hit->distance : kLaserReach_m, hit.has_value()};
    }
    // The dropper takes one press of the trigger: the colour at the tip, nothing painted.
    if (dropper_press_ && dominant.trigger < 0.3f) dropper_press_ = false;
    if (dropper_armed_ && !focus.pointer_on_panel && input.focused && dominant.trigger > 0.55f &&
        !loop_.stroke_open() && (dominant.aim_valid || dominant.grip_valid)) {
        dropper_armed_ = false;
        dropper_press_ = true;
        const glm::vec3 tip =
            world_from_stage(loop_.navigation(), tip_pose(dominant, loop_.settings().tip_offset).position);
        try {
            if (const auto picked = engine_->colour_at(tip)) {
                ui_brush_.colour = glm::vec4(glm::vec3(picked->colour), 1.0f);
                actions.push_back(ui::action::SetBrush{ui_brush_});
                menu_.remember_colour(ui_brush_.colour);
                menu_.toast(ui::Severity::kInfo, "picked the colour at the tip");
            } else {
                menu_.toast(ui::Severity::kInfo, "no painted voxel at the tip: no colour picked");
            }
        } catch (const std::exception& e) {
            menu_.toast(ui::Severity::kError, std::string("the dropper failed: ") + e.what());
        }
    }
    // Placing the mirror plane takes one press too: through the tip, across the controller's x.
    if (mirror_press_ && dominant.trigger < 0.3f) mirror_press_ = false;
    if (mirror_armed_ && !focus.pointer_on_panel && input.focused && dominant.trigger > 0.55f &&
        !loop_.stroke_open() && (dominant.aim_valid || dominant.grip_valid)) {
        mirror_armed_ = false;
        mirror_press_ = true;
        const input::Pose tip =
            world_from_stage(loop_.navigation(), tip_pose(dominant, loop_.settings().tip_offset));
        const auto id = engine_->selected();
        if (const Layer* l = id ? engine_->layer(*id) : nullptr) {
            const glm::vec3 normal = layer_from_world(*l, tip.orientation) * glm::vec3(1.0f, 0.0f, 0.0f);
            engine_commands_.emplace_back(
                std::in_place_type<SetMirror>,
                SetMirror{l->id, MirrorPlane{layer_from_world(*l, tip.position), normal}});
            menu_.toast(ui::Severity::kInfo, "mirror plane placed at the tip");
        } else {
            menu_.toast(ui::Severity::kWarning, "no layer is selected: no mirror plane placed");
        }
    }
    focus.trigger_taken = dropper_press_ || mirror_press_;

    std::vector<Command> commands = carry_out(actions, input);
    commands.insert(commands.end(), engine_commands_.begin(), engine_commands_.end());
    engine_commands_.clear();
    for (int i = 0; i < quick.undo; ++i) commands.emplace_back(std::in_place_type<Undo>, Undo{});
    for (int i = 0; i < quick.redo; ++i) commands.emplace_back(std::in_place_type<Redo>, Redo{});
    FrameReport report = loop_.step(input, commands, focus);
    log_navigation(input);
    report.tick = quick.tick();
    for (const std::string& w : report.warnings) menu_.toast(ui::Severity::kWarning, w, 6.0f);
    for (const std::string& e : report.errors) menu_.toast(ui::Severity::kError, e, 6.0f);
    if (report.stroke_began) menu_.close();
    if (report.segments > 0 || !commands.empty()) dirty_ = unsaved_ = true;
    if (report.damaged) {
        // Keep what can be kept at once. The scene writer refuses a broken tree, so a damaged
        // painting never overwrites the last good autosave.
        dirty_ = true;
        try {
            save_recovery();
            menu_.toast(ui::Severity::kError,
                        "the painting may be damaged; it was saved to " + recovery_path().string() +
                            "; painting is stopped: save under a new name and restart",
                        30.0f);
        } catch (const std::exception& e) {
            menu_.toast(ui::Severity::kError,
                        std::string("the painting is damaged and could not be saved as it is (") + e.what() +
                            "); the last autosave, " + recovery_path().string() +
                            ", holds your work up to then; painting is stopped",
                        30.0f);
            dirty_ = false;  // do not write the broken tree over the last good autosave on exit
        }
    }
    watch_memory(!loop_.stroke_open());
    watch_tools(dt_s);
    autosave(dt_s, report);
    last_input_ = input;
    return report;
}

FrameReport PaintingSession::frame_actions(const std::vector<ui::Action>& actions) {
    FrameReport report;
    for (const Command& c : carry_out(actions, last_input_)) {
        const CommandResult r = engine_->run(c);
        ++report.commands;
        if (!r.ok) report.errors.push_back(describe(c) + ": " + r.error);
        dirty_ = unsaved_ = true;
    }
    return report;
}

void PaintingSession::autosave(float dt_s, FrameReport& report) {
    since_autosave_s_ += dt_s;
    if (autosave_s_ <= 0.0 || !dirty_ || since_autosave_s_ < autosave_s_) return;
    // Between strokes; a stroke that lasts long past the interval is saved as it is so far.
    if (loop_.stroke_open() && since_autosave_s_ < autosave_s_ + kMaxAutosaveDelay_s) return;
    try {
        if (!loop_.stroke_open())
            if (const auto w = engine_->end_stroke()) menu_.toast(ui::Severity::kWarning, *w, 6.0f);
        report.autosaved = save_recovery();
    } catch (const std::exception& e) {
        report.autosave_error = e.what();
        menu_.toast(ui::Severity::kWarning, std::string("autosave failed: ") + e.what());
        since_autosave_s_ = 0.0;
    }
}

const ToolInfo& PaintingSession::tool_info_cached(const std::string& tool) {
    auto it = tool_infos_.find(tool);
    if (it == tool_infos_.end()) it = tool_infos_.emplace(tool, tool_info(tool)).first;
    return it->second;
}

glm::vec4 PaintingSession::tool_params(const std::string& tool) {
    // The artist's values for the tool; the first time, the defaults its file declares (the
    // executer passes params as given, so the Interchange fills them: docs/tools.md).
    auto it = param_values_.find(tool);
    if (it != param_values_.end()) return it->second;
    pv_stroke defaults{};
    try {
        apply_param_defaults(tool_info_cached(tool), defaults);
    } catch (const std::exception&) {
        return glm::vec4(0.0f);  // no such tool: SetBrush refuses it with the reason
    }
    const glm::vec4 values(defaults.params[0], defaults.params[1], defaults.params[2], defaults.params[3]);
    param_values_.emplace(tool, values);
    return values;
}

void PaintingSession::log_navigation(const input::InputFrame& input) {
    // Once a grab of the world ends (or the view is reset): where the world now is, with the
    // frame it applies from, for logs and the end-to-end test's check of where paint landed.
    const Navigation& n = loop_.navigation();
    if (input.hands[0].grip_click || input.hands[1].grip_click) return;
    if (n.position == logged_navigation_.position && n.orientation == logged_navigation_.orientation &&
        n.scale == logged_navigation_.scale)
        return;
    logged_navigation_ = n;
    char line[256];
    std::snprintf(
        line, sizeof line,
        "polyvox: frame %llu: the world at scale %.6f position %.6f %.6f %.6f orientation %.6f %.6f "
        "%.6f %.6f",
        static_cast<unsigned long long>(input.frame), double(n.scale), double(n.position.x),
        double(n.position.y), double(n.position.z), double(n.orientation.w), double(n.orientation.x),
        double(n.orientation.y), double(n.orientation.z));
    std::cout << line << std::endl;
}

void PaintingSession::watch_tools(float dt_s) {
    // Once a second, between strokes: a few stat calls, so no frame pays for a stroke's rebuild.
    since_tool_check_s_ += dt_s;
    if (since_tool_check_s_ < kToolCheckInterval_s || loop_.stroke_open()) return;
    since_tool_check_s_ = 0.0;
    const ToolFolderChanges changes = tool_watcher_.poll();
    if (!changes.any()) return;
    if (!changes.added.empty() || !changes.removed.empty()) {
        tool_names_.clear();
        for (const ToolInfo& t : list_tools()) tool_names_.push_back(t.name);
    }
    // A changed header may declare other parameters: read them again, and start from the defaults.
    for (const auto* names : {&changes.changed, &changes.added, &changes.removed})
        for (const std::string& name : *names) tool_infos_.erase(name), param_values_.erase(name);
    std::vector<std::string> rebuild = changes.changed;
    rebuild.insert(rebuild.end(), changes.added.begin(), changes.added.end());
    for (const std::string& name : rebuild) {
        if (const auto error = engine_->executer().reload(name)) {
            menu_.toast(ui::Severity::kError,
                        "tool " + name + " did not build; the last good build still paints: " + *error,
                        12.0f);
            std::cout << "polyvox: tool " << name << " did not build: " << *error << '\n';
        } else {
            menu_.toast(ui::Severity::kInfo, "rebuilt the tool " + name + " from its file");
            std::cout << "polyvox: rebuilt the tool " << name << '\n';
        }
    }
    for (const std::string& name : changes.removed)
        menu_.toast(ui::Severity::kWarning,
                    "the tool " + name + "'s file is gone; its last build still paints");
}

void PaintingSession::watch_memory(bool between_strokes) {
    // The report costs a reduction and a read: twice a second is enough for a bar and a warning.
    if (frames_ % 45 != 1) return;
    memory_ = engine_->memory().report();
    if (memory_.level == MemoryLevel::kOk) {
        announced_level_ = MemoryLevel::kOk;
        return;
    }
    if (memory_.level == announced_level_ || !between_strokes) return;
    announced_level_ = memory_.level;
    if (const auto said = engine_->grow_if_low()) {
        menu_.toast(ui::Severity::kWarning, *said, 8.0f);
        std::cout << "polyvox: " << *said << '\n';
        memory_ = engine_->memory().report();
        if (memory_.level == MemoryLevel::kOk) announced_level_ = MemoryLevel::kOk;
    }
}

render::FrameDesc PaintingSession::scene() const {
    render::FrameDesc frame;
    int index = 0;
    // Layers are placed in the world; the eyes and the hands are in the room: draw the layers
    // where the navigation puts the world (the brush preview is at the hand already).
    const Navigation& nav = loop_.navigation();
    for (const Layer& l : engine_->layers()) {
        if (!l.visible) continue;
        if (engine_->selected() == l.id) {
            frame.selected = index;
            // Its symmetries, where the copies go (in its voxel coordinates, as the layer has them).
            if (l.mirror) frame.guides.push_back({index, false, l.mirror->point, l.mirror->normal});
            if (l.radial.copies > 1) frame.guides.push_back({index, true, l.radial.point, l.radial.axis});
        }
        frame.svos.push_back({l.svo, stage_from_world(nav, l.position), stage_from_world(nav, l.orientation),
                              l.voxel_size * nav.scale});
        ++index;
    }
    for (input::Hand h : {input::Hand::kLeft, input::Hand::kRight}) {
        const auto tip = loop_.tip(h);
        if (!tip || h != settings_.dominant_hand) continue;
        render::BrushPreview b;
        b.position = tip->position;
        b.orientation = tip->orientation;
        b.extent = engine_->brush().extent;
        b.shape = engine_->brush().shape;
        b.colour = preview_colour(engine_->brush());
        frame.brushes.push_back(b);
    }
    return frame;
}

std::pair<glm::vec3, glm::vec3> PaintingSession::visible_bounds() const {
    // What is painted in the visible layers; with nothing painted, the layers' boxes.
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    glm::vec3 box_lo = lo, box_hi = hi;
    auto take = [](const Layer& l, glm::vec3 a, glm::vec3 b, glm::vec3& out_lo, glm::vec3& out_hi) {
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 corner((c & 1) ? b.x : a.x, (c & 2) ? b.y : a.y, (c & 4) ? b.z : a.z);
            const glm::vec3 w = world_from_layer(l, corner);
            out_lo = glm::min(out_lo, w);
            out_hi = glm::max(out_hi, w);
        }
    };
    for (const Layer& l : engine_->layers()) {
        if (!l.visible) continue;
        take(l, glm::vec3(0.0f), glm::vec3(float(1u << engine_->state().depth(l.svo))), box_lo, box_hi);
        if (const auto painted = content_bounds(engine_->state(), l.svo))
            take(l, painted->min, painted->max, lo, hi);
    }
    if (lo.x <= hi.x) return {lo, hi};
    if (box_lo.x <= box_hi.x) return {box_lo, box_hi};
    return {glm::vec3(-0.5f, 0.6f, -1.7f), glm::vec3(0.5f, 1.6f, -0.7f)};
}

render::ClipPlanes PaintingSession::clip_planes(glm::vec3 eye, float min_near) const {
    return render::clip_planes_for(scene(), engine_->state(), eye, min_near);
}

void PaintingSession::draw_eye(const render::View& view, bool clear) {
    renderer_.draw(view, scene(), clear);
    if (panel_) panel_->draw_in_world(view, panel_pose_);
    if (laser_beam_ && laser_)
        laser_beam_->draw(
            view, laser_->origin, laser_->direction, laser_->length,
            laser_->on_panel ? glm::vec4(0.55f, 0.85f, 1.0f, 0.9f) : glm::vec4(0.55f, 0.85f, 1.0f, 0.5f),
            laser_->on_panel);
}

}  // namespace pv::interchange
