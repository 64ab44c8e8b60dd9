#include "polyvox/yggdrasil/tool_executer.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "polyvox/gpu/swept_tip.h"
#include "polyvox/gpu/tool_frontier.h"
#include "polyvox/yggdrasil/memory_manager.h"

namespace pv {
namespace fs = std::filesystem;

namespace {

constexpr const char* kToolMarker = "//@TOOL@";

bool valid_tool_name(const std::string& name) {
    return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
        return std::islower(c) || std::isdigit(c) || c == '_';
    });
}

WeightMode weight_mode_of(const std::string& source) {
    return source.find("@weight strength") != std::string::npos ? WeightMode::kStrength
                                                                : WeightMode::kScalesTip;
}

// The template with the tool pasted at the marker; #line keeps compiler messages in the tool's
// own file and lines.
std::string inject(const std::string& templ, const std::string& tool_source, const std::string& tool_path) {
    const size_t marker = templ.find(kToolMarker);
    if (marker == std::string::npos)
        throw std::runtime_error("kernels/tool_executer.cl has lost its " + std::string(kToolMarker) +
                                 " marker");
    const size_t marker_line =
        1 + static_cast<size_t>(std::count(templ.begin(), templ.begin() + marker, '\n'));
    const size_t rest = templ.find('\n', marker);
    return templ.substr(0, marker) + "#line 1 \"" + tool_path + "\"\n" + tool_source + "\n#line " +
           std::to_string(marker_line + 1) + " \"kernels/tool_executer.cl\"\n" +
           (rest == std::string::npos ? std::string() : templ.substr(rest + 1));
}

// The first error in a build log: "kernels/tools/x.cl:12:5: error: ..." (clang) or
// "error: kernels/tools/x.cl:12:5: ..." (PoCL).
std::string first_error(const std::string& log, const std::string& tool_path) {
    const std::regex line_re(std::regex_replace(tool_path, std::regex(R"([.\\/])"), R"(\$&)") +
                             R"(:(\d+):(\d+): (?:error: )?([^\n]*))");
    std::smatch m;
    if (std::regex_search(log, m, line_re))
        return tool_path + " line " + m[1].str() + ", column " + m[2].str() + ": " + m[3].str();
    const size_t error = log.find("error:");
    if (error != std::string::npos) return log.substr(error, log.find('\n', error) - error);
    return "see the build log";
}

struct LoadedTool {
    ToolInfo info;
    cl::Kernel descend, leaf, commit, aggregate;
};

// A device buffer that only grows, for the per-level lists. `keep` elements survive a growth.
struct GrowingBuffer {
    cl::Buffer buffer;
    size_t capacity = 0;  // elements
    void ensure(const cl::Runtime& rt, size_t count, size_t element_size, const char* what, size_t keep = 0) {
        if (count <= capacity) return;
        const size_t grown = std::max<size_t>(count, std::max<size_t>(capacity * 2, 256));
        cl::Buffer bigger = rt.buffer(grown * element_size, what);
        if (keep > 0)
            PV_CHECK_CL(clEnqueueCopyBuffer(rt.queue(), buffer.get(), bigger.get(), 0, 0, keep * element_size,
                                            0, nullptr, nullptr));
        buffer = std::move(bigger);
        capacity = grown;
    }
};

}  // namespace

std::vector<ToolInfo> list_tools() {
    const fs::path dir = fs::path(pv::data_root()) / "kernels/tools";
    std::vector<ToolInfo> tools;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
        if (!entry.is_regular_file() || entry.path().extension() != ".cl") continue;
        const std::string name = entry.path().stem().string();
        if (!valid_tool_name(name)) continue;
        const std::string path = "kernels/tools/" + name + ".cl";
        tools.push_back({name, path, weight_mode_of(pv::read_data_file(path))});
    }
    std::sort(tools.begin(), tools.end(),
              [](const ToolInfo& a, const ToolInfo& b) { return a.name < b.name; });
    return tools;
}

const char* to_string(SegmentStatus status) {
    switch (status) {
        case SegmentStatus::kApplied:
            return "applied";
        case SegmentStatus::kUnchanged:
            return "unchanged";
        case SegmentStatus::kNeedMemory:
            return "need memory";
    }
    return "?";
}

