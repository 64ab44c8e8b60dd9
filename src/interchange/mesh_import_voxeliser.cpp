// mesh_import_voxeliser.cpp — see mesh_import_voxeliser.h.
//
//   1. Grid       — bounds, absurd coordinates, the voxel size, the node estimate
//   2. Rasteriser — triangle crossings with the columns of voxel centres
//   3. Columns    — sorted crossings as runs of filled voxels per column
//   4. Octree     — top down, breadth first, then summaries bottom up
#include "mesh_import_voxeliser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>

#include "polyvox/gpu/surface.h"

namespace pv::interchange::detail {
namespace {

constexpr uint64_t kProgressEvery = 1u << 15;  // triangles or nodes between progress calls

std::string millions(double n) {
    char text[32];
    if (n >= 1e6)
        std::snprintf(text, sizeof text, "%.1f million", n / 1e6);
    else
        std::snprintf(text, sizeof text, "%.0f", n);
    return text;
}

std::string bytes_text(double bytes) {
    char text[32];
    if (bytes >= double(1ull << 30))
        std::snprintf(text, sizeof text, "%.1f GiB", bytes / double(1ull << 30));
    else
        std::snprintf(text, sizeof text, "%.0f MiB", bytes / double(1ull << 20));
    return text;
}

// ---- 1. Grid ------------------------------------------------------------------------------

struct Grid {
    uint32_t depth = 0, side = 0;
    glm::dvec3 corner{0.0};  // world position of the grid's corner
    double voxel = 0.0;      // metres
    glm::dvec3 to_grid(glm::vec3 p) const { return (glm::dvec3(p) - corner) / voxel; }
};

struct Survey {
    uint64_t triangles = 0;
    glm::dvec3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
    // Sum over triangles of area x (|nx| + |ny| + |nz|), world units: the voxels a surface crosses
    // per unit area, so this over voxel^2 estimates the surface voxels at any depth.
    double crossed_area = 0.0;
};

std::string vertex_text(glm::vec3 p) {
    char text[96];
    std::snprintf(text, sizeof text, "(%g, %g, %g)", double(p.x), double(p.y), double(p.z));
    return text;
}

Survey survey(const TriangleSource& source) {
    Survey s;
    source.visit([&](const Triangle& t) {
        for (const glm::vec3& p : t.p) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                throw MeshImportError("triangle " + std::to_string(s.triangles) +
                                      " has a NaN or infinite vertex " + vertex_text(p));
            const glm::dvec3 d(p);
            if (std::abs(d.x) > kMaxMeshCoordinate || std::abs(d.y) > kMaxMeshCoordinate ||
                std::abs(d.z) > kMaxMeshCoordinate) {
                char limit[32];
                std::snprintf(limit, sizeof limit, "%g", kMaxMeshCoordinate);
                throw MeshImportError("triangle " + std::to_string(s.triangles) + " has the vertex " +
                                      vertex_text(p) + ", outside +-" + limit +
                                      ": coordinates that large overflow the voxel arithmetic");
            }
            s.lo = glm::min(s.lo, d);
            s.hi = glm::max(s.hi, d);
        }
        const glm::dvec3 n = glm::cross(glm::dvec3(t.p[1]) - glm::dvec3(t.p[0]),
                                        glm::dvec3(t.p[2]) - glm::dvec3(t.p[0]));  // 2 x area
        s.crossed_area += 0.5 * (std::abs(n.x) + std::abs(n.y) + std::abs(n.z));
        ++s.triangles;
    });
    return s;
}

Grid fit_grid(const Survey& s, uint32_t depth) {
    if (s.triangles == 0) throw MeshImportError("the mesh has no triangles");
    const double longest = std::max({s.hi.x - s.lo.x, s.hi.y - s.lo.y, s.hi.z - s.lo.z});
    if (!(longest > 0.0)) throw MeshImportError("the mesh is flat or a point");
    if (longest < kMinMeshExtent) {
        char text[96];
        std::snprintf(text, sizeof text, "the mesh is %g across; the smallest it may be is %g", longest,
                      kMinMeshExtent);
        throw MeshImportError(text);
    }
    Grid g;
    g.depth = depth;
    g.side = 1u << depth;
    g.voxel = longest / double(g.side - 2);
    g.corner = s.lo - glm::dvec3(g.voxel);
    return g;
}

// Nodes of the finished tree per surface voxel: the surface leaves, the filled leaves beside them
// in the same parents, their ancestors (a quarter as many per level up) and the collapsed interior
// next to those. Measured: 1.66 for a cube at depth 10.
constexpr double kNodesPerSurfaceVoxel = 1.7;

void check_node_estimate(const Survey& s, const Grid& g) {
    const double surface_voxels = s.crossed_area / (g.voxel * g.voxel);
    const double nodes = surface_voxels * kNodesPerSurfaceVoxel;
    if (nodes <= double(kMaxImportNodes)) return;
    throw MeshImportError("depth " + std::to_string(g.depth) + " needs about " + millions(nodes) +
                          " nodes (" + bytes_text(nodes * sizeof(pv_node)) + "); the limit is " +
                          millions(double(kMaxImportNodes)) + " (" +
                          bytes_text(double(kMaxImportNodes) * sizeof(pv_node)) +
                          "): " + depth_advice(nodes, g.depth, double(kMaxImportNodes)));
}

// ---- 2. Rasteriser ------------------------------------------------------------------------

using Point = glm::dvec3;

// Twice the signed area of (a, b, p) in the xy projection, positive with p left of a -> b. The
// pair is always evaluated in one order, so two triangles that share an edge get exactly opposite
// values there, and the top-left rule gives a column through it to exactly one of them.
double edge(const Point& a, const Point& b, double px, double py) {
    const bool swapped = b.x < a.x || (b.x == a.x && b.y < a.y);
    const Point& u = swapped ? b : a;
    const Point& v = swapped ? a : b;
    const double w = (v.x - u.x) * (py - u.y) - (v.y - u.y) * (px - u.x);
    return swapped ? -w : w;
}

bool top_left(const Point& a, const Point& b) { return b.y < a.y || (b.y == a.y && b.x < a.x); }

bool inside(double w, const Point& from, const Point& to) {
    return w > 0.0 || (w == 0.0 && top_left(from, to));
}

// Calls `hit(column i, j, z, colour)` for every column whose centre line the triangle crosses;
// adds the rows it scans to `rows`. The triangle is in grid coordinates.
template <typename Hit>
void rasterise(Point a, Point b, Point c, glm::vec4 ca, glm::vec4 cb, glm::vec4 cc, uint32_t side,
               uint64_t& rows, const Hit& hit) {
    double area = edge(a, b, c.x, c.y);
    if (std::abs(area) < 1e-12) return;  // edge-on seen along z
    if (area < 0.0) {                    // counter-clockwise in the xy projection
        std::swap(b, c);
        std::swap(cb, cc);
        area = -area;
    }
    const double lo_y = std::min({a.y, b.y, c.y}), hi_y = std::max({a.y, b.y, c.y});
    const double lo_x = std::min({a.x, b.x, c.x}), hi_x = std::max({a.x, b.x, c.x});
    const int j0 = std::max(0, int(std::floor(lo_y - 0.5))),
              j1 = std::min(int(side) - 1, int(std::ceil(hi_y - 0.5)));
    const int bi0 = std::max(0, int(std::floor(lo_x - 0.5))),
              bi1 = std::min(int(side) - 1, int(std::ceil(hi_x - 0.5)));
    if (j0 > j1 || bi0 > bi1) return;
    rows += uint64_t(j1 - j0 + 1);
    const Point* ring[3][2] = {{&b, &c}, {&c, &a}, {&a, &b}};
    for (int j = j0; j <= j1; ++j) {
        const double qy = double(j) + 0.5;
        // Each edge's function is linear in x along the row: the columns inside lie between the
        // roots. Found approximately, widened by a column, then tested exactly.
        double x_lo = double(bi0) - 1.0, x_hi = double(bi1) + 1.0;
        bool empty = false;
        for (const auto& e : ring) {
            const Point &u = *e[0], &v = *e[1];
            const double dy = v.y - u.y;
            if (dy == 0.0) {
                if (!inside(edge(u, v, u.x, qy), u, v)) empty = true;
                continue;
            }
            const double root = u.x + (v.x - u.x) * (qy - u.y) / dy - 0.5;  // in column indices
            if (dy < 0.0)
                x_lo = std::max(x_lo, root);  // inside to the right
            else
                x_hi = std::min(x_hi, root);  // inside to the left
        }
        if (empty || !(x_lo <= x_hi + 2.0)) continue;
        const int i0 = std::max(bi0, int(std::floor(x_lo)) - 1), i1 = std::min(bi1, int(std::ceil(x_hi)) + 1);
        for (int i = i0; i <= i1; ++i) {
            const double qx = double(i) + 0.5;
            const double wa = edge(b, c, qx, qy), wb = edge(c, a, qx, qy), wc = edge(a, b, qx, qy);
            if (!inside(wa, b, c) || !inside(wb, c, a) || !inside(wc, a, b)) continue;
            const double la = wa / area, lb = wb / area, lc = wc / area;
            const glm::vec4 colour = float(la) * ca + float(lb) * cb + float(lc) * cc;
            hit(uint32_t(i), uint32_t(j), la * a.z + lb * b.z + lc * c.z, colour);
        }
    }
}

uint32_t pack(glm::vec4 c) {
    const float rgba[4] = {c.r, c.g, c.b, c.a};
    return pv_pack_rgba8(rgba);  // clamps, and NaN becomes 0
}

// ---- 3. Columns ---------------------------------------------------------------------------

struct Run {
    uint16_t k0, k1;  // filled voxels k0..k1 of the column (side <= 4096)
    uint32_t rgba;
};

struct Columns {
    uint32_t side = 0;
    std::vector<uint32_t> first;  // side^2 + 1: column (i, j) holds runs[first[c] .. first[c + 1])
    std::vector<Run> runs;        // per column sorted, disjoint, adjacent runs of one colour merged

