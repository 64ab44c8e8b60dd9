// mesh_write.cpp — meshes to files (docs/export.md, Files): glTF, OBJ and PLY through Assimp,
// binary STL written here; every file atomically (core/files.h).
//
// Sections:
//   1. Formats
//   2. Assimp's scene: one node per mesh, colours in each format's space
//   3. Binary STL
//   4. write_meshes
#include <assimp/cexport.h>
#include <assimp/config.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <bit>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string_view>

#include "polyvox/core/files.h"
#include "polyvox/core/srgb.h"
#include "polyvox/interchange/mesh_export.h"

namespace pv::interchange {

// ---- 1. Formats ----------------------------------------------------------------------------------

std::string mesh_format_for(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".glb") return "glb2";
    if (ext == ".gltf") return "gltf2";
    if (ext == ".obj") return "obj";
    if (ext == ".ply") return "ply";
    if (ext == ".stl") return "stl";
    throw MeshExportError(path + ": unknown mesh format \"" + ext + "\" (use " + kMeshFormats + ")");
}

namespace {

bool is_gltf(const std::string& format) { return format == "glb2" || format == "gltf2"; }

// ---- 2. Assimp's scene ---------------------------------------------------------------------------

// A mesh's vertices for Assimp: glTF's in the mesh's own frame (the node carries the placement),
// the other formats' in world metres (Assimp's PLY and STL writers ignore node transforms).
void fill_vertices(const Mesh& src, const std::string& format, aiMesh& dst) {
    const auto nv = uint32_t(src.positions.size());
    dst.mNumVertices = nv;
    dst.mVertices = new aiVector3D[nv];
    dst.mNormals = new aiVector3D[nv];
    dst.mColors[0] = new aiColor4D[nv];
    const glm::dquat to_local = glm::conjugate(glm::normalize(glm::dquat(src.orientation)));
    const glm::dvec3 origin(src.origin);
    for (uint32_t v = 0; v < nv; ++v) {
        glm::dvec3 p(src.positions[v]), n(src.normals[v]);
        if (is_gltf(format)) {
            p = to_local * (p - origin);
            n = glm::normalize(to_local * n);  // the validator wants unit normals to 5e-4
        }
        dst.mVertices[v] = aiVector3D(float(p.x), float(p.y), float(p.z));
        dst.mNormals[v] = aiVector3D(float(n.x), float(n.y), float(n.z));
        const glm::vec4 c = src.colours[v];
        if (is_gltf(format)) {
            // glTF's COLOR_0 is linear light; the painted colour is sRGB-encoded.
            dst.mColors[0][v] = aiColor4D(srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b), c.a);
        } else if (format == "ply") {
            // Assimp's PLY writer truncates (int(c * 255)); half a step up makes that the nearest byte.
            const auto byte = [](float x) { return (float(unit_to_byte(x)) + 0.5f) / 255.0f; };
            dst.mColors[0][v] = aiColor4D(byte(c.r), byte(c.g), byte(c.b), byte(c.a));
        } else {
            dst.mColors[0][v] = aiColor4D(c.r, c.g, c.b, c.a);
        }
    }
}

// The root node "PolyVox" and one child per mesh, named after it; in glTF each child's transform
// is the mesh's placement. (Meshes on one node would be merged by Assimp's glTF writer into one
// mesh named after the first.)
std::unique_ptr<aiScene> assimp_scene(const std::vector<Mesh>& meshes, const std::string& format) {
    // aiScene's destructor frees everything below with delete / delete[].
    auto scene = std::make_unique<aiScene>();
    scene->mRootNode = new aiNode("PolyVox");
    scene->mNumMaterials = 1;
    scene->mMaterials = new aiMaterial* [1] { new aiMaterial() };
    const aiString material_name("painted");
    scene->mMaterials[0]->AddProperty(&material_name, AI_MATKEY_NAME);
    // White: glTF multiplies COLOR_0 by the base colour, so any other would tint the painting twice.
    const aiColor4D white(1.0f, 1.0f, 1.0f, 1.0f);
    scene->mMaterials[0]->AddProperty(&white, 1, AI_MATKEY_COLOR_DIFFUSE);
    scene->mMaterials[0]->AddProperty(&white, 1, AI_MATKEY_BASE_COLOR);
    scene->mNumMeshes = uint32_t(meshes.size());
    scene->mMeshes = new aiMesh*[meshes.size()];
    scene->mRootNode->mNumChildren = uint32_t(meshes.size());
    scene->mRootNode->mChildren = new aiNode*[meshes.size()];
    for (size_t m = 0; m < meshes.size(); ++m) {
        const Mesh& src = meshes[m];
        aiNode* node = new aiNode(src.name);
        scene->mRootNode->mChildren[m] = node;
        node->mParent = scene->mRootNode;
        node->mNumMeshes = 1;
        node->mMeshes = new unsigned[1]{uint32_t(m)};
        if (is_gltf(format)) {
            const glm::quat q = glm::normalize(src.orientation);
            node->mTransformation = aiMatrix4x4(aiVector3D(1.0f), aiQuaternion(q.w, q.x, q.y, q.z),
                                                aiVector3D(src.origin.x, src.origin.y, src.origin.z));
        }
        aiMesh* dst = new aiMesh();
        scene->mMeshes[m] = dst;
        dst->mName = aiString(src.name);
        dst->mMaterialIndex = 0;
        dst->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
        fill_vertices(src, format, *dst);
        const auto nf = uint32_t(src.triangles());
        dst->mNumFaces = nf;
        dst->mFaces = new aiFace[nf];
        for (uint32_t f = 0; f < nf; ++f) {
            dst->mFaces[f].mNumIndices = 3;
            dst->mFaces[f].mIndices =
                new unsigned[3]{src.indices[3 * f], src.indices[3 * f + 1], src.indices[3 * f + 2]};
        }
    }
    return scene;
}

