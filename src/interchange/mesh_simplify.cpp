// mesh_simplify.cpp — see mesh_simplify.h.
#include "polyvox/interchange/mesh_simplify.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

namespace pv::interchange {
namespace {

// Tries of meshopt_simplify per mesh: each step toward the target, and each retry halfway.
constexpr int kMaxSimplifySteps = 20;

// Whether every edge is used by exactly two triangles, once in each direction (a closed,
// consistently wound surface): each directed edge once, and its reverse present.
bool closed(const std::vector<uint32_t>& indices) {
    std::vector<uint64_t> edges;
    edges.reserve(indices.size());
    for (size_t t = 0; t + 2 < indices.size(); t += 3)
        for (size_t k = 0; k < 3; ++k)
            edges.push_back(uint64_t(indices[t + k]) << 32 | indices[t + (k + 1) % 3]);
    std::sort(edges.begin(), edges.end());
    if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
    return std::all_of(edges.begin(), edges.end(), [&](uint64_t e) {
        return std::binary_search(edges.begin(), edges.end(), e << 32 | e >> 32);
    });
}

// Takes out pairs of triangles on the same three vertices wound opposite ways: zero-volume fins
// that meshoptimizer 0.18's collapses sometimes leave on a closed surface, whose edges would each
// be used four times. Without them the neighbours' edges pair up again. Returns the pairs removed.
size_t remove_fins(std::vector<uint32_t>& indices) {
    struct Face {
        std::array<uint32_t, 3> sorted;
        bool even;  // the winding: whether (a, b, c) is an even permutation of `sorted`
        size_t index;
    };
    std::vector<Face> faces;
    faces.reserve(indices.size() / 3);
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        std::array<uint32_t, 3> v = {indices[t], indices[t + 1], indices[t + 2]};
        const uint32_t* first = std::min_element(v.begin(), v.end());
        std::rotate(v.begin(), v.begin() + (first - v.data()), v.end());  // smallest first, winding kept
        const bool even = v[1] < v[2];
        if (!even) std::swap(v[1], v[2]);
        faces.push_back({v, even, t / 3});
    }
    std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) {
        return std::tie(a.sorted, a.even) < std::tie(b.sorted, b.even);
    });
    std::vector<bool> drop(faces.size(), false);
    size_t pairs = 0;
    for (size_t f = 0; f + 1 < faces.size(); ++f)
        if (faces[f].sorted == faces[f + 1].sorted && !faces[f].even && faces[f + 1].even &&
            (f + 2 == faces.size() || faces[f + 2].sorted != faces[f].sorted) &&
            (f == 0 || faces[f - 1].sorted != faces[f].sorted)) {
            drop[faces[f].index] = drop[faces[f + 1].index] = true;
            ++pairs;
        }
    if (pairs == 0) return 0;
    size_t out = 0;
    for (size_t t = 0; t < drop.size(); ++t)
        if (!drop[t])
            for (size_t k = 0; k < 3; ++k) indices[out++] = indices[t * 3 + k];
    indices.resize(out);
    return pairs;
}

// Keeps the vertices `remap` sends somewhere (~0u: dropped), `count` of them, in their new order.
template <typename T>
void remap_stream(std::vector<T>& stream, const std::vector<unsigned>& remap, size_t count) {
    if (stream.size() != remap.size()) return;  // absent (or malformed): left alone
    std::vector<T> out(count);
    meshopt_remapVertexBuffer(out.data(), stream.data(), stream.size(), sizeof(T), remap.data());
    stream = std::move(out);
}

void remap_vertices(Mesh& mesh, const std::vector<unsigned>& remap, size_t count) {
    remap_stream(mesh.normals, remap, count);
    remap_stream(mesh.colours, remap, count);
    remap_stream(mesh.positions, remap, count);
    meshopt_remapIndexBuffer(mesh.indices.data(), mesh.indices.data(), mesh.indices.size(), remap.data());
}

}  // namespace