    std::span<const Run> column(int64_t i, int64_t j) const {
        if (i < 0 || j < 0 || i >= int64_t(side) || j >= int64_t(side)) return {};
        const size_t c = size_t(j) * side + size_t(i);
        return {runs.data() + first[c], runs.data() + first[c + 1]};
    }
    // The first run of the column that ends at or after k.
    static const Run* from(std::span<const Run> col, int64_t k) {
        const auto it = std::lower_bound(col.begin(), col.end(), k,
                                         [](const Run& r, int64_t kk) { return int64_t(r.k1) < kk; });
        return it == col.end() ? nullptr : &*it;
    }
    // Whether every voxel a..b of the column is filled (runs may meet end to end).
    static bool covered(std::span<const Run> col, int64_t a, int64_t b) {
        if (a < 0) return false;
        const Run* r = from(col, a);
        const Run* end = col.data() + col.size();
        if (!r || r->k0 > a) return false;
        while (r->k1 < b) {
            const Run* next = r + 1;
            if (next == end || next->k0 != r->k1 + 1) return false;
            r = next;
        }
        return true;
    }
    static bool any(std::span<const Run> col, int64_t a, int64_t b) {
        const Run* r = from(col, a);
        return r && r->k0 <= b;
    }
    // Bits 0, 1, 2: voxels k - 1, k, k + 1 filled.
    static uint32_t three(std::span<const Run> col, int64_t k) {
        uint32_t bits = 0;
        for (const Run* r = from(col, k - 1); r && r < col.data() + col.size() && r->k0 <= k + 1; ++r)
            for (int64_t d = -1; d <= 1; ++d)
                if (r->k0 <= k + d && k + d <= r->k1) bits |= 1u << (d + 1);
        return bits;
    }
};

struct Hit {
    float z;
    uint32_t rgba;
};

// Appends the run to the column's runs (the last `column_start` onward): a later pair that
// overlaps the last voxel of an earlier one wins it, as the later crossing would.
void append_run(std::vector<Run>& runs, size_t column_start, int64_t k0, int64_t k1, uint32_t rgba) {
    if (k0 > k1) return;
    if (runs.size() > column_start) {
        Run& last = runs.back();
        if (k0 <= last.k1) {
            if (k0 <= last.k0)
                runs.pop_back();
            else
                last.k1 = uint16_t(k0 - 1);
        }
    }
    if (runs.size() > column_start) {
        Run& last = runs.back();
        if (last.rgba == rgba && last.k1 + 1 == k0) {
            last.k1 = uint16_t(k1);
            return;
        }
    }
    runs.push_back({uint16_t(k0), uint16_t(k1), rgba});
}

// The column's sorted crossings as runs: filled between pairs (even-odd); a voxel takes the colour
// of the nearer crossing, so both faces of a thin part keep their own.
void column_runs(std::span<Hit> hits, uint32_t side, std::vector<Run>& runs) {
    std::sort(hits.begin(), hits.end(), [](const Hit& x, const Hit& y) { return x.z < y.z; });
    const size_t start = runs.size();
    for (size_t h = 0; h + 1 < hits.size(); h += 2) {
        const double z0 = hits[h].z, z1 = hits[h + 1].z;
        const int64_t k0 = std::max<int64_t>(0, int64_t(std::ceil(z0 - 0.5)));
        const int64_t k1 = std::min<int64_t>(int64_t(side) - 1, int64_t(std::floor(z1 - 0.5)));
        if (k0 > k1) continue;
        const auto nearer_entry = [&](int64_t k) { return double(k) + 0.5 - z0 <= z1 - double(k) - 0.5; };
        int64_t split = std::clamp<int64_t>(int64_t(std::floor((z0 + z1) * 0.5 - 0.5)) + 1, k0, k1 + 1);
        while (split > k0 && !nearer_entry(split - 1)) --split;
        while (split <= k1 && nearer_entry(split)) ++split;
        append_run(runs, start, k0, split - 1, hits[h].rgba);
        append_run(runs, start, split, k1, hits[h + 1].rgba);
    }
}

Columns build_columns(const TriangleSource& source, const Grid& g, uint64_t triangles,
                      const ImportProgress& progress) {
    Columns cols;
    cols.side = g.side;
    const size_t column_count = size_t(g.side) * g.side;
    // Pass 1: count the crossings of each column, bounding the rows scanned as we go.
    std::vector<uint32_t> count(column_count + 1, 0);
    uint64_t rows = 0, crossings = 0, done = 0;
    const auto report = [&](const char* stage, double base) {
        if (progress && ++done % kProgressEvery == 0)
            progress(stage, base + 0.5 * double(done) / double(triangles));
    };
    source.visit([&](const Triangle& t) {
        rasterise(g.to_grid(t.p[0]), g.to_grid(t.p[1]), g.to_grid(t.p[2]), {}, {}, {}, g.side, rows,
                  [&](uint32_t i, uint32_t j, double, glm::vec4) {
                      ++count[size_t(j) * g.side + i];
                      ++crossings;
                  });
        if (rows > kMaxImportRows)
            throw MeshImportError("at depth " + std::to_string(g.depth) + " the triangles span more than " +
                                  millions(double(kMaxImportRows)) +
                                  " voxel rows in all (slivers across the " +
                                  "mesh?): " + depth_advice(double(rows), g.depth, double(kMaxImportRows)));
        if (crossings > kMaxImportCrossings)
            throw MeshImportError("at depth " + std::to_string(g.depth) +
                                  " the triangles cross the columns of voxels more than " +
                                  millions(double(kMaxImportCrossings)) + " times (" +
                                  bytes_text(double(kMaxImportCrossings) * sizeof(Hit)) + "): " +
                                  depth_advice(double(crossings), g.depth, double(kMaxImportCrossings)));
        report("rasterising", 0.0);
    });
    // Pass 2: store them, each column's in its own slice.
    std::vector<uint32_t> next(column_count + 1, 0);
    for (size_t c = 0; c < column_count; ++c) next[c + 1] = next[c] + count[c];
    count.clear();
    count.shrink_to_fit();
    std::vector<Hit> hits(crossings);
    std::vector<uint32_t> begin = next;
    rows = 0;
    done = 0;
    source.visit([&](const Triangle& t) {
        rasterise(g.to_grid(t.p[0]), g.to_grid(t.p[1]), g.to_grid(t.p[2]), t.c[0], t.c[1], t.c[2], g.side,
                  rows, [&](uint32_t i, uint32_t j, double z, glm::vec4 colour) {
                      hits[next[size_t(j) * g.side + i]++] = {float(z), pack(colour)};
                  });
        report("rasterising", 0.5);
    });
    next.clear();
    next.shrink_to_fit();
    // Runs: at most two per pair of crossings.
    cols.first.assign(column_count + 1, 0);
    cols.runs.reserve(crossings);
    for (size_t c = 0; c < column_count; ++c) {
        cols.first[c] = uint32_t(cols.runs.size());
        column_runs(std::span<Hit>(hits.data() + begin[c], hits.data() + begin[c + 1]), g.side, cols.runs);
    }
    cols.first[column_count] = uint32_t(cols.runs.size());
    cols.runs.shrink_to_fit();
    return cols;
}

// ---- 4. Octree ----------------------------------------------------------------------------

pv_node empty_node() {
    pv_node n{};
    n.meta = PV_META_EMPTY;
    for (uint32_t& c : n.child) c = PV_NONE;
    return n;
}

pv_node solid_node(uint32_t rgba) {
    pv_node n = empty_node();
    n.meta = PV_META_SOLID;
    n.attr[PV_ATTR_COLOUR] = rgba;
    n.attr[PV_ATTR_COVERAGE] = PV_COVERAGE_FULL;
    return n;
}

enum class Kind { kEmpty, kSolid, kMixed };

uint64_t cell_key(uint32_t x, uint32_t y, uint32_t z) {
    return uint64_t(x) | uint64_t(y) << 21 | uint64_t(z) << 42;
}

class OctreeBuilder {
public:
    OctreeBuilder(const Columns& cols, uint32_t depth, const ImportProgress& progress)
        : cols_(cols), depth_(depth), progress_(progress) {}

