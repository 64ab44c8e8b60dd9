#include "polyvox/interchange/replay.h"

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "polyvox/interchange/controls.h"
#include "polyvox/voxel_state/leaf_voxels.h"

namespace pv::interchange {
namespace {

using json = nlohmann::json;

struct Reader {
    const std::string& name;

    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw ReplayError(name + ": " + (where.empty() ? "" : "at " + where + ": ") + what);
    }
    float number(const json& j, const std::string& where) const {
        if (!j.is_number()) fail(where, "expected a number, found " + std::string(j.type_name()));
        const double v = j.get<double>();
        if (!std::isfinite(v)) fail(where, "the number is not finite");
        return static_cast<float>(v);
    }
    template <int N>
    glm::vec<N, float> vec(const json& j, const std::string& where) const {
        if (!j.is_array() || j.size() != N)
            fail(where, "expected an array of " + std::to_string(N) + " numbers");
        glm::vec<N, float> v;
        for (int i = 0; i < N; ++i) v[i] = number(j[size_t(i)], where + "/" + std::to_string(i));
        return v;
    }
    glm::quat quat(const json& j, const std::string& where) const {
        const glm::vec4 v = vec<4>(j, where);  // w, x, y, z
        const glm::quat q(v[0], v[1], v[2], v[3]);
        if (glm::length(q) < 1e-6f) fail(where, "the quaternion is zero");
        return glm::normalize(q);
    }
    LayerId layer_id(const json& j, const std::string& where) const {
        if (!j.is_number_unsigned()) fail(where, "expected a layer number (0, 1, ...)");
        return LayerId{j.get<uint32_t>()};
    }
    const json& field(const json& obj, const char* key, const std::string& where) const {
        if (!obj.is_object() || !obj.contains(key)) fail(where, std::string("missing \"") + key + "\"");
        return obj.at(key);
    }

    Brush brush(const json& j, Brush b, const std::string& where) const {
        if (!j.is_object()) fail(where, "expected an object");
        if (j.contains("tool")) {
            if (!j["tool"].is_string()) fail(where + "/tool", "expected a tool name");
            b.tool = j["tool"].get<std::string>();
        }
        if (j.contains("size")) b.extent = glm::vec3(number(j["size"], where + "/size"));
        if (j.contains("extent")) b.extent = vec<3>(j["extent"], where + "/extent");
        if (j.contains("colour")) b.colour = vec<4>(j["colour"], where + "/colour");
        if (j.contains("params")) b.params = vec<4>(j["params"], where + "/params");
        if (j.contains("shape")) {
            const std::string shape = j["shape"].is_string() ? j["shape"].get<std::string>() : "";
            if (shape == "ellipsoid")
                b.shape = PV_TIP_ELLIPSOID;
            else if (shape == "box")
                b.shape = PV_TIP_BOX;
            else
                fail(where + "/shape", "expected \"ellipsoid\" or \"box\"");
        }
        if (!(b.extent.x > 0 && b.extent.y > 0 && b.extent.z > 0))
            fail(where, "the brush's extent must be positive");
        return b;
    }
};

}  // namespace

std::vector<PaintSegment> stroke_segments(const std::vector<glm::vec3>& points,
                                          const PaintSegment& prototype) {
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
        constexpr int kMaxScriptPieces = 1 << 16;
        const std::vector<PaintSegment> pieces =
            split_segment(s, prototype.orientation, max_length, kMaxScriptPieces);
        if (pieces.empty())
            throw std::invalid_argument("the stroke's points " + std::to_string(i - 1) + " and " +
                                        std::to_string(i) + " are too far apart for its tip (more than " +
                                        std::to_string(kMaxScriptPieces) + " pieces)");
        out.insert(out.end(), pieces.begin(), pieces.end());
    }
    return out;
}

