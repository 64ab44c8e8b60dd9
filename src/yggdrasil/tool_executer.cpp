#include "polyvox/yggdrasil/tool_executer.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>

#include "polyvox/gpu/swept_tip.h"
#include "polyvox/gpu/tool_frontier.h"
#include "polyvox/yggdrasil/memory_manager.h"
#include "polyvox/yggdrasil/tool_program.h"

namespace pv {
namespace fs = std::filesystem;

namespace {

bool valid_tool_name(const std::string& name) {
    return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
        return std::islower(c) || std::isdigit(c) || c == '_';
    });
}

ToolInfo info_from(const std::string& name, const std::string& path, const std::string& source) {
    ToolHeader header = parse_tool_header(source, path);
    return ToolInfo{name, path, header.weight_mode, std::move(header.params)};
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

// A device buffer that only grows, for the work lists; its contents do not survive a growth.
struct GrowingBuffer {
    cl::Buffer buffer;
    size_t capacity = 0;  // elements
    void ensure(const cl::Runtime& rt, size_t count, size_t element_size, const char* what) {
        if (count <= capacity && buffer) return;
        const size_t grown = std::max<size_t>(count, 256);
        buffer = rt.buffer(grown * element_size, what);
        capacity = grown;
    }
};

// The segment's length and its tip's reach (the half diagonal of its half extents), in voxels.
struct StrokeReach {
    double tip = 0.0;
    double length = 0.0;
};

StrokeReach reach_of(const pv_stroke& s) {
    StrokeReach r;
    r.tip = std::sqrt(double(s.scale[0]) * s.scale[0] + double(s.scale[1]) * s.scale[1] +
                      double(s.scale[2]) * s.scale[2]);
    for (int k = 0; k < 3; ++k) r.length += double(s.p1[k] - s.p0[k]) * double(s.p1[k] - s.p0[k]);
    r.length = std::sqrt(r.length);
    return r;
}

// Cubes of `level` that may meet the swept tip: those overlapping its bounds (within the grid),
// those whose centres lie in the capsule grown by a cube's half diagonal and the descent's
// one-voxel margin, and all 8^level of them, whichever is fewest.
double frontier_bound(const pv_stroke& s, uint32_t depth, uint32_t level, const StrokeReach& reach) {
    const double grid = std::ldexp(1.0, static_cast<int>(depth));
    const double side = std::ldexp(1.0, static_cast<int>(depth - level));
    double box = 1.0;  // cubes of this level overlapping the bounds, within the grid
    for (int k = 0; k < 3; ++k) {
        const double lo = std::clamp(double(s.bounds_min[k]) - 1.0, 0.0, grid - 1e-3);
        const double hi = std::clamp(double(s.bounds_max[k]) + 1.0, 0.0, grid - 1e-3);
        box *= std::floor(hi / side) - std::floor(lo / side) + 1.0;
    }
    const double r = reach.tip + 0.8660254 * side + 1.0;
    const double capsule =
        (3.14159265 * r * r * reach.length + 4.18879020 * r * r * r) / (side * side * side) + 1.0;
    return std::min({box, std::ceil(capsule), std::ldexp(1.0, 3 * static_cast<int>(level))});
}

// Cubes of `level` that may cross the swept tip's surface: those whose centres lie within a
// cube's half diagonal and a margin of it, in a shell around the capsule of the tip's reach.
// Tools that stop at uniform interiors (add, remove, paint) descend into about these; a tool
// that descends everywhere (smooth) needs frontier_bound and grows the lists once.
double surface_bound(uint32_t depth, uint32_t level, const StrokeReach& reach) {
    const double side = std::ldexp(1.0, static_cast<int>(depth - level));
    const double half = 0.8660254 * side + 1.5;
    const double r = reach.tip + half;
    const double area = 4.0 * 3.14159265 * r * r + 2.0 * 3.14159265 * r * reach.length;
    return std::ceil(area * 2.0 * half / (side * side * side)) + 8.0;
}

// First capacities of the level pool and the apply list for a segment, in entries.
struct ListSizes {
    size_t pool = 0;
    size_t apply = 0;
};

// `surface`: sized for tools that stop at uniform interiors (a segment that needs more grows the
// lists and runs again); else for every cube that may meet the swept tip, for a segment that
// cannot run again (the journal off).
ListSizes list_sizes_for(const pv_stroke& s, bool surface) {
    const StrokeReach reach = reach_of(s);
    double pool = 0.0, every_level = 1.0;  // the root may be applied
    for (uint32_t level = 0; level < s.depth; ++level) {
        const double frontier = frontier_bound(s, s.depth, level, reach);
        pool += surface ? std::min(frontier, surface_bound(s.depth, level, reach)) : frontier;
        every_level += frontier_bound(s, s.depth, level + 1, reach);
    }
    // Every applied node is the child of a node descended into.
    const double apply = surface ? std::min(every_level, 4.0 * pool + 8.0) : every_level;
    constexpr double kMostFirstEntries = double(1u << 22);
    return {static_cast<size_t>(std::min(pool, kMostFirstEntries)),
            static_cast<size_t>(std::min(apply, kMostFirstEntries))};
}

}  // namespace