    std::vector<pv_node> build(double estimate) {
        estimate_ = estimate;
        std::vector<pv_node> nodes;
        nodes.reserve(size_t(std::min(estimate * 1.2 + 64.0, double(kMaxImportNodes) + 1.0)));
        uint32_t rgba = 0;
        const Kind root = classify(0, 0, 0, cols_.side, rgba);
        if (root == Kind::kEmpty) throw MeshImportError("the mesh encloses no voxel (is it closed?)");
        nodes.push_back(root == Kind::kSolid ? solid_node(rgba) : empty_node());
        // Level by level: the MIXED nodes of this level (their index and cube) make the next.
        std::vector<std::pair<uint32_t, uint64_t>> level, deeper;
        if (root == Kind::kMixed) {
            nodes[0].meta = PV_META_MIXED;
            level.push_back({0, cell_key(0, 0, 0)});
        }
        for (uint32_t l = 0; l < depth_ && !level.empty(); ++l) {
            const uint32_t s = cols_.side >> (l + 1);  // the children's size
            const bool leaves = l + 1 == depth_;
            deeper.clear();
            for (size_t f = 0; f < level.size(); ++f) {
                const auto [index, key] = level[f];
                const uint32_t x = uint32_t(key & 0x1FFFFF), y = uint32_t((key >> 21) & 0x1FFFFF),
                               z = uint32_t(key >> 42);
                for (uint32_t c = 0; c < 8; ++c) {
                    const uint32_t cx = x + (c & 1 ? s : 0), cy = y + (c & 2 ? s : 0),
                                   cz = z + (c & 4 ? s : 0);
                    const Kind kind = classify(cx, cy, cz, s, rgba);
                    if (kind == Kind::kEmpty) continue;
                    if (nodes.size() >= kMaxImportNodes) too_many_nodes(nodes.size(), l + 1);
                    nodes[index].child[c] = uint32_t(nodes.size());
                    pv_node child = solid_node(rgba);
                    if (kind == Kind::kMixed && leaves) {
                        surface(cx, cy, cz, child);  // a filled voxel with an empty face-neighbour
                    } else if (kind == Kind::kMixed) {
                        child.meta = PV_META_MIXED;
                        deeper.push_back({uint32_t(nodes.size()), cell_key(cx, cy, cz)});
                    }
                    nodes.push_back(child);
                }
                // A surface's levels grow fourfold: weigh each level by 4^l.
                if (progress_ && ++calls_ % kProgressEvery == 0)
                    progress_("building", ((std::pow(4.0, l) - 1.0) / 3.0 +
                                           std::pow(4.0, l) * double(f) / double(level.size())) /
                                              ((std::pow(4.0, depth_) - 1.0) / 3.0));
            }
            std::swap(level, deeper);
        }
        summarise(nodes);
        return nodes;
    }

private:
    // What the cube of size s at (x, y, z) is: no filled voxel; all filled with one colour and no
    // voxel with an empty face-neighbour (so no surface: it collapses into one node); or neither.
    Kind classify(uint32_t x, uint32_t y, uint32_t z, uint32_t s, uint32_t& rgba) const {
        const int64_t z0 = z, z1 = int64_t(z) + s - 1;
        bool empty = true, uniform = true, coloured = false;
        for (uint32_t j = y; j < y + s; ++j)
            for (uint32_t i = x; i < x + s; ++i) {
                const std::span<const Run> col = cols_.column(i, j);
                if (uniform) {
                    const Run* r = Columns::from(col, z0);
                    if (r && r->k0 <= z0 && r->k1 >= z1 && (!coloured || r->rgba == rgba)) {
                        rgba = r->rgba;
                        coloured = true;
                        empty = false;
                        continue;
                    }
                    uniform = false;
                }
                if (empty && Columns::any(col, z0, z1)) empty = false;
                if (!empty && !uniform) return Kind::kMixed;
            }
        if (empty) return Kind::kEmpty;
        // Uniform: the voxels just outside its six faces must be filled too.
        for (uint32_t j = y; j < y + s; ++j)
            for (uint32_t i = x; i < x + s; ++i) {
                const std::span<const Run> col = cols_.column(i, j);
                if (!Columns::covered(col, z0 - 1, z0 - 1) || !Columns::covered(col, z1 + 1, z1 + 1))
                    return Kind::kMixed;
            }
        for (uint32_t t = 0; t < s; ++t) {
            if (!Columns::covered(cols_.column(int64_t(x) - 1, y + t), z0, z1) ||
                !Columns::covered(cols_.column(int64_t(x) + s, y + t), z0, z1) ||
                !Columns::covered(cols_.column(x + t, int64_t(y) - 1), z0, z1) ||
                !Columns::covered(cols_.column(x + t, int64_t(y) + s), z0, z1))
                return Kind::kMixed;
        }
        return Kind::kSolid;
    }