SimplifyReport simplify_mesh(Mesh& mesh, const SimplifyOptions& options) {
    if (!(options.ratio >= 0.0f && options.ratio <= 1.0f))
        throw MeshExportError("the simplification ratio " + std::to_string(options.ratio) +
                              " is outside 0..1 (the fraction of the triangles to keep)");
    if (!(options.max_error >= 0.0f && options.max_error <= 1.0f))
        throw MeshExportError("the simplification error " + std::to_string(options.max_error) +
                              " is outside 0..1 (a fraction of the mesh's extent)");
    if (!(options.max_error_m >= 0.0f && std::isfinite(options.max_error_m)))
        throw MeshExportError("the simplification error must be a length of 0 m or more");
    SimplifyReport report;
    report.triangles_before = report.triangles_after = mesh.triangles();
    if (mesh.indices.size() < 3 || mesh.positions.empty()) return report;
    const Mesh input = mesh;

    // Weld by position: one vertex per point, so an edge is shared by index where it is in space.
    std::vector<unsigned> remap(mesh.positions.size());
    const size_t welded =
        meshopt_generateVertexRemap(remap.data(), mesh.indices.data(), mesh.indices.size(),
                                    mesh.positions.data(), mesh.positions.size(), sizeof(glm::vec3));
    remap_vertices(mesh, remap, welded);
    const bool was_closed = closed(mesh.indices);

    // Toward the target in steps that keep the mesh closed. On a voxel surface's flat faces
    // meshoptimizer 0.18 sometimes leaves zero-area triangles that make an edge shared by four;
    // a step that ends so is taken back and retried halfway there, from the last closed mesh, so
    // the result is the closest to the target the simplifier reaches closed. Each step's error
    // adds to the deviation, so each gets what the bound has left.
    const float scale = meshopt_simplifyScale(&mesh.positions[0].x, mesh.positions.size(), sizeof(glm::vec3));
    const double bound =
        options.max_error_m > 0.0f ? (scale > 0.0f ? options.max_error_m / scale : 0.0) : options.max_error;
    const size_t target = size_t(double(mesh.triangles()) * double(options.ratio)) * 3;
    std::vector<uint32_t> current = mesh.indices, step(current.size());
    double spent = 0.0;  // relative error
    size_t aim = target;
    for (int tries = 0; current.size() > target && tries < kMaxSimplifySteps; ++tries) {
        float error = 0.0f;
        step.resize(current.size());
        // The border (an open mesh's) is locked so that open parts keep their outline.
        step.resize(meshopt_simplify(step.data(), current.data(), current.size(), &mesh.positions[0].x,
                                     mesh.positions.size(), sizeof(glm::vec3), aim, float(bound - spent),
                                     meshopt_SimplifyLockBorder, &error));
        const size_t fins = remove_fins(step);
        if (was_closed && !closed(step)) {
            // Halfway there, geometrically (a tenth of the way is 0.32 of it).
            aim = size_t(std::sqrt(double(current.size() / 3) * double(aim / 3))) * 3;
            continue;
        }
        if (step.size() == current.size()) break;  // the bound stops it here
        report.fins_removed += fins;
        spent += double(error);
        current.swap(step);
        aim = target;
    }
    if (current.size() == mesh.indices.size()) {
        report.kept_input = was_closed && target < current.size() && aim != target;
        mesh = input;
        return report;
    }
    report.error = spent * double(scale);
    mesh.indices = std::move(current);

    // Only the vertices still used, in the order the triangles use them.
    remap.assign(mesh.positions.size(), 0);
    const size_t used = meshopt_optimizeVertexFetchRemap(remap.data(), mesh.indices.data(),
                                                         mesh.indices.size(), mesh.positions.size());
    remap_vertices(mesh, remap, used);
    report.triangles_after = mesh.triangles();
    return report;
}

}  // namespace pv::interchange
