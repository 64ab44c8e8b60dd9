// replay.cpp — stroke scripts: the reader (every key, type and number checked, each error naming
// the file and the JSON pointer) and the runner (one report per script command, however many
// segments a stroke became).
#include "polyvox/interchange/replay.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

#include "polyvox/core/json_input.h"
#include "polyvox/core/overloaded.h"
#include "polyvox/interchange/controls.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "polyvox/voxel_state/surface_voxels.h"
#include "polyvox/yggdrasil/tool_executer.h"

namespace pv::interchange {
namespace {

using json = nlohmann::json;

// The ranges docs/replay.md states. World positions: 10 km either way is beyond any painting and
// well inside float precision; a mirror's point is in voxels of a layer up to 2^20 a side.
constexpr NumberRange kWorldPosition{-1e4, 1e4};
constexpr NumberRange kMirrorPoint{-1e7, 1e7};
constexpr NumberRange kDirection{-1e6, 1e6};
constexpr NumberRange kQuaternionComponent{-1e6, 1e6};
constexpr NumberRange kTipExtent{1e-4, 10.0};  // metres: 0.1 mm to 10 m
constexpr NumberRange kVoxelSize{1e-6, 100.0};
constexpr NumberRange kUnit{0.0, 1.0};  // colours, weights
constexpr NumberRange kToolParameter{-1e6, 1e6};
constexpr int64_t kMaxLayerNumber = 65535;          // a scene file holds at most 65536 layers
constexpr int64_t kMaxCapacityNodes = PV_NONE - 1;  // a Data Buffer holds fewer than PV_NONE nodes
constexpr size_t kMaxNameBytes = 4096;              // the scene writer's limit
constexpr size_t kMaxToolBytes = 64;

struct Reader {
    JsonChecker check;
    // Each tool's header (tool_header.h), read once per script: its info, or why there is none.
    struct ToolHeaderRead {
        std::optional<ToolInfo> info;
        std::string error;
    };
    mutable std::map<std::string, ToolHeaderRead> tool_headers;

    const ToolHeaderRead& header_of(const std::string& tool) const {
        auto found = tool_headers.find(tool);
        if (found != tool_headers.end()) return found->second;
        ToolHeaderRead read;
        try {
            read.info = tool_info(tool);
        } catch (const std::exception& e) {  // no such tool file, a bad header, no data folder
            read.error = e.what();
        }
        return tool_headers.emplace(tool, std::move(read)).first->second;
    }

    // The params of a brush whose tool names no parameters: the tool's defaults (zeros for a tool
    // that declares none, or whose file cannot be read: painting with it reports that).
    glm::vec4 default_params(const std::string& tool) const {
        const ToolHeaderRead& h = header_of(tool);
        pv_stroke s{};
        if (h.info) apply_param_defaults(*h.info, s);
        return glm::vec4(s.params[0], s.params[1], s.params[2], s.params[3]);
    }

    // "params": four numbers as given, or an object of the tool's parameters by name (the ones it
    // does not name take the tool's defaults), each checked against the tool's @param range.
    glm::vec4 params(const json& j, const std::string& at, const std::string& tool) const {
        if (j.is_array()) return check.vec<4>(j, at, kToolParameter);
        if (!j.is_object())
            check.fail(at,
                       "must be an array of 4 numbers or an object of the tool's parameters by name, not " +
                           json_kind(j));
        const ToolHeaderRead& h = header_of(tool);
        if (!h.info)
            check.fail(at, "names parameters of the tool \"" + printable(tool, 40) +
                               "\", which has no header to declare them: " + h.error);
        pv_stroke s{};
        apply_param_defaults(*h.info, s);
        for (const auto& [name, value] : j.items()) {
            const std::string where = pointer_to(at, name);
            const int k = param_index(*h.info, name);
            if (k < 0) {
                std::string known;
                for (const ToolParam& p : h.info->params) known += (known.empty() ? "" : ", ") + p.name;
                check.fail(where,
                           "the tool \"" + tool + "\" has no parameter \"" + printable(name, 40) + "\" (" +
                               (known.empty() ? "it declares none" : "its parameters: " + known) + ")");
            }
            const ToolParam& p = h.info->params[size_t(k)];
            s.params[k] = static_cast<float>(check.number(value, where, NumberRange{p.min, p.max}));
        }
        return glm::vec4(s.params[0], s.params[1], s.params[2], s.params[3]);
    }

