// bench_openvdb — OpenVDB as a CPU baseline for PolyVox's edits: the cost of writing a brush dab
// or a short stroke segment of solid, coloured voxels into a sparse grid, next to the CPU
// reference (pv::reference::ReferenceSvo) doing the same edit.
//
// Every benchmark writes the same voxels: leaf voxel (i, j, k) has its centre at (i + 0.5, j + 0.5,
// k + 0.5) and is written when that centre lies within r of the dab's centre (a ball) or of the
// segment (a capsule). Centres on voxel corners keep every voxel centre off the boundary, so the
// float tests here and pv_swept_contains() agree exactly; each benchmark reports its voxel count
// and the setup checks that they match.
//
//   BM_VdbDab/r, BM_VdbSegment/r                 one thread, one ValueAccessor, a new Grid<UInt32Tree>
//                                                (packed RGBA8) each iteration
//   BM_VdbDabParallelSlabs/r, ...Segment...      tbb::parallel_reduce over x slabs of whole leaf nodes:
//                                                a grid and accessor per stolen task, merged with
//                                                Tree::merge (time = wall clock)
//   BM_ReferenceDab/r, BM_ReferenceSegment/r     ReferenceSvo::apply("add") on a new depth-8 SVO
//   BM_VdbSphere100Prune                         memUsage() of a solid sphere of radius 100 before and
//                                                after tools::prune (once)
//
// items_per_second is voxels written per second.
#include <benchmark/benchmark.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Prune.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "polyvox/gpu/surface.h"
#include "polyvox/yggdrasil/reference_tools.h"

namespace {

// OpenVDB 10 declares UInt32Tree but no grid alias for it (the type is not registered for I/O,
// which nothing here needs).
using UInt32Grid = openvdb::Grid<openvdb::UInt32Tree>;

constexpr uint32_t kDepth = 8;     // the reference SVO: 256^3 voxels
constexpr float kCentre = 128.0f;  // on voxel corners: no voxel centre lies on a shape's surface
constexpr float kSegmentLength = 20.0f;

uint32_t colour() {
    const float c[4] = {0.8f, 0.4f, 0.2f, 1.0f};
    return pv_pack_rgba8(c);
}

// A ball (p0 == p1) or a capsule of radius r about the segment p0..p1 along x.
struct Shape {
    float p0[3], p1[3], r;

    static Shape dab(float r) { return {{kCentre, kCentre, kCentre}, {kCentre, kCentre, kCentre}, r}; }
    static Shape segment(float r) {
        const float h = 0.5f * kSegmentLength;
        return {{kCentre - h, kCentre, kCentre}, {kCentre + h, kCentre, kCentre}, r};
    }

    // Voxel index bounds [lo, hi] along axis a of the shape's box.
    int lo(int a) const { return static_cast<int>(std::floor(std::min(p0[a], p1[a]) - r)); }
    int hi(int a) const { return static_cast<int>(std::ceil(std::max(p0[a], p1[a]) + r)); }

    bool contains(int i, int j, int k) const {
        const float x = static_cast<float>(i) + 0.5f - p0[0], y = static_cast<float>(j) + 0.5f - p0[1],
                    z = static_cast<float>(k) + 0.5f - p0[2];
        const float ax = p1[0] - p0[0], ay = p1[1] - p0[1], az = p1[2] - p0[2];
        const float ab2 = ax * ax + ay * ay + az * az;
        const float t = ab2 > 0.0f ? std::clamp((x * ax + y * ay + z * az) / ab2, 0.0f, 1.0f) : 0.0f;
        const float dx = x - t * ax, dy = y - t * ay, dz = z - t * az;
        return dx * dx + dy * dy + dz * dz <= r * r;
    }

