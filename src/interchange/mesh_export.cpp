// mesh_export.cpp — surface nets over leaf voxels, and a scene's layers as meshes. The files are
// written by mesh_write.cpp.
//
// Sections:
//   1. Surface nets (extract_surface)
//   2. Scenes to meshes
#include "polyvox/interchange/mesh_export.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <unordered_map>

#include "polyvox/gpu/surface.h"
#include "polyvox/voxel_state/surface_voxels.h"

namespace pv::interchange {
namespace {

// Voxel and corner coordinates are in 0..2^20; neighbours reach -1. 21 bits each, offset by one.
uint64_t key(int64_t i, int64_t j, int64_t k) {
    return uint64_t(i + 1) | uint64_t(j + 1) << 21 | uint64_t(k + 1) << 42;
}

struct Plane {
    glm::vec3 point, normal;
};

}  // namespace

// ---- 1. Surface nets ----------------------------------------------------------------------------

namespace {

// Surface nets over `voxels` (the candidates for faces), asking `lookup` about any voxel not among
// them: filled (with its colour and surface bytes) or empty. A voxel not among the candidates has
// no exposed face by the caller's promise, so only its colour and surface plane count at a corner.
Mesh surface_nets(const std::vector<LeafVoxel>& voxels,
                  const std::function<std::optional<LeafVoxel>(int64_t, int64_t, int64_t)>& lookup) {
    std::unordered_map<uint64_t, uint32_t> listed;
    listed.reserve(voxels.size() * 2);
    for (uint32_t v = 0; v < voxels.size(); ++v)
        listed.emplace(key(voxels[v].i, voxels[v].j, voxels[v].k), v);
    const auto is_filled = [&](int64_t i, int64_t j, int64_t k) {
        return listed.count(key(i, j, k)) != 0 || (lookup && lookup(i, j, k).has_value());
    };

    // Exposed faces: bit 2a is the -a face, bit 2a + 1 the +a face.
    std::vector<uint8_t> exposed(voxels.size(), 0);
    std::unordered_map<uint64_t, uint32_t> corner_vertex;
    std::vector<glm::ivec3> corners;
    std::vector<std::array<uint32_t, 4>> quads;
    const auto vertex = [&](glm::ivec3 c) {
        const auto [it, fresh] = corner_vertex.emplace(key(c.x, c.y, c.z), uint32_t(corners.size()));
        if (fresh) corners.push_back(c);
        return it->second;
    };
    for (uint32_t v = 0; v < voxels.size(); ++v) {
        const glm::ivec3 p(int(voxels[v].i), int(voxels[v].j), int(voxels[v].k));
        for (int a = 0; a < 3; ++a) {
            for (int side = 0; side < 2; ++side) {
                glm::ivec3 n = p;
                n[a] += side ? 1 : -1;
                if (is_filled(n.x, n.y, n.z)) continue;
                exposed[v] |= uint8_t(1u << (2 * a + side));
                // The face's corners counter-clockwise seen from outside: (u, v) = (a + 1, a + 2) in
                // the order (0,0) (1,0) (1,1) (0,1) faces +a (e_u x e_v = e_a); reversed for -a.
                const int u = (a + 1) % 3, w = (a + 2) % 3;
                std::array<uint32_t, 4> q{};
                const int du[4] = {0, 1, 1, 0}, dw[4] = {0, 0, 1, 1};
                for (int c = 0; c < 4; ++c) {
                    glm::ivec3 corner = p;
                    corner[a] += side;
                    corner[u] += du[c];
                    corner[w] += dw[c];
                    q[side ? c : 3 - c] = vertex(corner);
                }
                quads.push_back(q);
            }
        }
    }
    // The voxel at p with its exposed faces: listed, or looked up (no exposed face), or none.
    const auto around_voxel = [&](glm::ivec3 p, LeafVoxel& out, uint8_t& faces) {
        if (const auto it = listed.find(key(p.x, p.y, p.z)); it != listed.end()) {
            out = voxels[it->second];
            faces = exposed[it->second];
            return true;
        }
        if (!lookup) return false;
        const auto found = lookup(p.x, p.y, p.z);
        if (!found) return false;
        out = *found;
        faces = 0;
        return true;
    };

    Mesh mesh;
    mesh.positions.resize(corners.size());
    mesh.normals.resize(corners.size());
    mesh.colours.resize(corners.size());
    for (size_t c = 0; c < corners.size(); ++c) {
        const glm::vec3 corner(corners[c]);
        glm::vec3 sum(0.0f), normal_sum(0.0f), face_normals(0.0f);
        glm::vec4 colour(0.0f);
        int planes = 0, around = 0;
        for (int d = 0; d < 8; ++d) {
            const glm::ivec3 p = corners[c] - glm::ivec3(1 - (d & 1), 1 - ((d >> 1) & 1), 1 - ((d >> 2) & 1));
            LeafVoxel vox;
            uint8_t faces = 0;
            if (!around_voxel(p, vox, faces)) continue;
            for (int k = 0; k < 4; ++k) colour[k] += pv_rgba8_channel(vox.rgba, k);
            ++around;
            const auto project = [&](const Plane& pl) {
                sum += corner - pl.normal * glm::dot(corner - pl.point, pl.normal);
                normal_sum += pl.normal;
                ++planes;
            };
            for (int a = 0; a < 3; ++a) {
                // The voxel's faces that touch this corner: -a when the corner is on its low side.
                const int side = corners[c][a] == p[a] ? 0 : 1;
                if (faces & (1u << (2 * a + side))) {
                    glm::vec3 n(0.0f);
                    n[a] = side ? 1.0f : -1.0f;
                    face_normals += n;
                }
            }
            float n[3], offset = 0.0f;
            if (pv_surface_decode(vox.surface, n, &offset)) {
                const glm::vec3 normal(n[0], n[1], n[2]);
                project({glm::vec3(p) + 0.5f + normal * offset, normal});
            } else {
                for (int a = 0; a < 3; ++a) {
                    const int side = corners[c][a] == p[a] ? 0 : 1;
                    if (!(faces & (1u << (2 * a + side)))) continue;
                    glm::vec3 normal(0.0f);
                    normal[a] = side ? 1.0f : -1.0f;
                    project({glm::vec3(p) + 0.5f + 0.5f * normal, normal});
                }
            }
        }
        glm::vec3 pos = planes ? sum / float(planes) : corner;
        pos = glm::clamp(pos, corner - 0.5f, corner + 0.5f);
        glm::vec3 normal = glm::dot(normal_sum, normal_sum) > 1e-12f ? normal_sum : face_normals;
        normal = glm::dot(normal, normal) > 1e-12f ? glm::normalize(normal) : glm::vec3(0.0f, 1.0f, 0.0f);
        mesh.positions[c] = pos;
        mesh.normals[c] = normal;
        mesh.colours[c] = around ? colour / float(around) : glm::vec4(1.0f);
    }

    mesh.indices.reserve(quads.size() * 6);
    for (const auto& q : quads) {
        const glm::vec3 *a = &mesh.positions[q[0]], *b = &mesh.positions[q[1]], *c = &mesh.positions[q[2]],
                        *d = &mesh.positions[q[3]];
        // The shorter diagonal gives the better-shaped pair of triangles.
        if (glm::dot(*a - *c, *a - *c) <= glm::dot(*b - *d, *b - *d))
            mesh.indices.insert(mesh.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
        else
            mesh.indices.insert(mesh.indices.end(), {q[0], q[1], q[3], q[1], q[2], q[3]});
    }

    return mesh;
}

// Leaf-voxel coordinates of a level `scale` times coarser than the leaves to world metres.
void place_in_world(Mesh& mesh, const Layer& layer, float scale) {
    for (glm::vec3& p : mesh.positions) p = world_from_layer(layer, p * scale);
    const glm::quat q = glm::normalize(layer.orientation);
    for (glm::vec3& n : mesh.normals) n = q * n;
    mesh.name = layer.name;
    mesh.origin = layer.position;
    mesh.orientation = q;
}

}  // namespace

Mesh extract_surface(const std::vector<LeafVoxel>& voxels, const Layer* layer) {
    Mesh mesh = surface_nets(voxels, {});
    if (layer) place_in_world(mesh, *layer, 1.0f);
    return mesh;
}

Mesh extract_surface(const SurfaceVoxels& surface, uint32_t depth, const Layer& layer) {
    Mesh mesh = surface_nets(surface.exposed_voxels(),
                             [&](int64_t i, int64_t j, int64_t k) { return surface.at(i, j, k); });
    place_in_world(mesh, layer, std::ldexp(1.0f, int(depth) - int(surface.level())));
    mesh.depth = depth;
    mesh.exported_depth = surface.level();
    return mesh;
}

// ---- 2. Scenes to meshes -------------------------------------------------------------------------

std::vector<Mesh> scene_meshes(const SceneData& scene, bool include_hidden,
                               const std::function<void(size_t, size_t)>& progress) {
    std::vector<Mesh> out;
    for (size_t i = 0; i < scene.layers.size(); ++i) {
        const SceneLayer& sl = scene.layers[i];
        if (sl.layer.visible || include_hidden) {
            VoxelStateSnapshot s;
            s.nodes = sl.nodes;
            // The level that holds all the detail (a block of SOLID nodes needs no finer one), or
            // the finest coarser one whose surface fits kMaxExportFaces: full detail for any
            // painting made by hand; only a huge surface (a giant import) is contoured coarser.
            const uint32_t detail = detail_level(s, 0, sl.depth);
            uint32_t level = detail;
            while (level > 1 &&
                   SurfaceVoxels(s, 0, sl.depth, level).exposed_faces(kMaxExportFaces) > kMaxExportFaces)
                --level;
            Mesh m = extract_surface(SurfaceVoxels(s, 0, sl.depth, level), sl.depth, sl.layer);
            m.coarsened = level < detail;
            m.voxel_size = sl.layer.voxel_size * float(uint64_t{1} << (sl.depth - level));
            if (m.name.empty()) m.name = "layer " + to_string(sl.layer.id);
            if (!m.indices.empty()) out.push_back(std::move(m));
        }
        if (progress) progress(i + 1, scene.layers.size());
    }
    return out;
}

size_t painted_hidden_layers(const SceneData& scene) {
    size_t painted = 0;
    for (const SceneLayer& sl : scene.layers) {
        if (sl.layer.visible) continue;
        VoxelStateSnapshot s;
        s.nodes = sl.nodes;
        painted += count_filled_voxels(s, 0, sl.depth) > 0;
    }
    return painted;
}

}  // namespace pv::interchange