std::vector<ToolInfo> list_tools() {
    const fs::path dir = fs::path(pv::data_root()) / "kernels/tools";
    std::vector<ToolInfo> tools;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
        if (!entry.is_regular_file() || entry.path().extension() != ".cl") continue;
        const std::string name = entry.path().stem().string();
        if (!valid_tool_name(name)) continue;
        const std::string path = "kernels/tools/" + name + ".cl";
        try {
            tools.push_back(info_from(name, path, pv::read_data_file(path)));
        } catch (const ToolBuildError&) {
            tools.push_back(
                ToolInfo{name, path, WeightMode::kScalesTip, {}});  // load() reports the header's error
        }
    }
    std::sort(tools.begin(), tools.end(),
              [](const ToolInfo& a, const ToolInfo& b) { return a.name < b.name; });
    return tools;
}

ToolInfo tool_info(const std::string& name) {
    if (!valid_tool_name(name)) throw StrokeError("\"" + name + "\" is not a tool name (use a-z, 0-9 and _)");
    const std::string path = "kernels/tools/" + name + ".cl";
    if (!fs::is_regular_file(fs::path(pv::data_root()) / path)) {
        std::string known;
        for (const ToolInfo& t : list_tools()) known += (known.empty() ? "" : ", ") + t.name;
        throw StrokeError("unknown tool \"" + name + "\" (no " + path + "); tools: " + known);
    }
    return info_from(name, path, pv::read_data_file(path));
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
    const StrokeReach reach = reach_of(s);
    double need = 0.0;
    // Frontier entries at level l allocate the children at level l + 1: at most 8 each.
    for (uint32_t level = 0; level < depth; ++level)
        need += 8.0 * std::ceil(frontier_bound(s, depth, level, reach) / sets);
    return static_cast<uint32_t>(std::min(need, 4e9));
}

struct ToolExecuter::Impl {
    using Counters = std::array<uint32_t, PV_EXECUTER_COUNTERS>;
    // What the counters hold when a segment starts: no entries, no status, no shortest set yet.
    static constexpr Counters kCountersAtStart = [] {
        Counters c{};
        c[PV_COUNTER_SHORTEST_SET] = UINT32_MAX;
        c[PV_COUNTER_STATUS] = PV_STATUS_OK;
        return c;
    }();