    pv_stroke stroke() const {
        pv_stroke s = pv::make_stroke(p0[0], p0[1], p0[2], p1[0], p1[1], p1[2], 2.0f * r);
        const float c[4] = {0.8f, 0.4f, 0.2f, 1.0f};
        std::copy(c, c + 4, s.colour);
        return s;
    }
};

// Writes the shape's voxels with x in [i0, i1) through one accessor; returns how many.
uint64_t fill(UInt32Grid& grid, const Shape& shape, int i0, int i1, uint32_t rgba) {
    UInt32Grid::Accessor acc = grid.getAccessor();
    uint64_t written = 0;
    for (int i = i0; i < i1; ++i)
        for (int j = shape.lo(1); j <= shape.hi(1); ++j)
            for (int k = shape.lo(2); k <= shape.hi(2); ++k)
                if (shape.contains(i, j, k)) {
                    acc.setValueOn(openvdb::Coord(i, j, k), rgba);
                    ++written;
                }
    return written;
}

// parallel_reduce over slabs of whole leaf nodes (8 voxels along x), so no leaf node is written by
// two tasks and Tree::merge only moves nodes. A body (and its grid) is made only when a task is
// stolen, so there are about as many grids as threads, not as slabs.
struct SlabFill {
    const Shape* shape;
    uint32_t rgba;
    UInt32Grid::Ptr grid = UInt32Grid::create(0u);
    uint64_t written = 0;