    glm::vec3 position(const json& j, const std::string& at) const {
        return check.vec<3>(j, at, kWorldPosition);
    }
    // [w, x, y, z], within kMaxQuaternionNormError of unit length (as the Engine asks), normalised.
    glm::quat quat(const json& j, const std::string& at) const {
        const glm::vec4 v = check.vec<4>(j, at, kQuaternionComponent);
        const glm::quat q(v[0], v[1], v[2], v[3]);
        const float length = glm::length(q);
        if (!(std::abs(length - 1.0f) <= kMaxQuaternionNormError))
            check.fail(at, "is not a unit quaternion (length " + format_number(length) +
                               "); [w, x, y, z] must have a length from 0.9 to 1.1");
        return glm::normalize(q);
    }
    LayerId layer(const json& j, const std::string& at) const {
        return LayerId{static_cast<uint32_t>(check.integer(j, at, 0, kMaxLayerNumber))};
    }
    float voxel_size(const json& j, const std::string& at) const {
        return static_cast<float>(check.number(j, at, kVoxelSize));
    }
    std::string tool(const json& j, const std::string& at) const {
        const std::string t = check.string(j, at, kMaxToolBytes);
        if (t.empty() || !std::all_of(t.begin(), t.end(), [](char c) {
                return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
            }))
            check.fail(at, "must be a tool name (a file of kernels/tools: letters, digits, _ and -), not \"" +
                               printable(t, 40) + "\"");
        return t;
    }

    Brush brush(const json& j, Brush b, const std::string& at) const {
        check.object(j, at, {"tool", "size", "extent", "shape", "colour", "params"});
        if (const json* v = check.find(j, "tool")) {
            b.tool = tool(*v, pointer_to(at, "tool"));
            if (!check.find(j, "params")) b.params = default_params(b.tool);
        }
        const json* size = check.find(j, "size");
        const json* extent = check.find(j, "extent");
        if (size && extent) check.fail(pointer_to(at, "extent"), "give \"size\" or \"extent\", not both");
        if (size)
            b.extent = glm::vec3(static_cast<float>(check.number(*size, pointer_to(at, "size"), kTipExtent)));
        if (extent) b.extent = check.vec<3>(*extent, pointer_to(at, "extent"), kTipExtent);
        if (const json* v = check.find(j, "colour"))
            b.colour = check.vec<4>(*v, pointer_to(at, "colour"), kUnit);
        if (const json* v = check.find(j, "params")) b.params = params(*v, pointer_to(at, "params"), b.tool);
        if (const json* v = check.find(j, "shape")) {
            const std::string where = pointer_to(at, "shape");
            const std::string shape = v->is_string() ? v->get<std::string>() : "";
            if (shape == "ellipsoid")
                b.shape = PV_TIP_ELLIPSOID;
            else if (shape == "box")
                b.shape = PV_TIP_BOX;
            else
                check.fail(where, "must be \"ellipsoid\" or \"box\", not " + value_text(*v));
        }
        return b;
    }

