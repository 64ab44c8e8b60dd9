#include "polyvox/interchange/mesh_import.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <unordered_map>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "polyvox/gpu/surface.h"

namespace pv::interchange {
namespace {

uint64_t key(uint32_t i, uint32_t j, uint32_t k) {
    return uint64_t(i) | uint64_t(j) << 21 | uint64_t(k) << 42;
}

struct Hit {
    float z;
    glm::vec4 colour;
};

// Builds the octree of `voxels` (leaf key -> RGBA8) bottom-up into a node pool, root first.
class OctreeBuilder {
public:
    OctreeBuilder(const std::unordered_map<uint64_t, uint32_t>& voxels,
                  const std::unordered_map<uint64_t, glm::vec3>& normals, uint32_t depth)
        : voxels_(voxels), normals_(normals), depth_(depth) {}

    std::vector<pv_node> build() {
        nodes_.clear();
        nodes_.push_back(empty());
        const pv_node root = subtree(0, 0, 0, 0);
        nodes_[0] = root;
        return nodes_;
    }

private:
    static pv_node empty() {
        pv_node n{};
        n.meta = PV_META_EMPTY;
        for (uint32_t& c : n.child) c = PV_NONE;
        return n;
    }

    // The node for the cube at `level` with origin (x, y, z); its children are appended to the pool.
    pv_node subtree(uint32_t level, uint32_t x, uint32_t y, uint32_t z) {
        if (level == depth_) {
            pv_node n = empty();
            const auto v = voxels_.find(key(x, y, z));
            if (v == voxels_.end()) return n;
            n.meta = PV_META_SOLID;
            n.attr[PV_ATTR_COLOUR] = v->second;
            n.attr[PV_ATTR_COVERAGE] = PV_COVERAGE_FULL;
            if (const auto normal = normals_.find(key(x, y, z)); normal != normals_.end()) {
                const float nn[3] = {normal->second.x, normal->second.y, normal->second.z};
                pv_surface_encode(nn, 0.0f, n.surface);
            }
            return n;
        }
        const uint32_t half = 1u << (depth_ - level - 1);
        pv_node children[8];
        bool any = false;
        for (uint32_t c = 0; c < 8; ++c) {
            children[c] =
                subtree(level + 1, x + (c & 1 ? half : 0), y + (c & 2 ? half : 0), z + (c & 4 ? half : 0));
            any |= children[c].meta != PV_META_EMPTY || has_children(children[c]);
        }
        pv_node n = empty();
        if (!any) return n;
        bool uniform = true;
        for (uint32_t c = 0; c < 8 && uniform; ++c)
            uniform = children[c].meta == PV_META_SOLID && !has_children(children[c]) &&
                      !pv_surface_present(children[c].surface) &&
                      children[c].attr[PV_ATTR_COLOUR] == children[0].attr[PV_ATTR_COLOUR];
        if (uniform) return children[0];  // eight identical solid leaves collapse into one
        // A summary as pv_default_aggregate makes it: coverage-weighted colour, mean coverage.
        double coverage = 0.0, colour[4] = {0, 0, 0, 0};
        glm::vec3 normal(0.0f);
        for (uint32_t c = 0; c < 8; ++c) {
            if (children[c].meta == PV_META_EMPTY && !has_children(children[c])) continue;
            const double w = double(children[c].attr[PV_ATTR_COVERAGE]) / PV_COVERAGE_FULL;
            coverage += w;
            for (int k = 0; k < 4; ++k)
                colour[k] += w * pv_rgba8_channel(children[c].attr[PV_ATTR_COLOUR], k);
            float nn[3], offset;
            if (pv_surface_decode(children[c].surface, nn, &offset))
                normal += float(w) * glm::vec3(nn[0], nn[1], nn[2]);
            const uint32_t index = static_cast<uint32_t>(nodes_.size());
            nodes_.push_back(children[c]);
            n.child[c] = index;
        }
        n.meta = PV_META_MIXED;
        n.attr[PV_ATTR_COVERAGE] = static_cast<uint32_t>(coverage / 8.0 * PV_COVERAGE_FULL + 0.5);
        float rgba[4];
        for (int k = 0; k < 4; ++k) rgba[k] = coverage > 0 ? float(colour[k] / coverage) : 0.0f;
        n.attr[PV_ATTR_COLOUR] = pv_pack_rgba8(rgba);
        if (glm::length(normal) > 1e-3f) {
            const glm::vec3 u = glm::normalize(normal);
            const float nn[3] = {u.x, u.y, u.z};
            pv_surface_encode(nn, 0.0f, n.surface);
        }
        return n;
    }