    VoxelState& state;
    cl::Runtime& rt;
    ExecuterOptions options;
    MemoryManager memory{state};
    Journal journal;
    std::map<std::string, LoadedTool> tools;
    cl::Buffer stroke = rt.buffer(sizeof(pv_stroke), "stroke segment", CL_MEM_READ_ONLY);
    cl::Buffer counters = rt.buffer(sizeof(uint32_t) * PV_EXECUTER_COUNTERS, "executer counters");
    GrowingBuffer pool;        // pv_cube_ref: the nodes descended into, level after level
    GrowingBuffer apply_list;  // pv_cube_ref
    GrowingBuffer results;     // pv_node, one per apply-list entry
    uint32_t last_journal_entries = 0;
    uint32_t set_base = 0;      // heap set of work item 0 in the next segment
    uint32_t widest_items = 0;  // most busy work items of any launch in the last segment
    // The shortest heap set as the last applied segment left it (its counters say), so the next
    // one need not read the Heap Buffer; none after a rollback. Anything else that changes the
    // heap between segments can make it stale: too short only balances once more, too long is
    // caught by the balanced rerun of a segment that runs dry without balancing.
    std::optional<uint32_t> shortest_set;

    Impl(VoxelState& s, ExecuterOptions o)
        : state(s), rt(s.runtime()), options(o), journal(s, o.journal ? o.journal_entries : 1024u) {}

    const LoadedTool& load(const std::string& name) {
        if (auto found = tools.find(name); found != tools.end()) return found->second;
        return tools.emplace(name, build(name)).first->second;
    }