    // A surface leaf's normal: the occupancy gradient over its 26 neighbours.
    void surface(uint32_t i, uint32_t j, uint32_t k, pv_node& leaf) const {
        glm::vec3 g(0.0f);
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                const uint32_t bits = Columns::three(cols_.column(int64_t(i) + di, int64_t(j) + dj), k);
                for (int dk = -1; dk <= 1; ++dk)
                    if (!(bits & (1u << (dk + 1)))) g += glm::vec3(di, dj, dk);
            }
        if (glm::length(g) > 1e-3f) {
            const glm::vec3 u = glm::normalize(g);
            const float nn[3] = {u.x, u.y, u.z};
            pv_surface_encode(nn, 0.0f, leaf.surface);
        }
    }

    // A summary as pv_default_aggregate makes it: coverage-weighted colour, mean coverage, and the
    // coverage-weighted normal. Children have higher indices than parents, so backwards works.
    static void summarise(std::vector<pv_node>& nodes) {
        for (size_t i = nodes.size(); i-- > 0;) {
            pv_node& n = nodes[i];
            if (n.meta != PV_META_MIXED) continue;
            double coverage = 0.0, colour[4] = {0, 0, 0, 0};
            glm::vec3 normal(0.0f);
            for (uint32_t c = 0; c < 8; ++c) {
                if (n.child[c] == PV_NONE) continue;
                const pv_node& child = nodes[n.child[c]];
                const double w = double(child.attr[PV_ATTR_COVERAGE]) / PV_COVERAGE_FULL;
                coverage += w;
                for (int k = 0; k < 4; ++k) colour[k] += w * pv_rgba8_channel(child.attr[PV_ATTR_COLOUR], k);
                float nn[3], offset;
                if (pv_surface_decode(child.surface, nn, &offset))
                    normal += float(w) * glm::vec3(nn[0], nn[1], nn[2]);
            }
            n.attr[PV_ATTR_COVERAGE] = static_cast<uint32_t>(coverage / 8.0 * PV_COVERAGE_FULL + 0.5);
            float rgba[4];
            for (int k = 0; k < 4; ++k) rgba[k] = coverage > 0 ? float(colour[k] / coverage) : 0.0f;
            n.attr[PV_ATTR_COLOUR] = pv_pack_rgba8(rgba);
            if (glm::length(normal) > 1e-3f) {
                const glm::vec3 u = glm::normalize(normal);
                const float nn[3] = {u.x, u.y, u.z};
                pv_surface_encode(nn, 0.0f, n.surface);
            }
        }
    }