    static bool has_children(const pv_node& n) {
        return std::any_of(std::begin(n.child), std::end(n.child), [](uint32_t c) { return c != PV_NONE; });
    }

    const std::unordered_map<uint64_t, uint32_t>& voxels_;
    const std::unordered_map<uint64_t, glm::vec3>& normals_;
    uint32_t depth_;
    std::vector<pv_node> nodes_;
};

}  // namespace

ImportedLayer voxelise_triangles(const std::vector<glm::vec3>& positions,
                                 const std::vector<glm::vec4>& colours, const ImportOptions& options) {
    if (options.depth < PV_MIN_DEPTH || options.depth > 12)
        throw MeshImportError("import: depth " + std::to_string(options.depth) + " is outside " +
                              std::to_string(PV_MIN_DEPTH) +
                              "..12 (a voxelised mesh is kept whole in memory)");
    if (positions.empty() || positions.size() % 3 != 0 || colours.size() != positions.size())
        throw MeshImportError("import: the mesh has no triangles");
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : positions) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw MeshImportError("import: the mesh has a NaN or infinite vertex");
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const float longest = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    if (!(longest > 0.0f)) throw MeshImportError("import: the mesh is flat or a point");
    const uint32_t side = 1u << options.depth;
    const float voxel = longest / float(side - 2);
    const glm::vec3 corner = lo - glm::vec3(voxel);
    const auto grid = [&](glm::vec3 p) { return (p - corner) / voxel; };