uint32_t estimate_nodes_per_set(const pv_stroke& s, uint32_t depth, uint32_t sets) {
    if (!(s.scale[3] > 0.0f) || sets == 0) return 0;
    const double grid = std::ldexp(1.0, static_cast<int>(depth));
    const double tip = std::sqrt(double(s.scale[0]) * s.scale[0] + double(s.scale[1]) * s.scale[1] +
                                 double(s.scale[2]) * s.scale[2]);
    double length = 0.0;
    for (int k = 0; k < 3; ++k) length += double(s.p1[k] - s.p0[k]) * double(s.p1[k] - s.p0[k]);
    length = std::sqrt(length);
    double need = 0.0;
    // Frontier entries at level l allocate the children at level l + 1: at most 8 each.
    for (uint32_t level = 0; level < depth; ++level) {
        const double side = std::ldexp(1.0, static_cast<int>(depth - level));
        double box = 1.0;  // cubes of this level overlapping the bounds, within the grid
        for (int k = 0; k < 3; ++k) {
            const double lo = std::clamp(double(s.bounds_min[k]) - 1.0, 0.0, grid - 1e-3);
            const double hi = std::clamp(double(s.bounds_max[k]) + 1.0, 0.0, grid - 1e-3);
            box *= std::floor(hi / side) - std::floor(lo / side) + 1.0;
        }
        // Cubes overlapping the swept tip have their centres in the capsule grown by a cube's
        // half diagonal (and the descent's one-voxel margin).
        const double r = tip + 0.8660254 * side + 1.0;
        const double capsule =
            (3.14159265 * r * r * length + 4.18879020 * r * r * r) / (side * side * side) + 1.0;
        const double frontier =
            std::min({box, std::ceil(capsule), std::ldexp(1.0, 3 * static_cast<int>(level))});
        need += 8.0 * std::ceil(frontier / sets);
    }
    return static_cast<uint32_t>(std::min(need, 4e9));
}

struct ToolExecuter::Impl {
    VoxelState& state;
    cl::Runtime& rt;
    ExecuterOptions options;
    MemoryManager memory{state};
    Journal journal;
    std::map<std::string, LoadedTool> tools;
    cl::Buffer stroke = rt.buffer(sizeof(pv_stroke), "stroke segment", CL_MEM_READ_ONLY);
    cl::Buffer counters = rt.buffer(sizeof(uint32_t) * PV_COUNTER_COUNT, "executer counters");
    std::vector<GrowingBuffer> levels;     // pv_cube_ref per level
    std::vector<GrowingBuffer> decisions;  // uchar per level entry
    GrowingBuffer apply_list;              // pv_cube_ref
    GrowingBuffer results;                 // pv_node
    uint32_t last_journal_entries = 0;
    uint32_t set_base = 0;      // heap set of work item 0 in the next segment
    uint32_t widest_items = 0;  // most work items of any launch in the current segment

    Impl(VoxelState& s, ExecuterOptions o)
        : state(s), rt(s.runtime()), options(o), journal(s, o.journal ? o.journal_entries : 1024u) {}

    const LoadedTool& load(const std::string& name) {
        if (auto found = tools.find(name); found != tools.end()) return found->second;
        if (!valid_tool_name(name))
            throw StrokeError("\"" + name + "\" is not a tool name (use a-z, 0-9 and _)");
        const std::string path = "kernels/tools/" + name + ".cl";
        if (!fs::is_regular_file(fs::path(pv::data_root()) / path)) {
            std::string known;
            for (const ToolInfo& t : list_tools()) known += (known.empty() ? "" : ", ") + t.name;
            throw StrokeError("unknown tool \"" + name + "\" (no " + path + "); tools: " + known);
        }
        const std::string source = pv::read_data_file(path);
        cl_program program = nullptr;
        try {
            program = rt.program_from_source(
                path, inject(pv::read_data_file("kernels/tool_executer.cl"), source, path));
        } catch (const BuildError& e) {
            throw ToolBuildError("tool \"" + name + "\" does not compile: " + first_error(e.log(), path) +
                                 "\nbuild log:\n" + e.log());
        }
        LoadedTool tool{{name, path, weight_mode_of(source)},
                        rt.kernel(program, "te_descend"),
                        rt.kernel(program, "te_leaf"),
                        rt.kernel(program, "te_commit"),
                        rt.kernel(program, "te_aggregate")};
        return tools.emplace(name, std::move(tool)).first->second;
    }

    std::array<uint32_t, PV_COUNTER_COUNT> read_counters() const {
        std::array<uint32_t, PV_COUNTER_COUNT> c{};
        rt.read(counters.get(), 0, sizeof(uint32_t) * c.size(), c.data());
        return c;
    }

    uint32_t items_for(size_t count) const {
        return static_cast<uint32_t>(std::min<size_t>(count, state.heap_sets()));
    }

    // The journal buffer and capacity as kernel arguments (a null buffer: no journal).
    cl_mem journal_buffer() const { return options.journal ? journal.entries() : nullptr; }
    uint32_t journal_capacity() const { return options.journal ? journal.capacity() : 0u; }