    CreateLayer new_layer(const json& v, const std::string& at) const {
        check.object(v, at, {"name", "position", "orientation", "voxel_size", "depth"});
        CreateLayer l;
        if (const json* j = check.find(v, "name"))
            l.name = check.string(*j, pointer_to(at, "name"), kMaxNameBytes);
        if (const json* j = check.find(v, "position")) l.position = position(*j, pointer_to(at, "position"));
        if (const json* j = check.find(v, "orientation"))
            l.orientation = quat(*j, pointer_to(at, "orientation"));
        if (const json* j = check.find(v, "voxel_size"))
            l.voxel_size = voxel_size(*j, pointer_to(at, "voxel_size"));
        if (const json* j = check.find(v, "depth"))
            l.depth =
                static_cast<uint32_t>(check.integer(*j, pointer_to(at, "depth"), PV_MIN_DEPTH, PV_MAX_DEPTH));
        return l;
    }

    SetMirror mirror(const json& v, const std::string& at) const {
        check.object(v, at, {"layer", "point", "normal"});
        SetMirror m{layer(check.required(v, at, "layer"), pointer_to(at, "layer")), std::nullopt};
        const json* point = check.find(v, "point");
        const json* normal = check.find(v, "normal");
        if (point && !normal)
            check.fail(pointer_to(at, "point"),
                       "a mirror's point needs a \"normal\" (without one the mirror is off)");
        if (normal) {
            MirrorPlane plane{
                point ? check.vec<3>(*point, pointer_to(at, "point"), kMirrorPoint) : glm::vec3(0.0f),
                check.vec<3>(*normal, pointer_to(at, "normal"), kDirection)};
            if (!(glm::length(plane.normal) >= 1e-6f))
                check.fail(pointer_to(at, "normal"), "the mirror's normal must not be zero");
            m.plane = plane;
        }
        return m;
    }

