// Scene files and export: save and open time and file size per million nodes (a sphere's octree,
// compacted, with surfaces and a colour gradient, as a painting has), opening into the Engine
// (packing, free lists, upload), and mesh export of assets/strokes/demo.json.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "bench_context.h"
#include "polyvox/gpu/surface.h"
#include "polyvox/interchange/mesh_export.h"
#include "polyvox/interchange/replay.h"
#include "polyvox/interchange/scene_io.h"

namespace pv::interchange {
namespace {

// A solid sphere of radius `r` leaf voxels in an SVO of depth `depth`, built as the Tool Executer
// leaves one: SOLID where a cube is inside, MIXED across the surface, leaves with surface bytes.
struct SphereBuilder {
    uint32_t depth;
    glm::vec3 centre;
    float r;
    std::vector<pv_node> nodes;

    static pv_node blank(uint8_t meta) {
        pv_node n{};
        n.meta = meta;
        for (uint32_t& c : n.child) c = PV_NONE;
        return n;
    }
    uint32_t colour(glm::vec3 p) const {
        const float c[4] = {p.x / float(1u << depth), p.y / float(1u << depth), 0.5f, 1.0f};
        return pv_pack_rgba8(c);
    }
    // Depth-first (children after their parent): also a valid compacted order.
    uint32_t build(uint32_t level, glm::vec3 lo) {
        const float size = float(1u << (depth - level));
        glm::vec3 far;
        for (int k = 0; k < 3; ++k)
            far[k] = std::abs(centre[k] - lo[k]) > std::abs(centre[k] - lo[k] - size) ? lo[k] : lo[k] + size;
        const uint32_t index = uint32_t(nodes.size());
        if (glm::length(far - centre) <= r) {
            nodes.push_back(blank(PV_META_SOLID));
            nodes[index].attr[PV_ATTR_COLOUR] = colour(lo);
            nodes[index].attr[PV_ATTR_COVERAGE] = PV_COVERAGE_FULL;
            return index;
        }
        if (level == depth) {
            const glm::vec3 p = lo + 0.5f - centre;
            pv_node n = blank(PV_META_SOLID);
            n.attr[PV_ATTR_COLOUR] = colour(lo);
            n.attr[PV_ATTR_COVERAGE] = PV_COVERAGE_FULL;
            const glm::vec3 normal = glm::normalize(p);
            pv_surface_encode(&normal.x, r - glm::length(p), n.surface);
            nodes.push_back(n);
            return index;
        }
        nodes.push_back(blank(PV_META_MIXED));
        nodes[index].attr[PV_ATTR_COLOUR] = colour(lo);
        nodes[index].attr[PV_ATTR_COVERAGE] = PV_COVERAGE_FULL / 2;
        for (uint32_t c = 0; c < 8; ++c) {
            const glm::vec3 child_lo = lo + 0.5f * size * glm::vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
            const float half = 0.5f * size;
            const glm::vec3 cn = glm::clamp(centre, child_lo, child_lo + half);
            const bool surface_or_inside = glm::length(cn - centre) <= r;
            const glm::vec3 cc = child_lo + (level + 1 == depth ? 0.5f : 0.0f);
            if (level + 1 == depth ? glm::length(cc - centre) <= r : surface_or_inside)
                nodes[index].child[c] = build(level + 1, child_lo);
        }
        return index;
    }
};

// A one-layer scene of about `target` nodes.
SceneData sphere_scene(uint64_t target) {
    const uint32_t depth = 11;
    float r = 64.0f;
    SphereBuilder b{depth, glm::vec3(1024.0f), r, {}};
    for (;;) {  // nodes grow with r^2: step the radius until the tree is large enough
        b.r = r;
        b.nodes.clear();
        b.build(0, glm::vec3(0.0f));
        if (b.nodes.size() >= target) break;
        r *= std::sqrt(float(target) / float(b.nodes.size())) * 1.02f;
    }
    SceneData s;
    SceneLayer l;
    l.layer.name = "Sphere";
    l.layer.voxel_size = 0.001f;
    l.depth = depth;
    l.nodes = std::move(b.nodes);
    s.layers.push_back(std::move(l));
    s.selected = LayerId{0};
    return s;
}

const SceneData& cached_sphere(uint64_t target) {
    static std::map<uint64_t, SceneData> cache;
    auto it = cache.find(target);
    if (it == cache.end()) it = cache.emplace(target, sphere_scene(target)).first;
    return it->second;
}

std::string bench_path(const char* name) { return (std::filesystem::temp_directory_path() / name).string(); }

void per_million(benchmark::State& st, uint64_t nodes, uint64_t bytes) {
    st.counters["nodes"] = double(nodes);
    st.counters["file_MiB"] = double(bytes) / (1 << 20);
    st.counters["bytes_per_node"] = double(bytes) / double(nodes);
    st.counters["s_per_Mnode"] =
        benchmark::Counter(double(nodes) / 1e6 * double(st.iterations()),
                           benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    st.SetItemsProcessed(int64_t(st.iterations() * nodes));
}

void BM_SceneSave(benchmark::State& st) {
    const SceneData& scene = cached_sphere(uint64_t(st.range(0)));
    const std::string path = bench_path("polyvox_bench_save.pvox");
    for (auto _ : st) save_scene(path, scene);
    per_million(st, scene.total_nodes(), std::filesystem::file_size(path));
    std::filesystem::remove(path);
}
BENCHMARK(BM_SceneSave)->Arg(1 << 20)->Arg(1 << 22)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SceneLoad(benchmark::State& st) {
    const SceneData& scene = cached_sphere(uint64_t(st.range(0)));
    const std::string path = bench_path("polyvox_bench_load.pvox");
    save_scene(path, scene);
    for (auto _ : st) benchmark::DoNotOptimize(load_scene(path));
    per_million(st, scene.total_nodes(), std::filesystem::file_size(path));
    std::filesystem::remove(path);
}
BENCHMARK(BM_SceneLoad)->Arg(1 << 20)->Arg(1 << 22)->Unit(benchmark::kMillisecond)->UseRealTime();

// load_scene + open_scene_into: the whole open, including the host-side validation and the upload.
void BM_SceneOpenIntoEngine(benchmark::State& st) {
    const SceneData& scene = cached_sphere(uint64_t(st.range(0)));
    const std::string path = bench_path("polyvox_bench_open.pvox");
    save_scene(path, scene);
    EngineDesc desc;
    desc.voxel_state.capacity_nodes = uint32_t(scene.total_nodes() * 2);
    Engine engine(bench::runtime(), desc);
    for (auto _ : st) open_scene_file(engine, path);
    per_million(st, scene.total_nodes(), std::filesystem::file_size(path));
    std::filesystem::remove(path);
}
BENCHMARK(BM_SceneOpenIntoEngine)->Arg(1 << 20)->Unit(benchmark::kMillisecond)->UseRealTime();

// The demo painting (assets/strokes/demo.json) replayed once, then exported to .glb.
void BM_ExportDemo(benchmark::State& st) {
    const ReplayScript script = load_replay(std::string(POLYVOX_SOURCE_DIR) + "/assets/strokes/demo.json");
    Engine engine(bench::runtime(), script.engine);
    std::ostringstream log;
    replay(engine, script, log, false);
    const SceneData scene = capture_scene(engine);
    const std::string path = bench_path("polyvox_bench_demo.glb");
    size_t triangles = 0, vertices = 0;
    for (auto _ : st) {
        const std::vector<Mesh> meshes = scene_meshes(scene);
        write_meshes(path, meshes);
        triangles = vertices = 0;
        for (const Mesh& m : meshes) {
            triangles += m.triangles();
            vertices += m.positions.size();
        }
    }
    st.counters["triangles"] = double(triangles);
    st.counters["vertices"] = double(vertices);
    st.counters["nodes"] = double(scene.total_nodes());
    st.counters["glb_MiB"] = double(std::filesystem::file_size(path)) / (1 << 20);
    std::filesystem::remove(path);
}
BENCHMARK(BM_ExportDemo)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
}  // namespace pv::interchange
BENCHMARK_MAIN();