    // Builds the tool from its file as it is now; the loaded one (if any) is replaced only when
    // the new one builds.
    std::optional<std::string> reload(const std::string& name) {
        try {
            LoadedTool fresh = build(name);
            tools.insert_or_assign(name, std::move(fresh));
            return std::nullopt;
        } catch (const ToolBuildError& e) {
            const std::string what = e.what();
            return what.substr(0, what.find("\nbuild log:"));
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
    }

    LoadedTool build(const std::string& name) {
        // The header first: it is cheap, and a bad one need not wait for the compiler.
        ToolInfo info = tool_info(name);
        const std::string path = info.path;
        cl_program program = nullptr;
        try {
            // The same name and text as the ToolPrebuilder's, so its build is found in the cache.
            const ToolProgram injected = tool_program(name);
            program = rt.program_from_source(injected.name, injected.source);
        } catch (const BuildError& e) {
            throw ToolBuildError("tool \"" + name + "\" does not compile: " + first_error(e.log(), path) +
                                 "\nbuild log:\n" + e.log());
        }
        return LoadedTool{std::move(info), rt.kernel(program, "te_descend"), rt.kernel(program, "te_leaf"),
                          rt.kernel(program, "te_commit"), rt.kernel(program, "te_aggregate")};
    }

    Counters read_counters() const {
        Counters c{};
        rt.read(counters.get(), 0, sizeof(uint32_t) * c.size(), c.data());
        return c;
    }

    // The journal buffer and capacity as kernel arguments (a null buffer: no journal).
    cl_mem journal_buffer() const { return options.journal ? journal.entries() : nullptr; }
    uint32_t journal_capacity() const { return options.journal ? journal.capacity() : 0u; }

    // Whether the shortest heap set is below the estimate: from the last segment's counters, or
    // from one small read of the Heap Buffer.
    bool sets_short(uint32_t need_per_set) {
        if (!shortest_set) {
            std::vector<pv_heap_set> heap(state.heap_sets());
            rt.read(state.heap_buffer(), 0, sizeof(pv_heap_set) * heap.size(), heap.data());
            uint32_t shortest = UINT32_MAX;
            for (const pv_heap_set& h : heap) shortest = std::min(shortest, h.length);
            shortest_set = shortest;
        }
        return *shortest_set < need_per_set;
    }
    static constexpr uint32_t kPreStrokeBalancePasses = 4;

    // The lists' capacities for a segment: what earlier segments needed, what this one's bounds
    // suggest, or the options' first size.
    void size_lists(const pv_stroke& s) {
        const ListSizes want = options.list_entries ? ListSizes{options.list_entries, options.list_entries}
                                                    : list_sizes_for(s, options.journal);
        size_lists(want);
    }
    void size_lists(const ListSizes& want) {
        pool.ensure(rt, want.pool, sizeof(pv_cube_ref), "executer level pool");
        apply_list.ensure(rt, want.apply, sizeof(pv_cube_ref), "executer apply list");
        results.ensure(rt, apply_list.capacity, sizeof(pv_node), "executer results");
    }

    // One run of the segment's kernels, queued whole; the counters are read once, at the end.
    // The Heap Buffer is saved, and balancing (when asked) is journalled, so a rollback undoes it
    // along with the segment.
    Counters run_segment(const LoadedTool& tool, const pv_stroke& s, bool balance_first) {
        // kCountersAtStart is static, so the write need not wait.
        PV_CHECK_CL(clEnqueueWriteBuffer(rt.queue(), counters.get(), CL_FALSE, 0, sizeof kCountersAtStart,
                                         kCountersAtStart.data(), 0, nullptr, nullptr));
        if (options.journal) journal.begin();
        const cl_mem jbuf = journal_buffer();
        const uint32_t jcap = journal_capacity();
        if (balance_first) memory.balance_journalled(kPreStrokeBalancePasses, jbuf, jcap, counters.get());

        // As many work items as heap sets in every launch: the most any level can keep busy.
        const uint32_t items = state.heap_sets();
        // A CPU device runs a work group's items one after another: each takes a contiguous run
        // of a list (tool_executer.cl, pv_share_of), except in te_descend.
        const uint32_t contiguous = (rt.device().type & CL_DEVICE_TYPE_CPU) != 0 ? 1u : 0u;
        const auto pool_capacity = static_cast<uint32_t>(pool.capacity);
        const auto apply_capacity = static_cast<uint32_t>(apply_list.capacity);
        for (uint32_t level = 0; level < s.depth; ++level) {
            cl::set_args(tool.descend.get(), state.data_buffer(), state.heap_buffer(), stroke, pool.buffer,
                         pool_capacity, apply_list.buffer, apply_capacity, counters, level, items, jbuf, jcap,
                         set_base, state.heap_sets());
            rt.run(tool.descend.get(), items, "te_descend");
        }
        // Leaves: evaluate all against the old tree, then commit.
        cl::set_args(tool.leaf.get(), state.data_buffer(), stroke, apply_list.buffer, results.buffer, items,
                     contiguous, counters);
        rt.run(tool.leaf.get(), items, "te_leaf");
        cl::set_args(tool.commit.get(), state.data_buffer(), state.heap_buffer(), apply_list.buffer,
                     results.buffer, items, contiguous, counters, jbuf, jcap, set_base, state.heap_sets());
        rt.run(tool.commit.get(), items, "te_commit");
        // Up: deepest level first; every kernel returns at once if an earlier one failed.
        for (int level = static_cast<int>(s.depth) - 1; level >= 0; --level) {
            cl::set_args(tool.aggregate.get(), state.data_buffer(), state.heap_buffer(), pool.buffer,
                         static_cast<uint32_t>(level), items, contiguous, counters, jbuf, jcap, set_base,
                         state.heap_sets());
            rt.run(tool.aggregate.get(), items, "te_aggregate");
        }
        memory.queue_shortest_set(counters.get(), PV_COUNTER_SHORTEST_SET);
        return read_counters();
    }

    static uint64_t pool_entries(const Counters& c) {
        uint64_t n = 0;
        for (uint32_t level = 0; level <= PV_MAX_DEPTH; ++level) n += c[PV_COUNTER_LEVEL + level];
        return n;
    }

    void fill_stats(const Counters& c, uint32_t depth, StrokeStats& stats) {
        stats.levels = 1;
        uint32_t widest = c[PV_COUNTER_APPLY];
        for (uint32_t level = 0; level < depth; ++level) {
            const uint32_t count = c[PV_COUNTER_LEVEL + level];
            if (count > 0) stats.levels = level + 2;  // its children were asked too
            widest = std::max(widest, count);
        }
        stats.applied = c[PV_COUNTER_APPLY];
        stats.frontier_nodes = pool_entries(c) + stats.applied;
        stats.journal_entries = c[PV_COUNTER_JOURNAL];
        widest_items = std::min(widest, state.heap_sets());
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
        size_lists(s);

        // The journal doubles each time it overflows (2^11 times its size), and the lists grow.
        constexpr uint32_t kMaxAttempts = 12;
        for (uint32_t attempt = 1; attempt <= kMaxAttempts; ++attempt) {
            stats.attempts = attempt;
            Counters c{};
            try {
                c = run_segment(tool, s, stats.balanced_first);
            } catch (const cl::ClError& error) {
                // Put back what the kernels that did run wrote, then report the error itself. If
                // that fails too, say so: the state may hold half a segment.
                shortest_set.reset();
                if (!options.journal)
                    throw VoxelStateDamaged(std::string(error.what()) +
                                            "; with the journal off nothing could be rolled back");
                try {
                    journal.rollback(read_counters()[PV_COUNTER_JOURNAL]);
                } catch (const std::exception& rollback) {
                    throw VoxelStateDamaged(std::string(error.what()) +
                                            "; the rollback failed too: " + rollback.what());
                }
                throw;
            }
            fill_stats(c, s.depth, stats);
            const uint32_t status = c[PV_COUNTER_STATUS];
            const uint32_t journal_count = c[PV_COUNTER_JOURNAL];
            if (status == PV_STATUS_OK) {
                set_base = static_cast<uint32_t>((uint64_t{set_base} + widest_items) % state.heap_sets());
                if (options.journal)
                    journal.mark_changed(journal_count);
                else
                    state.mark_all_changed();
                shortest_set = c[PV_COUNTER_SHORTEST_SET];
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
            shortest_set.reset();
            if (status == PV_STATUS_OUT_OF_NODES) {
                // A set ran dry with the others unbalanced (the shortest set was stale, or the
                // estimate low): balance and try once more before asking for memory.
                if (!stats.balanced_first) {
                    stats.balanced_first = true;
                    continue;
                }
                stats.status = SegmentStatus::kNeedMemory;
                stats.changed = false;
                return stats;
            }
            // A list or the journal was too small. Work items stop at their first refused entry
            // and later levels do not run, so the counts are only lower bounds of the need: grow
            // to more than they say, at least double.
            const auto grown = [](size_t capacity, uint64_t need) {
                return static_cast<size_t>(std::max<uint64_t>(uint64_t{capacity} * 2, need + need / 4 + 64));
            };
            if (pool_entries(c) > pool.capacity || c[PV_COUNTER_APPLY] > apply_list.capacity)
                size_lists(ListSizes{
                    pool_entries(c) > pool.capacity ? grown(pool.capacity, pool_entries(c)) : pool.capacity,
                    c[PV_COUNTER_APPLY] > apply_list.capacity
                        ? grown(apply_list.capacity, c[PV_COUNTER_APPLY])
                        : apply_list.capacity});
            if (journal_count > journal.capacity())
                journal.reserve(static_cast<uint32_t>(
                    std::min<uint64_t>(uint64_t{std::max(journal_count, journal.capacity())} * 2, 1u << 30)));
        }
        throw std::runtime_error("a \"" + name + "\" segment overflowed its journal or work lists " +
                                 std::to_string(kMaxAttempts) + " times; it was rolled back");
    }
};

ToolExecuter::ToolExecuter(VoxelState& state, ExecuterOptions options)
    : impl_(std::make_unique<Impl>(state, options)) {}
ToolExecuter::~ToolExecuter() = default;

const ToolInfo& ToolExecuter::load(const std::string& name) { return impl_->load(name).info; }

std::optional<std::string> ToolExecuter::reload(const std::string& name) { return impl_->reload(name); }

StrokeStats ToolExecuter::apply(SvoId svo, const std::string& tool, pv_stroke stroke) {
    return impl_->apply(svo, tool, stroke);
}

JournalRecord ToolExecuter::last_journal() const {
    return impl_->journal.download(impl_->last_journal_entries);
}

}  // namespace pv