    TransformLayer move(const json& v, const std::string& at) const {
        check.object(v, at, {"layer", "position", "orientation", "voxel_size"});
        TransformLayer t{layer(check.required(v, at, "layer"), pointer_to(at, "layer"))};
        t.position = position(check.required(v, at, "position"), pointer_to(at, "position"));
        const json* orientation = check.find(v, "orientation");
        t.orientation =
            orientation ? quat(*orientation, pointer_to(at, "orientation")) : glm::quat(1, 0, 0, 0);
        t.voxel_size = voxel_size(check.required(v, at, "voxel_size"), pointer_to(at, "voxel_size"));
        return t;
    }
};

// The script command a runner's command came from, by its key.
const char* script_op(const Command& command) {
    return std::visit(Overloaded{
                          [](const PaintSegment&) { return "stroke"; },
                          [](const CreateLayer&) { return "new_layer"; },
                          [](const DeleteLayer&) { return "delete"; },
                          [](const SelectLayer&) { return "select"; },
                          [](const TransformLayer&) { return "move"; },
                          [](const SetLayerVisible& c) { return c.visible ? "show" : "hide"; },
                          [](const SetMirror&) { return "mirror"; },
                          [](const SetRadial&) { return "radial"; },
                          [](const SetBrush&) { return "brush"; },
                          [](const Undo&) { return "undo"; },
                          [](const Redo&) { return "redo"; },
                      },
                      command);
}

}  // namespace

std::vector<PaintSegment> stroke_segments(const std::vector<glm::vec3>& points, const PaintSegment& prototype,
                                          size_t max_segments) {
    std::vector<PaintSegment> out;
    if (points.empty()) return out;
    const float smallest =
        std::min({prototype.brush.extent.x, prototype.brush.extent.y, prototype.brush.extent.z});
    const float max_length = ControlSettings{}.max_segment_share * smallest;
    PaintSegment dab = prototype;
    dab.p0 = dab.p1 = points.front();
    dab.phase = PV_PHASE_BEGIN;
    out.push_back(dab);
    for (size_t i = 1; i < points.size(); ++i) {
        PaintSegment s = prototype;
        s.p0 = points[i - 1];
        s.p1 = points[i];
        s.phase = i + 1 == points.size() ? PV_PHASE_END : PV_PHASE_MIDDLE;
        // A script's points are the artist's own, not a runtime's jump: a long straight line is
        // fine, up to a bound that keeps a typo (a point 10 km away) from taking minutes.
        const std::vector<PaintSegment> pieces =
            split_segment(s, prototype.orientation, max_length, static_cast<int>(kMaxStepPieces));
        if (pieces.empty())
            throw std::invalid_argument("the stroke's points " + std::to_string(i - 1) + " and " +
                                        std::to_string(i) + " are too far apart for its tip (more than " +
                                        std::to_string(kMaxStepPieces) + " pieces)");
        if (pieces.size() > max_segments - out.size())
            throw std::invalid_argument("more than " + std::to_string(max_segments) +
                                        " segments (pieces at most half the tip's smallest extent long, " +
                                        format_number(max_length) + " m); use a larger tip or fewer points");
        out.insert(out.end(), pieces.begin(), pieces.end());
    }
    return out;
}

ReplayScript parse_replay(const json& script, const std::string& name) {
    try {
        const Reader r{JsonChecker(name), {}};
        const JsonChecker& check = r.check;
        ReplayScript out;
        out.name = name;
        if (!script.is_object() || !script.contains("polyvox_replay")) {
            if (script.is_object() && script.contains("keys"))
                check.fail("", "is an input timeline (docs/xr.md), not a PolyVox stroke script");
            check.fail("",
                       "not a PolyVox stroke script: no \"polyvox_replay\" version field (docs/replay.md)");
        }
        check.object(script, "", {"polyvox_replay", "about", "memory", "commands"});
        const json& version = script.at("polyvox_replay");
        if (!version.is_number() || version != 1)
            check.fail("/polyvox_replay",
                       "must be 1 (the only version this PolyVox reads), not " + value_text(version));
        if (const json* about = check.find(script, "about"))
            check.string(*about, "/about", kMaxScriptBytes, false);
        if (const json* m = check.find(script, "memory")) {
            check.object(*m, "/memory", {"capacity_nodes", "max_capacity_nodes"});
            if (const json* v = check.find(*m, "capacity_nodes"))
                out.engine.voxel_state.capacity_nodes =
                    static_cast<uint32_t>(check.integer(*v, "/memory/capacity_nodes", 0, kMaxCapacityNodes));
            if (const json* v = check.find(*m, "max_capacity_nodes"))
                out.engine.memory.max_capacity_nodes = static_cast<uint64_t>(
                    check.integer(*v, "/memory/max_capacity_nodes", 0, kMaxCapacityNodes));
        }
        const json& commands = check.required(script, "", "commands");
        check.array(commands, "/commands", 0, kMaxScriptCommands);
        Brush brush;
        // Layers are numbered in the order the script creates them (a script runs on a new Engine),
        // and new_layer selects the layer it creates, as the Engine does.
        LayerId selected{0};
        uint32_t next_layer = 0;
        size_t segments = 0;
        for (size_t i = 0; i < commands.size(); ++i) {
            const std::string at = pointer_to("/commands", i);
            const json& c = commands[i];
            if (!c.is_object() || c.size() != 1)
                check.fail(at, "must be an object with one key (the command), not " +
                                   (c.is_object() ? std::to_string(c.size()) + " keys" : json_kind(c)));
            const std::string& op = c.begin().key();
            const json& v = c.begin().value();
            const std::string where = pointer_to(at, op);
            const size_t before = out.commands.size();
            if (op == "new_layer") {
                out.commands.push_back(r.new_layer(v, where));
                selected = LayerId{next_layer++};
            } else if (op == "brush") {
                brush = r.brush(v, brush, where);
                out.commands.push_back(SetBrush{brush});
            } else if (op == "select") {
                selected = r.layer(v, where);
                out.commands.push_back(SelectLayer{selected});
            } else if (op == "stroke") {
                check.object(v, where, {"points", "layer", "brush", "params", "weight", "orientation"});
                PaintSegment prototype;
                const json* layer = check.find(v, "layer");
                prototype.layer = layer ? r.layer(*layer, pointer_to(where, "layer")) : selected;
                const json* own_brush = check.find(v, "brush");
                prototype.brush = own_brush ? r.brush(*own_brush, brush, pointer_to(where, "brush")) : brush;
                // This stroke's parameters, for its (own or current) brush's tool.
                if (const json* p = check.find(v, "params")) {
                    if (own_brush && check.find(*own_brush, "params"))
                        check.fail(pointer_to(where, "params"),
                                   "give the stroke's \"params\" or its brush's, not both");
                    prototype.brush.params = r.params(*p, pointer_to(where, "params"), prototype.brush.tool);
                }
                if (const json* w = check.find(v, "weight"))
                    prototype.weight =
                        static_cast<float>(check.number(*w, pointer_to(where, "weight"), kUnit));
                if (const json* q = check.find(v, "orientation"))
                    prototype.orientation = r.quat(*q, pointer_to(where, "orientation"));
                const std::string at_points = pointer_to(where, "points");
                const json& points = check.required(v, where, "points");
                check.array(points, at_points, 1, kMaxStrokePoints);
                std::vector<glm::vec3> path;
                path.reserve(points.size());
                for (size_t p = 0; p < points.size(); ++p)
                    path.push_back(r.position(points[p], pointer_to(at_points, p)));
                try {
                    for (const PaintSegment& s :
                         stroke_segments(path, prototype, kMaxScriptSegments - segments))
                        out.commands.push_back(s);
                } catch (const std::invalid_argument& e) {
                    check.fail(at_points, std::string("with this stroke the script makes ") + e.what());
                }
                segments += out.commands.size() - before;
                ++out.strokes;
            } else if (op == "mirror") {
                out.commands.push_back(r.mirror(v, where));
            } else if (op == "move") {
                out.commands.push_back(r.move(v, where));
            } else if (op == "show" || op == "hide") {
                out.commands.push_back(SetLayerVisible{r.layer(v, where), op == "show"});
            } else if (op == "delete") {
                out.commands.push_back(DeleteLayer{r.layer(v, where)});
            } else {
                check.fail(where,
                           "unknown command \"" + printable(op, 40) +
                               "\" (new_layer, brush, select, stroke, mirror, move, show, hide, delete)");
            }
            out.sources.resize(out.commands.size(), static_cast<uint32_t>(i));
        }
        return out;
    } catch (const JsonInputError& e) {
        throw ReplayError(e.what());
    }
}

ReplayScript load_replay(const std::string& path) {
    json script;
    try {
        script = read_json_file(path, "the stroke script", kMaxScriptBytes);
    } catch (const std::exception& e) {  // not JSON, not a regular file, too large, unreadable
        throw ReplayError(e.what());
    }
    return parse_replay(script, path);
}

ReplayFileKind replay_file_kind(const std::string& path) {
    json j;
    try {
        j = read_json_file(path, "the file to replay", kMaxScriptBytes);
    } catch (const std::exception& e) {
        throw ReplayError(e.what());
    }
    if (j.is_object() && j.contains("polyvox_replay")) return ReplayFileKind::kStrokeScript;
    if (j.is_object() && j.contains("keys")) return ReplayFileKind::kInputTimeline;
    if (j.is_object() && j.contains("commands"))
        throw ReplayError(path +
                          ": not a PolyVox stroke script: it has \"commands\" but no \"polyvox_replay\" "
                          "version field (docs/replay.md)");
    throw ReplayError(path +
                      ": neither a stroke script (no \"polyvox_replay\" version field, docs/replay.md) "
                      "nor an input timeline (no \"keys\" array, docs/xr.md)" +
                      (j.is_object() ? std::string() : "; it is " + json_kind(j) + ", not an object"));
}

namespace {

// What the commands of one script command (a stroke's segments, or one other command) reported:
// printed once they are all run, so a stroke outside its layer is one line, not one per segment.
struct CommandReport {
    size_t source = std::numeric_limits<size_t>::max();
    const char* op = "";
    uint64_t commands = 0;
    uint64_t failed = 0;
    std::string first_error;
    std::vector<std::pair<std::string, uint64_t>> warnings;  // in order, each with its count