ReplayScript parse_replay(const json& script, const std::string& name) {
    const Reader r{name};
    ReplayScript out;
    out.name = name;
    if (!script.is_object() || !script.contains("polyvox_replay"))
        r.fail("", "not a PolyVox stroke script (no \"polyvox_replay\" version field)");
    if (script["polyvox_replay"] != 1) r.fail("/polyvox_replay", "this PolyVox reads version 1 only");
    if (script.contains("memory")) {
        const json& m = script["memory"];
        if (m.contains("capacity_nodes"))
            out.engine.voxel_state.capacity_nodes =
                uint32_t(r.number(m["capacity_nodes"], "/memory/capacity_nodes"));
        if (m.contains("max_capacity_nodes"))
            out.engine.memory.max_capacity_nodes =
                uint64_t(r.number(m["max_capacity_nodes"], "/memory/max_capacity_nodes"));
    }
    for (const auto& [key, value] : script.items())
        if (key != "polyvox_replay" && key != "memory" && key != "commands" && key != "about")
            r.fail("/" + key, "unknown field (polyvox_replay, about, memory, commands)");
    const json& commands = r.field(script, "commands", "");
    if (!commands.is_array()) r.fail("/commands", "expected an array");
    Brush brush;
    // Layers are numbered in the order the script creates them (a script runs on a new Engine), and
    // new_layer selects the layer it creates, as the Engine does.
    LayerId selected{0};
    uint32_t next_layer = 0;
    for (size_t i = 0; i < commands.size(); ++i) {
        const std::string at = "/commands/" + std::to_string(i);
        const json& c = commands[i];
        if (!c.is_object() || c.size() != 1) r.fail(at, "expected an object with one key (the command)");
        const std::string op = c.begin().key();
        const json& v = c.begin().value();
        const std::string where = at + "/" + op;
        if (op == "new_layer") {
            CreateLayer l;
            if (v.contains("name")) l.name = v["name"].get<std::string>();
            if (v.contains("position")) l.position = r.vec<3>(v["position"], where + "/position");
            if (v.contains("orientation")) l.orientation = r.quat(v["orientation"], where + "/orientation");
            if (v.contains("voxel_size")) l.voxel_size = r.number(v["voxel_size"], where + "/voxel_size");
            if (v.contains("depth")) l.depth = uint32_t(r.number(v["depth"], where + "/depth"));
            out.commands.push_back(l);
            selected = LayerId{next_layer++};
        } else if (op == "brush") {
            brush = r.brush(v, brush, where);
            out.commands.push_back(SetBrush{brush});
        } else if (op == "select") {
            selected = r.layer_id(v, where);
            out.commands.push_back(SelectLayer{selected});
        } else if (op == "stroke") {
            PaintSegment prototype;
            prototype.layer = v.contains("layer") ? r.layer_id(v["layer"], where + "/layer") : selected;
            prototype.brush = v.contains("brush") ? r.brush(v["brush"], brush, where + "/brush") : brush;
            if (v.contains("weight")) prototype.weight = r.number(v["weight"], where + "/weight");
            if (v.contains("orientation"))
                prototype.orientation = r.quat(v["orientation"], where + "/orientation");
            const json& points = r.field(v, "points", where);
            if (!points.is_array() || points.empty())
                r.fail(where + "/points", "expected an array of [x, y, z] points");
            std::vector<glm::vec3> path;
            for (size_t p = 0; p < points.size(); ++p)
                path.push_back(r.vec<3>(points[p], where + "/points/" + std::to_string(p)));
            try {
                for (const PaintSegment& s : stroke_segments(path, prototype)) out.commands.push_back(s);
            } catch (const std::invalid_argument& e) {
                r.fail(where + "/points", e.what());
            }
            ++out.strokes;
        } else if (op == "mirror") {
            SetMirror m{r.layer_id(r.field(v, "layer", where), where + "/layer"), std::nullopt};
            if (v.contains("normal"))
                m.plane = MirrorPlane{
                    v.contains("point") ? r.vec<3>(v["point"], where + "/point") : glm::vec3(0.0f),
                    r.vec<3>(v["normal"], where + "/normal")};
            out.commands.push_back(m);
        } else if (op == "move") {
            TransformLayer t{r.layer_id(r.field(v, "layer", where), where + "/layer")};
            t.position = r.vec<3>(r.field(v, "position", where), where + "/position");
            t.orientation = v.contains("orientation") ? r.quat(v["orientation"], where + "/orientation")
                                                      : glm::quat(1, 0, 0, 0);
            t.voxel_size = r.number(r.field(v, "voxel_size", where), where + "/voxel_size");
            out.commands.push_back(t);
        } else if (op == "show" || op == "hide") {
            out.commands.push_back(SetLayerVisible{r.layer_id(v, where), op == "show"});
        } else if (op == "delete") {
            out.commands.push_back(DeleteLayer{r.layer_id(v, where)});
        } else {
            r.fail(at, "unknown command \"" + op +
                           "\" (new_layer, brush, select, stroke, mirror, move, show, hide, delete)");
        }
    }
    return out;
}

ReplayScript load_replay(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw ReplayError(path + ": cannot be opened");
    json script;
    try {
        script = json::parse(in);
    } catch (const json::exception& e) {
        throw ReplayError(path + ": not valid JSON: " + e.what());
    }
    try {
        return parse_replay(script, path);
    } catch (const json::exception& e) {
        throw ReplayError(path + ": " + e.what());
    }
}

ReplaySummary replay(Engine& engine, const ReplayScript& script, std::ostream& log, bool progress) {
    ReplaySummary summary;
    summary.strokes = script.strokes;
    const auto start = std::chrono::steady_clock::now();
    size_t next_report = script.commands.size() / 10;
    for (size_t i = 0; i < script.commands.size(); ++i) {
        const Command& command = script.commands[i];
        const CommandResult r = engine.run(command);
        ++summary.commands;
        summary.segments += r.segments_applied;
        for (const std::string& w : r.warnings) log << "warning: " << w << '\n';
        if (!r.ok) {
            ++summary.failed;
            log << "error: " << describe(command) << ": " << r.error << '\n';
        }
        if (progress && i + 1 >= next_report && script.commands.size() > 20) {
            log << "replay: " << (100 * (i + 1) / script.commands.size()) << " % (" << i + 1 << " of "
                << script.commands.size() << " commands)\n";
            next_report += script.commands.size() / 10;
        }
    }
    // The script's last stroke has no command after it to close it.
    if (const auto w = engine.end_stroke()) log << "warning: " << *w << '\n';
    summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.used_nodes = engine.state().capacity() - engine.state().free_nodes();
    return summary;
}

void write_voxels_csv(Engine& engine, std::ostream& out) {
    out << "layer,i,j,k,r,g,b,a\n";
    const VoxelStateSnapshot snapshot = engine.state().snapshot();
    for (const Layer& layer : engine.layers())
        for (const LeafVoxel& v :
             leaf_voxels(snapshot, engine.state().root(layer.svo), engine.state().depth(layer.svo)))
            out << layer.id << ',' << v.i << ',' << v.j << ',' << v.k << ',' << (v.rgba & 0xFF) << ','
                << ((v.rgba >> 8) & 0xFF) << ',' << ((v.rgba >> 16) & 0xFF) << ',' << (v.rgba >> 24) << '\n';
}

}  // namespace pv::interchange
