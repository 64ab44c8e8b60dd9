// mesh_import_voxeliser.cpp — see mesh_import_voxeliser.h.
//
//   1. Grid       — bounds, absurd coordinates, the voxel size, the node estimate
//   2. Open edges — edges whose triangles do not pair up, for the warning
//   3. Rasteriser — triangle crossings with the columns of voxel centres, and the colour at each
//   4. Columns    — sorted crossings as runs of filled voxels per column (the fill rule), the
//                   planes the surface voxels take, the node estimate with the colours
//   5. Octree     — top down, breadth first, then summaries bottom up
#include "mesh_import_voxeliser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <span>
#include <vector>

#include "mesh_import_texture.h"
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

Grid fit_grid(const Survey& s, uint32_t depth, double voxel_size) {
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
    // A given voxel size (--voxel-size) comes with the depth that holds the mesh (mesh_import.cpp).
    g.voxel = voxel_size > 0.0 ? voxel_size : longest / double(g.side - 2);
    if (voxel_size > 0.0 && longest > voxel_size * double(g.side - 2))
        throw MeshImportError("the mesh does not fit in depth " + std::to_string(depth) +
                              " at that voxel size");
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

// ---- 2. Open edges ------------------------------------------------------------------------

// splitmix64's finaliser: a 64-bit mix in which every input bit moves every output bit.
uint64_t mix(uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

uint64_t point_hash(glm::vec3 p) {
    const float f[3] = {p.x + 0.0f, p.y + 0.0f, p.z + 0.0f};  // -0 becomes 0: the same point
    uint32_t bits[3];
    std::memcpy(bits, f, sizeof bits);
    return mix(mix(mix(bits[0]) ^ bits[1]) ^ bits[2]);
}

// Edges whose triangles do not pair up. In a closed mesh wound one way every edge a-b is used as
// often from a to b as from b to a; an edge used by one triangle, or by two wound the same way,
// is one open edge however many uses it has. End points match by their exact coordinates, edges
// by a 63-bit hash of them (a collision could hide an open edge: about one chance in 10^4 at
// kMaxImportTriangles). 8 bytes per edge use, for the length of the count.
uint64_t count_open_edges(const TriangleSource& source, uint64_t triangles) {
    std::vector<uint64_t> uses;  // the edge's hash, shifted up; bit 0: used from the lower end
    uses.reserve(size_t(triangles) * 3);
    source.visit([&](const Triangle& t) {
        const uint64_t h[3] = {point_hash(t.p[0]), point_hash(t.p[1]), point_hash(t.p[2])};
        for (int v = 0; v < 3; ++v) {
            const uint64_t a = h[v], b = h[(v + 1) % 3];
            if (a == b) continue;  // a degenerate edge bounds nothing
            uses.push_back(mix(std::min(a, b) ^ mix(std::max(a, b))) << 1 | (a < b ? 1u : 0u));
        }
    });
    std::sort(uses.begin(), uses.end());
    uint64_t open = 0;
    for (size_t u = 0; u < uses.size();) {
        int64_t balance = 0;
        size_t end = u;
        for (; end < uses.size() && uses[end] >> 1 == uses[u] >> 1; ++end) balance += uses[end] & 1 ? 1 : -1;
        open += balance != 0;
        u = end;
    }
    return open;
}

std::string open_mesh_warning(uint64_t open_edges, FillRule fill) {
    const std::string rule =
        fill == FillRule::kNonZero
            ? "its inside was taken by the winding rule along z, which fills a column only between "
              "crossings whose winding closes, so near a hole a column may be left empty or a gap "
              "filled (--fill evenodd may do better)"
            : "its inside was taken by the even-odd rule along z, which fills a column between pairs "
              "of crossings and ignores a last unpaired one, so near a hole a column may be left "
              "empty or a gap filled";
    return "the mesh is not closed (" + std::to_string(open_edges) + " open edge" +
           (open_edges == 1 ? "" : "s") + ": used by one triangle, or by two wound the same way); " + rule;
}

// ---- 3. Rasteriser ------------------------------------------------------------------------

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

// Calls `hit(column i, j, z, weights, facing)` for every column whose centre line the triangle
// crosses: at height z, where a, b and c weigh `weights`, with `facing` +1 where the triangle faces
// +z (counter-clockwise seen from above) and -1 where it faces -z. Adds the rows it scans to
// `rows`. The triangle is in grid coordinates.
template <typename Hit>
void rasterise(Point a, Point b, Point c, uint32_t side, uint64_t& rows, const Hit& hit) {
    double area = edge(a, b, c.x, c.y);
    if (std::abs(area) < 1e-12) return;  // edge-on seen along z
    const bool faces_down = area < 0.0;
    if (faces_down) {  // made counter-clockwise in the xy projection
        std::swap(b, c);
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
            hit(uint32_t(i), uint32_t(j), la * a.z + lb * b.z + lc * c.z,
                faces_down ? glm::dvec3(la, lc, lb) : glm::dvec3(la, lb, lc), faces_down ? -1 : 1);
        }
    }
}

uint32_t pack(glm::vec4 c) {
    const float rgba[4] = {c.r, c.g, c.b, c.a};
    return pv_pack_rgba8(rgba);  // clamps, and NaN becomes 0
}

// A crossing's colour from the vertex colours: the colour of the triangle's corner that weighs
// most there. Only the mesh's own colours appear, and a colour changes only where the nearest
// corner does (the two triangles of an edge agree along it), so a uniform region collapses into
// few nodes; interpolated colours differ in every voxel and nothing would.
glm::vec4 corner_colour(const Triangle& t, const glm::dvec3& w) {
    return w.x >= w.y && w.x >= w.z ? t.c[0] : w.y >= w.z ? t.c[1] : t.c[2];
}

// A texel's colour to 5 bits a channel: the byte nearest q * 255 / 31 for the nearest of 32
// levels q (at most 4 from the texel), so a photograph's noise does not split every voxel from
// its neighbours. Alpha is kept.
uint32_t quantise_rgb5(uint32_t rgba) {
    uint32_t out = rgba & 0xFF000000u;
    for (int k = 0; k < 3; ++k) {
        const uint32_t level = (((rgba >> (8 * k)) & 0xFFu) * 31 + 127) / 255;
        out |= (level * 255 + 15) / 31 << (8 * k);
    }
    return out;
}

// The dominant axis of the triangle's normal (0, 1, 2), the one its projection is largest along.
int dominant_axis(const glm::dvec3& n) {
    const glm::dvec3 m = glm::abs(n);
    return m.x > m.y && m.x > m.z ? 0 : m.y > m.z ? 1 : 2;
}

// A point in grid coordinates turned so that `axis` becomes z (cyclically: a rotation).
Point along(const Point& p, int axis) {
    return axis == 0 ? Point(p.y, p.z, p.x) : axis == 1 ? Point(p.z, p.x, p.y) : p;
}

// ---- 4. Columns ---------------------------------------------------------------------------

// A plane sample: where a triangle crosses a line of voxel centres along its dominant axis, with
// the triangle's normal. A surface voxel takes the plane of the nearest sample (OctreeBuilder::
// surface). Packed to sort by column (as the columns are numbered, y * side + x), then height:
// bits 52..63, 40..51 and 28..39 the y, x and z of the voxel holding the point, 26..27 the axis of
// the line, 16..25 the point's place along that axis within the voxel (1/1024 voxel), 0..15 the
// normal as the surface format's two octahedral bytes.
using PlaneSample = uint64_t;

PlaneSample sample_key(uint64_t x, uint64_t y, uint64_t z) { return y << 52 | x << 40 | z << 28; }

PlaneSample plane_sample(glm::uvec3 cell, int axis, double along_axis, const float normal[3]) {
    pv_u8 bytes[3];
    pv_surface_encode(normal, 0.0f, bytes);
    const uint64_t place = uint64_t(std::clamp(int(along_axis * 1024.0), 0, 1023));
    return sample_key(cell.x, cell.y, cell.z) | uint64_t(axis) << 26 | place << 16 | uint64_t(bytes[0]) |
           uint64_t(bytes[1]) << 8;
}

glm::ivec3 sample_cell(PlaneSample s) {
    return {int((s >> 40) & 0xFFF), int(s >> 52), int((s >> 28) & 0xFFF)};
}

int sample_axis(PlaneSample s) { return int((s >> 26) & 3); }

// Where along its axis within its voxel, 0..1023 (512 is the centre).
int sample_place(PlaneSample s) { return int((s >> 16) & 0x3FF); }

// The sample's point in grid coordinates: on its voxel's centre line along its axis.
glm::dvec3 sample_point(PlaneSample s) {
    glm::dvec3 p = glm::dvec3(sample_cell(s)) + 0.5;
    p[sample_axis(s)] += (double(sample_place(s)) + 0.5) / 1024.0 - 0.5;
    return p;
}

glm::dvec3 sample_normal(PlaneSample s) {
    const pv_u8 bytes[3] = {pv_u8(s & 0xFF), pv_u8((s >> 8) & 0xFF), 0};
    float n[3], offset;
    pv_surface_decode(bytes, n, &offset);
    return {n[0], n[1], n[2]};
}

struct Run {
    uint16_t k0, k1;  // filled voxels k0..k1 of the column (side <= 4096)
    uint32_t rgba;
};

struct Columns {
    uint32_t side = 0;
    std::vector<uint32_t> first;  // side^2 + 1: column (i, j) holds runs[first[c] .. first[c + 1])
    std::vector<Run> runs;        // per column sorted, disjoint, adjacent runs of one colour merged
    // The plane samples, sorted; column (i, j) holds samples[sample_first[c] .. sample_first[c + 1]).
    std::vector<uint32_t> sample_first;
    std::vector<PlaneSample> samples;

    std::span<const Run> column(int64_t i, int64_t j) const {
        if (i < 0 || j < 0 || i >= int64_t(side) || j >= int64_t(side)) return {};
        const size_t c = size_t(j) * side + size_t(i);
        return {runs.data() + first[c], runs.data() + first[c + 1]};
    }
    std::span<const PlaneSample> samples_of(int64_t i, int64_t j) const {
        if (i < 0 || j < 0 || i >= int64_t(side) || j >= int64_t(side)) return {};
        const size_t c = size_t(j) * side + size_t(i);
        return {samples.data() + sample_first[c], samples.data() + sample_first[c + 1]};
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
    int8_t facing;  // +1: the triangle faces +z (a column leaves a solid there), -1: -z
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

// The voxels of a column whose centres lie between the crossings `from` and `to` (both included),
// each in the colour of the nearer one, so both faces of a thin part keep their own.
void fill_span(const Hit& from, const Hit& to, uint32_t side, size_t column_start, std::vector<Run>& runs) {
    const double z0 = from.z, z1 = to.z;
    const int64_t k0 = std::max<int64_t>(0, int64_t(std::ceil(z0 - 0.5)));
    const int64_t k1 = std::min<int64_t>(int64_t(side) - 1, int64_t(std::floor(z1 - 0.5)));
    if (k0 > k1) return;
    const auto nearer_entry = [&](int64_t k) { return double(k) + 0.5 - z0 <= z1 - double(k) - 0.5; };
    int64_t split = std::clamp<int64_t>(int64_t(std::floor((z0 + z1) * 0.5 - 0.5)) + 1, k0, k1 + 1);
    while (split > k0 && !nearer_entry(split - 1)) --split;
    while (split <= k1 && nearer_entry(split)) ++split;
    append_run(runs, column_start, k0, split - 1, from.rgba);
    append_run(runs, column_start, split, k1, to.rgba);
}

// The column's crossings, sorted, as runs. Going up the column, kNonZero counts a winding number:
// +1 through a face that faces down (into a solid wound outward), -1 through one that faces up;
// the column is inside wherever it is not 0, so overlapping shells fill as their union and one
// wound inside out fills too. kEvenOdd is inside between pairs of crossings. A span is filled
// from the crossing that opens it to the one that closes it, in their colours; the crossings
// within it (the faces of a shell inside another) are hidden and colour nothing. A span that
// never closes (a column through a hole in an open mesh) is not filled.
void column_runs(std::span<Hit> hits, uint32_t side, FillRule fill, std::vector<Run>& runs) {
    // At one height, entries first: solids that touch make one span.
    std::sort(hits.begin(), hits.end(),
              [](const Hit& x, const Hit& y) { return x.z < y.z || (x.z == y.z && x.facing < y.facing); });
    const size_t start = runs.size();
    int64_t winding = 0;
    size_t opened = 0;
    for (size_t h = 0; h < hits.size(); ++h) {
        const bool outside = winding == 0;
        winding = fill == FillRule::kEvenOdd ? winding ^ 1 : winding - hits[h].facing;
        if (outside)
            opened = h;
        else if (winding == 0)
            fill_span(hits[opened], hits[h], side, start, runs);
    }
}

// Faces between a filled voxel and an empty one (`exposed`) or one of another colour
// (`recoloured`) along x or y: those between column a and its neighbour b.
void count_faces(std::span<const Run> a, std::span<const Run> b, uint64_t& exposed, uint64_t& recoloured) {
    uint64_t filled = 0, both = 0, same = 0;
    for (const Run& r : a) filled += uint64_t(r.k1) - r.k0 + 1;
    for (const Run& r : b) filled += uint64_t(r.k1) - r.k0 + 1;
    for (size_t x = 0, y = 0; x < a.size() && y < b.size();) {
        const int64_t lo = std::max(a[x].k0, b[y].k0), hi = std::min(a[x].k1, b[y].k1);
        if (lo <= hi) {
            both += uint64_t(hi - lo + 1);
            if (a[x].rgba == b[y].rgba) same += uint64_t(hi - lo + 1);
        }
        if (a[x].k1 < b[y].k1)
            ++x;
        else
            ++y;
    }
    exposed += filled - 2 * both;
    recoloured += both - same;
}

// The same within one column, along z.
void count_faces(std::span<const Run> col, uint64_t& exposed, uint64_t& recoloured) {
    for (size_t r = 0; r < col.size(); ++r) {
        const bool joined = r > 0 && col[r - 1].k1 + 1 == col[r].k0;
        if (!joined)
            exposed += 2;
        else if (col[r - 1].rgba != col[r].rgba)
            ++recoloured;
    }
}

// Nodes of the finished tree per face. A surface face has filled leaves on one side: as for
// kNodesPerSurfaceVoxel. A face between colours has them on both sides: measured 1.3 to 1.4 for
// stripes of colour across a cube at depths 7 and 8 (those on the octree's own splits cost less:
// a vertex-coloured cube's planes between its corners' colours, 0.8).
constexpr double kNodesPerColourFace = 1.4;

// The tree the runs make, estimated from the faces between filled voxels and empty ones or other
// colours (the octree reaches the leaves along each), before any node is made.
double node_estimate(const Columns& cols) {
    uint64_t exposed = 0, recoloured = 0;
    const int64_t side = cols.side;
    for (int64_t j = 0; j < side; ++j)
        for (int64_t i = 0; i < side; ++i) {
            const std::span<const Run> col = cols.column(i, j);
            count_faces(col, exposed, recoloured);
            count_faces(col, cols.column(i + 1, j), exposed, recoloured);
            count_faces(col, cols.column(i, j + 1), exposed, recoloured);
            if (i == 0) count_faces(col, {}, exposed, recoloured);  // the faces toward x = -1
            if (j == 0) count_faces(col, {}, exposed, recoloured);
        }
    return double(exposed) * kNodesPerSurfaceVoxel + double(recoloured) * kNodesPerColourFace;
}

// Whether a plane sample lies where the fill changes: of the two voxel centres either side of it
// along its axis, one filled and one not. Others are faces hidden inside the solid (a shell within
// another, two that overlap) or astray, and would give a surface voxel a plane that is not there.
bool on_the_surface(const Columns& cols, PlaneSample s) {
    glm::ivec3 below = sample_cell(s), above = below;
    if (sample_place(s) < 512)
        --below[sample_axis(s)];
    else
        ++above[sample_axis(s)];
    const auto filled = [&](glm::ivec3 v) { return Columns::covered(cols.column(v.x, v.y), v.z, v.z); };
    return filled(below) != filled(above);
}

// Calls `sample(cell, axis, place, normal)` for the plane samples of the triangle (grid
// coordinates): its crossings with the lines of voxel centres along its dominant axis. The lines
// meet it at most 55 degrees from square, so on it the samples lie at most about 1.7 voxels apart.
template <typename Sample>
void sample_planes(const Point (&p)[3], uint32_t side, uint64_t& rows, const Sample& sample) {
    const glm::dvec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double length = glm::length(cross);
    if (!(length > 1e-12)) return;
    const glm::dvec3 unit = cross / length;
    const float normal[3] = {float(unit.x), float(unit.y), float(unit.z)};
    const int axis = dominant_axis(cross);
    rasterise(along(p[0], axis), along(p[1], axis), along(p[2], axis), side, rows,
              [&](uint32_t i, uint32_t j, double t, const glm::dvec3&, int) {
                  const double floor_t = std::floor(t);
                  const uint32_t k = uint32_t(std::clamp(floor_t, 0.0, double(side - 1)));
                  const glm::uvec3 cell = axis == 0   ? glm::uvec3(k, i, j)
                                          : axis == 1 ? glm::uvec3(j, k, i)
                                                      : glm::uvec3(i, j, k);
                  sample(cell, axis, t - floor_t, normal);
              });
}

Columns build_columns(const TriangleSource& source, const Grid& g, uint64_t triangles,
                      const ImportOptions& options) {
    const ImportProgress& progress = options.progress;
    Columns cols;
    cols.side = g.side;
    const size_t column_count = size_t(g.side) * g.side;
    // Pass 1: count the crossings of each column and the plane samples, bounding the rows scanned
    // as we go.
    std::vector<uint32_t> count(column_count + 1, 0);
    uint64_t rows = 0, crossings = 0, samples = 0, done = 0;
    const auto report = [&](const char* stage, double base) {
        if (progress && ++done % kProgressEvery == 0)
            progress(stage, base + 0.5 * double(done) / double(triangles));
    };
    const auto grid_triangle = [&](const Triangle& t, Point(&p)[3]) {
        for (int v = 0; v < 3; ++v) p[v] = g.to_grid(t.p[v]);
    };
    source.visit([&](const Triangle& t) {
        Point p[3];
        grid_triangle(t, p);
        rasterise(p[0], p[1], p[2], g.side, rows,
                  [&](uint32_t i, uint32_t j, double, const glm::dvec3&, int) {
                      ++count[size_t(j) * g.side + i];
                      ++crossings;
                  });
        sample_planes(p, g.side, rows, [&](glm::uvec3, int, double, const float*) { ++samples; });
        if (rows > kMaxImportRows)
            throw MeshImportError("at depth " + std::to_string(g.depth) + " the triangles span more than " +
                                  millions(double(kMaxImportRows)) +
                                  " voxel rows in all (slivers across the " +
                                  "mesh?): " + depth_advice(double(rows), g.depth, double(kMaxImportRows)));
        // The plane samples are crossings too, along the triangles' dominant axes.
        if (crossings + samples > kMaxImportCrossings)
            throw MeshImportError(
                "at depth " + std::to_string(g.depth) +
                " the triangles cross the columns of voxels more than " +
                millions(double(kMaxImportCrossings)) + " times (" +
                bytes_text(double(kMaxImportCrossings) * sizeof(Hit)) +
                "): " + depth_advice(double(crossings + samples), g.depth, double(kMaxImportCrossings)));
        report("rasterising", 0.0);
    });
    // Pass 2: store them, each column's in its own slice.
    std::vector<uint32_t> next(column_count + 1, 0);
    for (size_t c = 0; c < column_count; ++c) next[c + 1] = next[c] + count[c];
    count.clear();
    count.shrink_to_fit();
    std::vector<Hit> hits(crossings);
    std::vector<uint32_t> begin = next;
    cols.samples.reserve(samples);
    rows = 0;
    done = 0;
    source.visit([&](const Triangle& t) {
        Point p[3];
        grid_triangle(t, p);
        rasterise(
            p[0], p[1], p[2], g.side, rows,
            [&](uint32_t i, uint32_t j, double z, const glm::dvec3& w, int facing) {
                uint32_t rgba = pack(corner_colour(t, w));
                if (t.texture) {  // the texel at the crossing, in world metres
                    const glm::vec4 colour = float(w.x) * t.c[0] + float(w.y) * t.c[1] + float(w.z) * t.c[2];
                    rgba = quantise_rgb5(pack(textured_colour(
                        t, g.corner + g.voxel * glm::dvec3(double(i) + 0.5, double(j) + 0.5, z), colour)));
                }
                hits[next[size_t(j) * g.side + i]++] = {float(z), rgba, int8_t(facing)};
            });
        sample_planes(p, g.side, rows, [&](glm::uvec3 cell, int axis, double place, const float* normal) {
            if (cols.samples.size() < samples)
                cols.samples.push_back(plane_sample(cell, axis, place, normal));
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
        column_runs(std::span<Hit>(hits.data() + begin[c], hits.data() + begin[c + 1]), g.side, options.fill,
                    cols.runs);
    }
    cols.first[column_count] = uint32_t(cols.runs.size());
    cols.runs.shrink_to_fit();
    hits.clear();
    hits.shrink_to_fit();
    // The samples where the fill changes, by column and height, and each column's first.
    std::erase_if(cols.samples, [&](PlaneSample s) { return !on_the_surface(cols, s); });
    std::sort(cols.samples.begin(), cols.samples.end());
    cols.samples.shrink_to_fit();
    cols.sample_first.assign(column_count + 1, 0);
    for (const PlaneSample s : cols.samples) {
        const glm::ivec3 cell = sample_cell(s);
        ++cols.sample_first[size_t(cell.y) * g.side + size_t(cell.x) + 1];
    }
    for (size_t c = 0; c < column_count; ++c) cols.sample_first[c + 1] += cols.sample_first[c];
    return cols;
}

// ---- 5. Octree ----------------------------------------------------------------------------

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

    // A surface leaf's plane: the mesh's own, from the plane sample nearest the voxel's centre in
    // the 27 voxels around it (the triangle's normal, turned outward as the occupancy gradient
    // says, and the signed distance of its plane from the centre, in voxels). Without a sample
    // near, the occupancy gradient over the 26 neighbours and a plane through the centre.
    void surface(uint32_t i, uint32_t j, uint32_t k, pv_node& leaf) const {
        glm::vec3 g(0.0f);
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                const uint32_t bits = Columns::three(cols_.column(int64_t(i) + di, int64_t(j) + dj), k);
                for (int dk = -1; dk <= 1; ++dk)
                    if (!(bits & (1u << (dk + 1)))) g += glm::vec3(di, dj, dk);
            }
        const glm::dvec3 centre(double(i) + 0.5, double(j) + 0.5, double(k) + 0.5);
        double nearest = std::numeric_limits<double>::infinity();
        glm::dvec3 point(0.0);
        PlaneSample best = 0;
        // The voxel's own column first, then those beside it, then those at its corners: a sample
        // there is at least 1/2 (or 1/2 twice) across from the centre, so once one nearer is
        // found they need no look.
        constexpr int kAround[9][2] = {{0, 0}, {1, 0},  {-1, 0}, {0, 1},  {0, -1},
                                       {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
        for (const auto& [di, dj] : kAround) {
            if (nearest <= 0.25 * double(std::abs(di) + std::abs(dj))) continue;
            const int64_t ci = int64_t(i) + di, cj = int64_t(j) + dj;
            const std::span<const PlaneSample> col = cols_.samples_of(ci, cj);
            if (col.empty()) continue;
            const PlaneSample from = sample_key(uint64_t(ci), uint64_t(cj), k == 0 ? 0 : k - 1);
            for (auto s = std::lower_bound(col.begin(), col.end(), from);
                 s != col.end() && ((*s >> 28) & 0xFFF) <= k + 1; ++s) {
                const glm::dvec3 at = sample_point(*s);
                const double d = glm::dot(at - centre, at - centre);
                if (d >= nearest) continue;
                nearest = d;
                point = at;
                best = *s;
            }
        }
        if (nearest < std::numeric_limits<double>::infinity()) {
            glm::dvec3 normal = sample_normal(best);
            if (glm::dot(normal, glm::dvec3(g)) < 0.0) normal = -normal;
            const double offset = glm::dot(point - centre, normal);
            // A plane that is the voxel's own face is left bare, as a painted block's faces are
            // (docs/voxel-format.md): the renderer and the export draw it exactly.
            const double axial = std::max({std::abs(normal.x), std::abs(normal.y), std::abs(normal.z)});
            if (axial > 1.0 - 1e-6 && std::abs(offset - 0.5) < 0.5 / 127.0) return;
            const float nn[3] = {float(normal.x), float(normal.y), float(normal.z)};
            pv_surface_encode(nn, float(offset), leaf.surface);
        } else if (glm::length(g) > 1e-3f) {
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
    const Grid g = fit_grid(s, options.depth, options.voxel_size);
    check_node_estimate(s, g);
    ImportedLayer out;
    out.open_edges = count_open_edges(source, s.triangles);
    if (out.open_edges > 0) out.warnings.push_back(open_mesh_warning(out.open_edges, options.fill));
    if (options.progress) options.progress("rasterising", 0.0);
    Columns cols = build_columns(source, g, s.triangles, options);
    if (release) release();
    for (const Run& r : cols.runs) out.voxels += uint64_t(r.k1) - r.k0 + 1;
    if (out.voxels == 0)
        throw MeshImportError(out.open_edges == 0 ? "the mesh encloses no voxel (is it closed?)"
                                                  : "the mesh encloses no voxel: it is not closed (" +
                                                        std::to_string(out.open_edges) + " open edges)");
    // Now that the colours are known: the tree they make must fit too, before it is built.
    const double estimate = node_estimate(cols);
    if (estimate > double(kMaxImportNodes))
        throw MeshImportError("depth " + std::to_string(g.depth) + " needs about " + millions(estimate) +
                              " nodes with the mesh's colours (" + bytes_text(estimate * sizeof(pv_node)) +
                              "); the limit is " + millions(double(kMaxImportNodes)) + " (" +
                              bytes_text(double(kMaxImportNodes) * sizeof(pv_node)) +
                              "): " + depth_advice(estimate, g.depth, double(kMaxImportNodes)));

    out.triangles = size_t(s.triangles);
    out.layer.depth = options.depth;
    out.layer.layer.name = options.name.empty() ? "Import" : options.name;
    out.layer.layer.position = glm::vec3(g.corner);
    out.layer.layer.voxel_size = float(g.voxel);
    if (options.progress) options.progress("building", 0.0);
    // Breadth first, as compact_svo numbers a saved scene's nodes.
    out.layer.nodes = OctreeBuilder(cols, options.depth, options.progress).build(estimate);
    if (options.progress) options.progress("building", 1.0);
    return out;
}

}  // namespace pv::interchange::detail