    void warn(const std::string& w) {
        for (auto& [text, count] : warnings)
            if (text == w) {
                ++count;
                return;
            }
        warnings.emplace_back(w, 1);
    }
    void print(const std::string& name, std::ostream& log) const {
        if (commands == 0) return;
        for (const auto& [text, count] : warnings)
            log << "warning: " << text << (count > 1 ? " (" + std::to_string(count) + " times)" : "") << '\n';
        if (failed == 0) return;
        log << "error: " << name << ": /commands/" << source << " (" << op << "): ";
        if (commands > 1) log << failed << " of " << commands << " segments refused, the first: ";
        log << first_error << '\n';
    }
};

}  // namespace

ReplaySummary replay(Engine& engine, const ReplayScript& script, std::ostream& log, bool progress) {
    ReplaySummary summary;
    summary.strokes = script.strokes;
    const auto start = std::chrono::steady_clock::now();
    size_t next_report = script.commands.size() / 10;
    CommandReport report;
    for (size_t i = 0; i < script.commands.size(); ++i) {
        const Command& command = script.commands[i];
        // A script built by hand may have no sources: then each command is its own.
        const size_t source = script.sources.size() == script.commands.size() ? script.sources[i] : i;
        if (source != report.source) {
            report.print(script.name, log);
            report = CommandReport{};
            report.source = source;
            report.op = script_op(command);
        }
        const CommandResult r = engine.run(command);
        ++summary.commands;
        ++report.commands;
        summary.segments += r.segments_applied;
        for (const std::string& w : r.warnings) report.warn(w);
        if (!r.ok) {
            ++summary.failed;
            if (report.failed++ == 0) report.first_error = r.error;
        }
        if (progress && i + 1 >= next_report && script.commands.size() > 20) {
            log << "replay: " << (100 * (i + 1) / script.commands.size()) << " % (" << i + 1 << " of "
                << script.commands.size() << " commands)\n";
            next_report += script.commands.size() / 10;
        }
    }
    report.print(script.name, log);
    // The script's last stroke has no command after it to close it.
    if (const auto w = engine.end_stroke()) log << "warning: " << *w << '\n';
    summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.used_nodes = engine.state().capacity() - engine.state().free_nodes();
    return summary;
}

void write_voxels_csv(Engine& engine, std::ostream& out) {
    const VoxelStateSnapshot snapshot = engine.state().snapshot();
    // One line a voxel is the point of this file, so its size follows the volume: refuse, before
    // writing a byte, a painting whose voxels would not fit (a SOLID block high in a deep tree).
    uint64_t voxels = 0;
    for (const Layer& layer : engine.layers())
        voxels +=
            count_filled_voxels(snapshot, engine.state().root(layer.svo), engine.state().depth(layer.svo));
    if (voxels > kMaxCsvVoxels)
        throw std::runtime_error("the painting fills " + std::to_string(voxels) +
                                 " voxels; a voxel CSV holds at most " + std::to_string(kMaxCsvVoxels) +
                                 " (export a mesh instead)");
    out << "layer,i,j,k,r,g,b,a\n";
    for (const Layer& layer : engine.layers())
        for (const LeafVoxel& v :
             leaf_voxels(snapshot, engine.state().root(layer.svo), engine.state().depth(layer.svo)))
            out << layer.id << ',' << v.i << ',' << v.j << ',' << v.k << ',' << (v.rgba & 0xFF) << ','
                << ((v.rgba >> 8) & 0xFF) << ',' << ((v.rgba >> 16) & 0xFF) << ',' << (v.rgba >> 24) << '\n';
}

}  // namespace pv::interchange