    SlabFill(const Shape* s, uint32_t c) : shape(s), rgba(c) {}
    SlabFill(SlabFill& other, tbb::split) : shape(other.shape), rgba(other.rgba) {}
    void operator()(const tbb::blocked_range<int>& leaves) {
        const int i0 = std::max(shape->lo(0), leaves.begin() * 8),
                  i1 = std::min(shape->hi(0) + 1, leaves.end() * 8);
        written += fill(*grid, *shape, i0, i1, rgba);
    }
    void join(SlabFill& other) {
        grid->tree().merge(other.grid->tree());  // disjoint leaf nodes: MERGE_ACTIVE_STATES moves them
        written += other.written;
    }
};

UInt32Grid::Ptr fill_parallel(const Shape& shape, uint32_t rgba, uint64_t* written) {
    SlabFill body(&shape, rgba);
    const int first = shape.lo(0) >> 3, last = shape.hi(0) >> 3;  // arithmetic shift: floor(x / 8)
    tbb::parallel_reduce(tbb::blocked_range<int>(first, last + 1, 1), body);
    *written = body.written;
    return body.grid;
}

uint64_t reference_count(const Shape& shape) {
    pv::reference::ReferenceSvo svo(kDepth);
    svo.apply("add", shape.stroke());
    return svo.size();
}

// The VDB shapes and the reference must write the same voxels, or the comparison means nothing.
void check_same_voxels(benchmark::State& state, const Shape& shape, uint64_t written) {
    const uint64_t reference = reference_count(shape);
    if (reference != written) {
        std::fprintf(stderr, "bench_openvdb: the OpenVDB fill wrote %llu voxels, the reference %llu\n",
                     static_cast<unsigned long long>(written), static_cast<unsigned long long>(reference));
        state.SkipWithError("OpenVDB and the reference disagree on the voxels");
    }
}

void report(benchmark::State& state, uint64_t written, const UInt32Grid& grid) {
    state.SetItemsProcessed(static_cast<int64_t>(written * state.iterations()));
    state.counters["voxels"] = static_cast<double>(written);
    state.counters["active"] = static_cast<double>(grid.activeVoxelCount());
    state.counters["leaf_nodes"] = static_cast<double>(grid.tree().leafCount());
    state.counters["mem_bytes"] = static_cast<double>(grid.memUsage());
}

template <Shape (*Make)(float)>
void BM_Vdb(benchmark::State& state) {
    const Shape shape = Make(static_cast<float>(state.range(0)));
    const uint32_t rgba = colour();
    uint64_t written = 0;
    for (auto _ : state) {
        UInt32Grid::Ptr grid = UInt32Grid::create(0u);  // freed within the iteration
        written = fill(*grid, shape, shape.lo(0), shape.hi(0) + 1, rgba);
        benchmark::DoNotOptimize(grid.get());
    }
    UInt32Grid::Ptr grid = UInt32Grid::create(0u);
    fill(*grid, shape, shape.lo(0), shape.hi(0) + 1, rgba);
    check_same_voxels(state, shape, written);
    report(state, written, *grid);
}

template <Shape (*Make)(float)>
void BM_VdbParallelSlabs(benchmark::State& state) {
    const Shape shape = Make(static_cast<float>(state.range(0)));
    const uint32_t rgba = colour();
    uint64_t written = 0;
    for (auto _ : state) {
        UInt32Grid::Ptr grid = fill_parallel(shape, rgba, &written);
        benchmark::DoNotOptimize(grid.get());
    }
    UInt32Grid::Ptr grid = fill_parallel(shape, rgba, &written);
    check_same_voxels(state, shape, written);
    if (static_cast<uint64_t>(grid->activeVoxelCount()) != written)
        state.SkipWithError("the merged grid lost voxels");
    report(state, written, *grid);
}

template <Shape (*Make)(float)>
void BM_Reference(benchmark::State& state) {
    const Shape shape = Make(static_cast<float>(state.range(0)));
    const pv_stroke stroke = shape.stroke();
    pv::reference::ReferenceStats stats;
    for (auto _ : state) {
        pv::reference::ReferenceSvo svo(kDepth);
        stats = svo.apply("add", stroke);
        benchmark::DoNotOptimize(svo.size());
    }
    state.SetItemsProcessed(static_cast<int64_t>(stats.written * state.iterations()));
    state.counters["voxels"] = static_cast<double>(stats.written);
    state.counters["visited"] = static_cast<double>(stats.visited);
}

void BM_VdbSphere100Prune(benchmark::State& state) {
    const Shape shape = Shape::dab(100.0f);
    uint64_t written = 0;
    size_t before = 0, after = 0, leaves_before = 0, leaves_after = 0, tiles_after = 0;
    for (auto _ : state) {
        UInt32Grid::Ptr grid = UInt32Grid::create(0u);
        written = fill(*grid, shape, shape.lo(0), shape.hi(0) + 1, colour());
        before = grid->memUsage();
        leaves_before = grid->tree().leafCount();
        openvdb::tools::prune(grid->tree());  // constant leaf nodes become tiles
        after = grid->memUsage();
        leaves_after = grid->tree().leafCount();
        tiles_after = static_cast<size_t>(grid->tree().activeTileCount());
    }
    state.SetItemsProcessed(static_cast<int64_t>(written * state.iterations()));
    state.counters["voxels"] = static_cast<double>(written);
    state.counters["mem_before_prune"] = static_cast<double>(before);
    state.counters["mem_after_prune"] = static_cast<double>(after);
    state.counters["leaf_nodes_before"] = static_cast<double>(leaves_before);
    state.counters["leaf_nodes_after"] = static_cast<double>(leaves_after);
    state.counters["active_tiles_after"] = static_cast<double>(tiles_after);
    state.counters["bytes_per_voxel_before"] = static_cast<double>(before) / static_cast<double>(written);
    state.counters["bytes_per_voxel_after"] = static_cast<double>(after) / static_cast<double>(written);
}

void radii(benchmark::internal::Benchmark* b) {
    for (int r : {2, 8, 16, 32}) b->Arg(r);
    b->ArgName("r")->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_Vdb<Shape::dab>)->Name("BM_VdbDab")->Apply(radii);
BENCHMARK(BM_Vdb<Shape::segment>)->Name("BM_VdbSegment")->Apply(radii);
BENCHMARK(BM_VdbParallelSlabs<Shape::dab>)->Name("BM_VdbDabParallelSlabs")->Apply(radii)->UseRealTime();
BENCHMARK(BM_VdbParallelSlabs<Shape::segment>)
    ->Name("BM_VdbSegmentParallelSlabs")
    ->Apply(radii)
    ->UseRealTime();
BENCHMARK(BM_Reference<Shape::dab>)->Name("BM_ReferenceDab")->Apply(radii);
BENCHMARK(BM_Reference<Shape::segment>)->Name("BM_ReferenceSegment")->Apply(radii);
BENCHMARK(BM_VdbSphere100Prune)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    openvdb::initialize();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    openvdb::uninitialize();
    return 0;
}