    [[noreturn]] void too_many_nodes(size_t made, uint32_t level) const {
        // Each level still to come holds about four times the one before.
        const double expected = std::max(estimate_, double(made) * std::pow(4.0, double(depth_ - level)));
        throw MeshImportError("depth " + std::to_string(depth_) + " makes more than " +
                              millions(double(kMaxImportNodes)) + " nodes (" +
                              bytes_text(double(kMaxImportNodes) * sizeof(pv_node)) +
                              ", the limit): " + depth_advice(expected, depth_, double(kMaxImportNodes)));
    }

    const Columns& cols_;
    uint32_t depth_;
    const ImportProgress& progress_;
    uint64_t calls_ = 0;
    double estimate_ = 0.0;
};

}  // namespace

std::string depth_advice(double count, uint32_t depth, double limit) {
    const double across = double((1u << depth) - 2);
    for (uint32_t d = depth; d-- > kMinImportDepth;) {
        const double scale = double((1u << d) - 2) / across;
        if (count * scale * scale <= limit) return "use --depth " + std::to_string(d) + " or less";
    }
    return "no depth is small enough";
}

ImportedLayer voxelise(const TriangleSource& source, const ImportOptions& options,
                       const std::function<void()>& release) {
    if (options.depth < kMinImportDepth || options.depth > kMaxImportDepth)
        throw MeshImportError("depth " + std::to_string(options.depth) + " is outside " +
                              std::to_string(kMinImportDepth) + ".." + std::to_string(kMaxImportDepth));
    const Survey s = survey(source);
    if (s.triangles > kMaxImportTriangles)
        throw MeshImportError("the mesh has " + std::to_string(s.triangles) + " triangles; the limit is " +
                              std::to_string(kMaxImportTriangles));
    const Grid g = fit_grid(s, options.depth);
    check_node_estimate(s, g);
    if (options.progress) options.progress("rasterising", 0.0);
    Columns cols = build_columns(source, g, s.triangles, options.progress);
    if (release) release();

    ImportedLayer out;
    out.triangles = size_t(s.triangles);
    for (const Run& r : cols.runs) out.voxels += uint64_t(r.k1) - r.k0 + 1;
    out.layer.depth = options.depth;
    out.layer.layer.name = options.name.empty() ? "Import" : options.name;
    out.layer.layer.position = glm::vec3(g.corner);
    out.layer.layer.voxel_size = float(g.voxel);
    if (options.progress) options.progress("building", 0.0);
    const double estimate = s.crossed_area / (g.voxel * g.voxel) * kNodesPerSurfaceVoxel;
    // Breadth first, as compact_svo numbers a saved scene's nodes.
    out.layer.nodes = OctreeBuilder(cols, options.depth, options.progress).build(estimate);
    if (options.progress) options.progress("building", 1.0);
    return out;
}

}  // namespace pv::interchange::detail