// ---- 3. Binary STL -------------------------------------------------------------------------------

// An 80-byte header (never starting with "solid", which readers take for ASCII STL), the triangle
// count, then per triangle its unit normal, three vertices (little-endian floats, world
// millimetres, counter-clockwise seen from outside) and a zero attribute word: STL has no standard
// colour. STL has no unit either, and every slicer reads millimetres: so millimetres it is, and a
// 10 cm sculpture prints 10 cm tall.
std::string binary_stl(const std::vector<Mesh>& meshes) {
    static_assert(std::endian::native == std::endian::little, "binary STL is little-endian");
    uint64_t triangles = 0;
    for (const Mesh& m : meshes) triangles += m.triangles();
    if (triangles > UINT32_MAX) throw MeshExportError("more than 2^32 triangles do not fit in binary STL");
    std::string out(80, ' ');
    const std::string_view header = "PolyVox binary STL, units: millimetres";
    out.replace(0, header.size(), header);
    out.reserve(84 + triangles * 50);
    const auto put = [&out](const void* bytes, size_t n) { out.append(static_cast<const char*>(bytes), n); };
    const auto count = uint32_t(triangles);
    put(&count, 4);
    for (const Mesh& m : meshes)
        for (size_t t = 0; t < m.triangles(); ++t) {
            const glm::vec3 a = 1000.0f * m.positions[m.indices[3 * t]],
                            b = 1000.0f * m.positions[m.indices[3 * t + 1]],
                            c = 1000.0f * m.positions[m.indices[3 * t + 2]];
            const glm::dvec3 cross = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
            const double length = glm::length(cross);
            const glm::vec3 normal = length > 0.0 ? glm::vec3(cross / length) : glm::vec3(0.0f);
            for (const glm::vec3& v : {normal, a, b, c}) put(&v[0], 12);
            const uint16_t attribute = 0;
            put(&attribute, 2);
        }
    return out;
}

}  // namespace

// ---- 4. write_meshes -----------------------------------------------------------------------------

void write_meshes(const std::string& path, const std::vector<Mesh>& meshes) {
    const std::string format = mesh_format_for(path);
    if (meshes.empty())
        throw MeshExportError(path + ": nothing to export: no painted surface (nothing was written)");
    const std::filesystem::path target(path);
    try {
        if (format == "stl") return write_file_atomically(target, binary_stl(meshes));

        // Assimp writes into memory, one blob a file (an .obj's .mtl, a .gltf's .bin are more),
        // named after the target so that the main file names its companions rightly.
        const std::unique_ptr<aiScene> scene = assimp_scene(meshes, format);
        Assimp::ExportProperties properties;
        properties.SetPropertyString(AI_CONFIG_EXPORT_BLOB_NAME, target.filename().string());
        Assimp::Exporter exporter;
        const aiExportDataBlob* blob = exporter.ExportToBlob(scene.get(), format, 0u, &properties);
        if (blob == nullptr)
            throw MeshExportError(path + ": Assimp could not write it: " + exporter.GetErrorString());
        struct File {
            std::filesystem::path path;
            std::string_view bytes;
        };
        std::vector<File> files;
        for (const aiExportDataBlob* b = blob; b != nullptr; b = b->next) {
            const std::string_view bytes(static_cast<const char*>(b->data), b->size);
            if (b == blob) {
                files.push_back({target, bytes});
                continue;
            }
            const std::string name(b->name.C_Str());
            if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos)
                throw MeshExportError(path + ": Assimp made a companion file named \"" + name + "\"");
            files.push_back({target.parent_path() / name, bytes});
        }
        // The largest first (the .obj before its .mtl, the .bin before its .gltf): a full disk then
        // fails before anything changed.
        std::stable_sort(files.begin(), files.end(),
                         [](const File& a, const File& b) { return a.bytes.size() > b.bytes.size(); });
        for (const File& f : files) write_file_atomically(f.path, f.bytes);
    } catch (const MeshExportError&) {
        throw;
    } catch (const std::runtime_error& e) {
        throw MeshExportError(e.what());
    }
}

}  // namespace pv::interchange