    // Whether the shortest heap set is below the estimate (one small read of the Heap Buffer).
    bool sets_short(uint32_t need_per_set) const {
        std::vector<pv_heap_set> heap(state.heap_sets());
        rt.read(state.heap_buffer(), 0, sizeof(pv_heap_set) * heap.size(), heap.data());
        uint32_t shortest = UINT32_MAX;
        for (const pv_heap_set& h : heap) shortest = std::min(shortest, h.length);
        return shortest < need_per_set;
    }
    static constexpr uint32_t kPreStrokeBalancePasses = 4;

    // One run of the segment's kernels. Returns the status and fills the journal count.
    // The Heap Buffer is saved, and balancing (when asked) is journalled, so a rollback undoes it
    // along with the segment.
    uint32_t run_segment(const LoadedTool& tool, const pv_stroke& s, bool balance_first, StrokeStats& stats,
                         uint32_t& journal_count) {
        const uint32_t zero_counters[PV_COUNTER_COUNT] = {0, 0, PV_STATUS_OK, 0};
        rt.write(counters.get(), 0, sizeof zero_counters, zero_counters);
        widest_items = 0;
        if (options.journal) journal.begin();
        const cl_mem jbuf = journal_buffer();
        const uint32_t jcap = journal_capacity();
        if (balance_first) memory.balance_journalled(kPreStrokeBalancePasses, jbuf, jcap, counters.get());

        if (levels.size() < s.depth + 1) {
            levels.resize(s.depth + 1);
            decisions.resize(s.depth + 1);
        }
        const pv_cube_ref root{s.root, 0, 0, 0, 0};
        levels[0].ensure(rt, 1, sizeof(pv_cube_ref), "executer level 0");
        rt.write(levels[0].buffer.get(), 0, sizeof root, &root);

        // Down: one level per launch; the host learns each level's size before the next.
        std::vector<uint32_t> level_counts{1};
        uint32_t apply_count = 0;
        stats.levels = 0;
        stats.frontier_nodes = 0;
        stats.applied = 0;
        std::array<uint32_t, PV_COUNTER_COUNT> c{};
        for (uint32_t level = 0; level <= s.depth && level_counts[level] > 0; ++level) {
            const uint32_t count = level_counts[level];
            const uint32_t next = std::min(level + 1, s.depth);
            levels[next].ensure(rt, level == s.depth ? 1 : size_t{count} * 8, sizeof(pv_cube_ref),
                                "executer level");
            decisions[level].ensure(rt, count, 1, "executer decisions");
            apply_list.ensure(rt, size_t{apply_count} + count, sizeof(pv_cube_ref), "executer apply list",
                              apply_count);
            const uint32_t reset = 0;
            rt.write(counters.get(), sizeof(uint32_t) * PV_COUNTER_NEXT_LEVEL, sizeof reset, &reset);
            const uint32_t items = items_for(count);
            cl::set_args(tool.descend.get(), state.data_buffer(), state.heap_buffer(), stroke,
                         levels[level].buffer, count, decisions[level].buffer, levels[next].buffer,
                         apply_list.buffer, counters, items, jbuf, jcap, set_base, state.heap_sets());
            widest_items = std::max(widest_items, items);
            rt.run(tool.descend.get(), items, "te_descend");
            c = read_counters();
            stats.levels = level + 1;
            stats.frontier_nodes += count;
            apply_count = c[PV_COUNTER_APPLY];
            if (c[PV_COUNTER_STATUS] != PV_STATUS_OK) break;
            level_counts.push_back(level == s.depth ? 0 : c[PV_COUNTER_NEXT_LEVEL]);
        }
        if (c[PV_COUNTER_STATUS] != PV_STATUS_OK) {
            journal_count = c[PV_COUNTER_JOURNAL];
            return c[PV_COUNTER_STATUS];
        }

        // Leaves: evaluate all against the old tree, then commit.
        if (apply_count > 0) {
            results.ensure(rt, apply_count, sizeof(pv_node), "executer results");
            const uint32_t items = items_for(apply_count);
            cl::set_args(tool.leaf.get(), state.data_buffer(), stroke, apply_list.buffer, apply_count,
                         results.buffer, items, counters);
            rt.run(tool.leaf.get(), items, "te_leaf");
            cl::set_args(tool.commit.get(), state.data_buffer(), state.heap_buffer(), apply_list.buffer,
                         apply_count, results.buffer, items, counters, jbuf, jcap, set_base,
                         state.heap_sets());
            rt.run(tool.commit.get(), items, "te_commit");
            stats.applied = apply_count;
        }

        // Up: deepest level first; every kernel returns at once if an earlier one failed.
        for (int level = static_cast<int>(stats.levels) - 1; level >= 0; --level) {
            const uint32_t count = level_counts[static_cast<size_t>(level)];
            const uint32_t items = items_for(count);
            cl::set_args(tool.aggregate.get(), state.data_buffer(), state.heap_buffer(), levels[level].buffer,
                         count, decisions[level].buffer, items, counters, jbuf, jcap, set_base,
                         state.heap_sets());
            rt.run(tool.aggregate.get(), items, "te_aggregate");
        }
        c = read_counters();
        journal_count = c[PV_COUNTER_JOURNAL];
        return c[PV_COUNTER_STATUS];
    }