    // Each column (i, j) along z: where triangles cross its centre line, with their colour.
    std::unordered_map<uint64_t, std::vector<Hit>> columns;
    // Edge function of a -> b at p (positive on the left), and the top-left rule, so a column
    // through an edge or a vertex shared by two triangles crosses exactly one of them.
    const auto edge = [](glm::vec2 a, glm::vec2 b, glm::vec2 p) {
        return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    };
    const auto top_left = [](glm::vec2 a, glm::vec2 b) { return b.y < a.y || (b.y == a.y && b.x < a.x); };
    for (size_t t = 0; t < positions.size(); t += 3) {
        glm::vec3 a = grid(positions[t]), b = grid(positions[t + 1]), c = grid(positions[t + 2]);
        glm::vec4 ca = colours[t], cb = colours[t + 1], cc = colours[t + 2];
        float area = edge(a, b, c);
        if (std::abs(area) < 1e-12f) continue;  // edge-on seen along z
        if (area < 0.0f) {                      // counter-clockwise in the xy projection
            std::swap(b, c);
            std::swap(cb, cc);
            area = -area;
        }
        const int i0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}) - 0.5f))),
                  i1 = std::min(int(side) - 1, int(std::ceil(std::max({a.x, b.x, c.x}) - 0.5f)));
        const int j0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}) - 0.5f))),
                  j1 = std::min(int(side) - 1, int(std::ceil(std::max({a.y, b.y, c.y}) - 0.5f)));
        for (int i = i0; i <= i1; ++i)
            for (int j = j0; j <= j1; ++j) {
                const glm::vec2 q(float(i) + 0.5f, float(j) + 0.5f);
                const float wa = edge(b, c, q), wb = edge(c, a, q), wc = edge(a, b, q);
                const auto inside = [&](float w, glm::vec3 from, glm::vec3 to) {
                    return w > 0.0f || (w == 0.0f && top_left(from, to));
                };
                if (!inside(wa, b, c) || !inside(wb, c, a) || !inside(wc, a, b)) continue;
                const float la = wa / area, lb = wb / area, lc = wc / area;
                columns[key(uint32_t(i), uint32_t(j), 0)].push_back(
                    {la * a.z + lb * b.z + lc * c.z, la * ca + lb * cb + lc * cc});
            }
    }
    std::unordered_map<uint64_t, uint32_t> voxels;
    for (auto& [column, hits] : columns) {
        std::sort(hits.begin(), hits.end(), [](const Hit& x, const Hit& y) { return x.z < y.z; });
        const uint32_t i = uint32_t(column & 0x1FFFFF), j = uint32_t((column >> 21) & 0x1FFFFF);
        for (size_t h = 0; h + 1 < hits.size(); h += 2) {  // even-odd: inside between pairs
            const int k0 = std::max(0, int(std::ceil(hits[h].z - 0.5f)));
            const int k1 = std::min(int(side) - 1, int(std::floor(hits[h + 1].z - 0.5f)));
            for (int k = k0; k <= k1; ++k) {
                // Colour from the nearer crossing, so both faces keep their own colours.
                const bool nearer_entry = float(k) + 0.5f - hits[h].z <= hits[h + 1].z - float(k) - 0.5f;
                const glm::vec4 c =
                    glm::clamp(nearer_entry ? hits[h].colour : hits[h + 1].colour, 0.0f, 1.0f);
                const float rgba[4] = {c.r, c.g, c.b, c.a};
                voxels[key(i, j, uint32_t(k))] = pv_pack_rgba8(rgba);
            }
        }
    }
    if (voxels.empty()) throw MeshImportError("import: the mesh encloses no voxel (is it closed?)");

    // Surface voxels (a face-neighbour empty) get the occupancy gradient as their normal.
    std::unordered_map<uint64_t, glm::vec3> normals;
    const auto filled = [&](int i, int j, int k) {
        return i >= 0 && j >= 0 && k >= 0 && i < int(side) && j < int(side) && k < int(side) &&
               voxels.count(key(uint32_t(i), uint32_t(j), uint32_t(k)));
    };
    for (const auto& [v, rgba] : voxels) {
        const int i = int(v & 0x1FFFFF), j = int((v >> 21) & 0x1FFFFF), k = int(v >> 42);
        if (filled(i - 1, j, k) && filled(i + 1, j, k) && filled(i, j - 1, k) && filled(i, j + 1, k) &&
            filled(i, j, k - 1) && filled(i, j, k + 1))
            continue;
        glm::vec3 g(0.0f);
        for (int dk = -1; dk <= 1; ++dk)
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di)
                    if (!filled(i + di, j + dj, k + dk)) g += glm::vec3(di, dj, dk);
        if (glm::length(g) > 1e-3f) normals[v] = glm::normalize(g);
    }

    ImportedLayer out;
    out.triangles = positions.size() / 3;
    out.voxels = voxels.size();
    out.layer.depth = options.depth;
    out.layer.layer.name = options.name.empty() ? "Import" : options.name;
    out.layer.layer.position = corner;
    out.layer.layer.voxel_size = voxel;
    // Renumber breadth-first through the scene code's own compaction, as a saved scene is.
    VoxelStateSnapshot pool;
    pool.nodes = OctreeBuilder(voxels, normals, options.depth).build();
    out.layer.nodes = compact_svo(pool, 0, options.depth, "import");
    return out;
}

ImportedLayer voxelise_mesh_file(const std::string& path, const ImportOptions& options) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(
        path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
    if (!scene || !scene->mRootNode)
        throw MeshImportError(path + ": Assimp cannot read it: " + importer.GetErrorString());
    std::vector<glm::vec3> positions;
    std::vector<glm::vec4> colours;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* mesh = scene->mMeshes[m];
        glm::vec4 material_colour = options.colour;
        if (mesh->mMaterialIndex < scene->mNumMaterials) {
            aiColor4D diffuse;
            if (scene->mMaterials[mesh->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS)
                material_colour = {diffuse.r, diffuse.g, diffuse.b, 1.0f};
        }
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (unsigned v = 0; v < 3; ++v) {
                const unsigned index = face.mIndices[v];
                const aiVector3D& p = mesh->mVertices[index];
                positions.push_back({p.x, p.y, p.z});
                if (mesh->HasVertexColors(0)) {
                    const aiColor4D& c = mesh->mColors[0][index];
                    colours.push_back({c.r, c.g, c.b, 1.0f});
                } else {
                    colours.push_back(material_colour);
                }
            }
        }
    }
    ImportOptions named = options;
    if (named.name.empty()) named.name = std::filesystem::path(path).stem().string();
    try {
        return voxelise_triangles(positions, colours, named);
    } catch (const MeshImportError& e) {
        throw MeshImportError(path + ": " + e.what());
    }
}

}  // namespace pv::interchange