    StrokeStats apply(SvoId svo, const std::string& name, pv_stroke s) {
        const LoadedTool& tool = load(name);
        s.root = state.root(svo);
        s.depth = state.depth(svo);
        prepare_stroke(s, tool.info.weight_mode);

        StrokeStats stats;
        const float side = static_cast<float>(1u << s.depth);
        for (int k = 0; k < 3; ++k)
            if (s.bounds_max[k] < 0.0f || s.bounds_min[k] > side || s.bounds_min[k] > s.bounds_max[k])
                return stats;

        stats.estimated_nodes_per_set = estimate_nodes_per_set(s, s.depth, state.heap_sets());
        stats.balanced_first = sets_short(stats.estimated_nodes_per_set);
        rt.write(stroke.get(), 0, sizeof s, &s);

        constexpr uint32_t kMaxAttempts = 12;  // the journal doubles each time: 2^11 times its size
        for (uint32_t attempt = 1; attempt <= kMaxAttempts; ++attempt) {
            stats.attempts = attempt;
            uint32_t journal_count = 0;
            uint32_t status = PV_STATUS_OK;
            try {
                status = run_segment(tool, s, stats.balanced_first, stats, journal_count);
            } catch (const cl::ClError& error) {
                // Put back what the kernels that did run wrote, then report the error itself. If
                // that fails too, say so: the state may hold half a segment.
                if (!options.journal)
                    throw VoxelStateDamaged(std::string(error.what()) +
                                            "; with the journal off nothing could be rolled back");
                try {
                    const std::array<uint32_t, PV_COUNTER_COUNT> c = read_counters();
                    journal.rollback(c[PV_COUNTER_JOURNAL]);
                } catch (const std::exception& rollback) {
                    throw VoxelStateDamaged(std::string(error.what()) +
                                            "; the rollback failed too: " + rollback.what());
                }
                throw;
            }
            stats.journal_entries = journal_count;
            if (status == PV_STATUS_OK) {
                set_base = static_cast<uint32_t>((uint64_t{set_base} + widest_items) % state.heap_sets());
                if (options.journal)
                    journal.mark_changed(journal_count);
                else
                    state.mark_all_changed();
                last_journal_entries = journal_count;
                stats.changed = stats.applied > 0;
                stats.status = stats.changed ? SegmentStatus::kApplied : SegmentStatus::kUnchanged;
                return stats;
            }
            if (!options.journal)
                throw std::runtime_error("a \"" + name + "\" segment failed (status " +
                                         std::to_string(status) +
                                         ") with the journal off: the Voxel State is half-applied");
            journal.rollback(journal_count);
            last_journal_entries = 0;
            if (status == PV_STATUS_OUT_OF_NODES) {
                stats.status = SegmentStatus::kNeedMemory;
                stats.changed = false;
                return stats;
            }
            // The journal was too small. Work items stop at their first refused entry, so the
            // count is only a lower bound of the need: double.
            journal.reserve(static_cast<uint32_t>(
                std::min<uint64_t>(uint64_t{std::max(journal_count, journal.capacity())} * 2, 1u << 30)));
        }
        throw std::runtime_error("a \"" + name + "\" segment overflowed its journal " +
                                 std::to_string(kMaxAttempts) + " times; it was rolled back");
    }
};

ToolExecuter::ToolExecuter(VoxelState& state, ExecuterOptions options)
    : impl_(std::make_unique<Impl>(state, options)) {}
ToolExecuter::~ToolExecuter() = default;

const ToolInfo& ToolExecuter::load(const std::string& name) { return impl_->load(name).info; }

StrokeStats ToolExecuter::apply(SvoId svo, const std::string& tool, pv_stroke stroke) {
    return impl_->apply(svo, tool, stroke);
}

JournalRecord ToolExecuter::last_journal() const {
    return impl_->journal.download(impl_->last_journal_entries);
}

}  // namespace pv
