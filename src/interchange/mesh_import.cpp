// mesh_import.cpp — reading a mesh file safely with Assimp, then voxelising it
// (mesh_import_voxeliser.cpp).
//   1. Files     — the mesh from memory, the files it names read through the same limits
//   2. Assimp    — only the format's own reader, validated, no other post-processing
//   3. Triangles — every mesh instance of the node tree, polygons as fans, counted first
//   4. Entry points
#include "polyvox/interchange/mesh_import.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <new>
#include <optional>

#include <assimp/BaseImporter.h>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>

#include "mesh_import_precheck.h"
#include "mesh_import_voxeliser.h"
#include "polyvox/core/files.h"

namespace pv::interchange {
namespace {

// ---- 1. Files -----------------------------------------------------------------------------

// Assimp's file access: the mesh itself is served from the bytes already read (and checked); any
// file it names (an OBJ's .mtl, a glTF's .bin) is read whole through read_input_file, so a FIFO
// or a huge file there is refused too, and the first such refusal is kept for the message.
// Nothing is ever opened for writing.
class MeshFiles : public Assimp::IOSystem {
public:
    MeshFiles(std::string main, std::string_view bytes, bool side_files)
        : main_(std::move(main)), bytes_(bytes), side_files_(side_files) {}

    bool Exists(const char* file) const override {
        if (file == main_) return true;
        std::error_code ec;
        return side_files_ && std::filesystem::exists(file, ec);
    }
    char getOsSeparator() const override { return '/'; }

    Assimp::IOStream* Open(const char* file, const char* mode) override {
        if (std::string_view(mode).find_first_of("wa+") != std::string_view::npos) return nullptr;
        if (file == main_)
            return new Assimp::MemoryIOStream(reinterpret_cast<const uint8_t*>(bytes_.data()), bytes_.size());
        if (!side_files_) return nullptr;
        try {
            const uint64_t left = kMaxMeshFileBytes - std::min(kMaxMeshFileBytes, side_bytes_);
            side_.push_back(
                std::make_unique<std::string>(read_input_file(file, "a file the mesh refers to", left)));
            side_bytes_ += side_.back()->size();
            return new Assimp::MemoryIOStream(reinterpret_cast<const uint8_t*>(side_.back()->data()),
                                              side_.back()->size());
        } catch (const std::exception& e) {
            if (!refused) refused = e.what();
            return nullptr;
        }
    }
    void Close(Assimp::IOStream* stream) override { delete stream; }

    std::optional<std::string> refused;

private:
    std::string main_;
    std::string_view bytes_;
    bool side_files_;
    std::vector<std::unique_ptr<std::string>> side_;
    uint64_t side_bytes_ = 0;
};

// ---- 2. Assimp ----------------------------------------------------------------------------

std::string lower_extension(const std::string& name) {
    std::string ext = std::filesystem::path(name).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// Removes every reader but the ones for `extension`, so a file is never handed to another
// format's reader by Assimp's guessing from its contents.
void keep_only_readers_for(Assimp::Importer& importer, const std::string& extension) {
    for (size_t i = importer.GetImporterCount(); i-- > 0;) {
        Assimp::BaseImporter* reader = importer.GetImporter(i);
        std::set<std::string> extensions;
        reader->GetExtensionList(extensions);
        if (extensions.count(extension.substr(1))) continue;
        importer.UnregisterLoader(reader);
        delete reader;  // UnregisterLoader hands it back
    }
}

// Assimp's error text, without library words that would mean nothing to the artist.
std::string assimp_reason(const Assimp::Importer& importer) {
    std::string reason = importer.GetErrorString();
    if (reason.find("bad_alloc") != std::string::npos) return "it needs more memory than there is";
    if (reason.empty()) return "no reason given";
    if (reason.size() > 300) reason = reason.substr(0, 300) + "...";
    return reason;
}

const aiScene* read_scene(Assimp::Importer& importer, MeshFiles* files, const std::string& name,
                          const std::string& extension) {
    importer.SetIOHandler(files);  // the importer owns it from here
    keep_only_readers_for(importer, extension);
    // Validation first (Assimp runs it before any other step): out-of-range indices and the like
    // stop here. No other post-processing: triangulation is ours (a fan, linear in a polygon's
    // size), transforms are applied as the triangles are visited, and nothing else is needed.
    const aiScene* scene = importer.ReadFile(name, aiProcess_ValidateDataStructure);
    if (files->refused) throw MeshImportError(*files->refused);
    if (!scene) throw MeshImportError("Assimp cannot read it: " + assimp_reason(importer));
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
        throw MeshImportError("Assimp read it only in part (no complete mesh)");
    if (!scene->mRootNode || scene->mNumMeshes == 0) throw MeshImportError("the file holds no mesh");
    return scene;
}

// ---- 3. Triangles -------------------------------------------------------------------------

constexpr uint64_t kMaxNodeInstances = 1u << 20;

struct Instance {
    const aiMesh* mesh;
    aiMatrix4x4 transform;
    glm::vec4 colour;  // the material's, or the default
};

uint64_t fan_triangles(const aiMesh* mesh) {
    uint64_t n = 0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
        if (mesh->mFaces[f].mNumIndices >= 3) n += mesh->mFaces[f].mNumIndices - 2;
    return n;
}

glm::vec4 finite_colour(const aiColor4D& c, const glm::vec4& fallback) {
    const glm::vec4 v(c.r, c.g, c.b, 1.0f);
    return std::isfinite(v.r) && std::isfinite(v.g) && std::isfinite(v.b) ? v : fallback;
}

class AssimpTriangles : public detail::TriangleSource {
public:
    AssimpTriangles(const aiScene* scene, const glm::vec4& default_colour) {
        std::vector<uint64_t> per_mesh(scene->mNumMeshes);
        for (unsigned m = 0; m < scene->mNumMeshes; ++m) per_mesh[m] = fan_triangles(scene->mMeshes[m]);
        // Every node with its accumulated transform, iteratively (no recursion on the file's depth).
        std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack{
            {scene->mRootNode, scene->mRootNode->mTransformation}};
        uint64_t visits = 0;
        while (!stack.empty()) {
            const auto [node, transform] = stack.back();
            stack.pop_back();
            if (++visits > kMaxNodeInstances)
                throw MeshImportError("the node tree has more than " + std::to_string(kMaxNodeInstances) +
                                      " nodes with their instances");
            for (unsigned k = 0; k < node->mNumMeshes; ++k) {
                const unsigned m = node->mMeshes[k];
                if (m >= scene->mNumMeshes)
                    throw MeshImportError("a node names mesh " + std::to_string(m) +
                                          ", which does not exist");
                triangles_ += per_mesh[m];
                if (triangles_ > kMaxImportTriangles)
                    throw MeshImportError("the mesh has more than " + std::to_string(kMaxImportTriangles) +
                                          " triangles (polygons split into fans, instances counted)");
                glm::vec4 colour = default_colour;
                const aiMesh* mesh = scene->mMeshes[m];
                if (mesh->mMaterialIndex < scene->mNumMaterials) {
                    aiColor4D diffuse;
                    if (scene->mMaterials[mesh->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) ==
                        AI_SUCCESS)
                        colour = finite_colour(diffuse, default_colour);
                }
                instances_.push_back({mesh, transform, colour});
            }
            for (unsigned c = node->mNumChildren; c-- > 0;)
                stack.push_back({node->mChildren[c], transform * node->mChildren[c]->mTransformation});
        }
    }

    void visit(const std::function<void(const detail::Triangle&)>& emit) const override {
        detail::Triangle t;
        for (const Instance& in : instances_) {
            const aiMesh* mesh = in.mesh;
            const bool coloured = mesh->HasVertexColors(0);
            const auto corner = [&](unsigned index, int slot) {
                if (index >= mesh->mNumVertices)  // validation catches this; never read past the array
                    throw MeshImportError("a face uses vertex " + std::to_string(index) + " of a mesh with " +
                                          std::to_string(mesh->mNumVertices));
                const aiVector3D p = in.transform * mesh->mVertices[index];
                t.p[slot] = {p.x, p.y, p.z};
                t.c[slot] = coloured ? finite_colour(mesh->mColors[0][index], in.colour) : in.colour;
            };
            for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
                const aiFace& face = mesh->mFaces[f];
                if (face.mNumIndices < 3) continue;  // points and lines enclose nothing
                // A fan: for even-odd filling its parity is the polygon's, convex or not.
                corner(face.mIndices[0], 0);
                for (unsigned v = 1; v + 1 < face.mNumIndices; ++v) {
                    corner(face.mIndices[v], 1);
                    corner(face.mIndices[v + 1], 2);
                    emit(t);
                }
            }
        }
    }

    uint64_t triangles() const { return triangles_; }

private:
    std::vector<Instance> instances_;
    uint64_t triangles_ = 0;
};

class VectorTriangles : public detail::TriangleSource {
public:
    VectorTriangles(const std::vector<glm::vec3>& p, const std::vector<glm::vec4>& c) : p_(p), c_(c) {}
    void visit(const std::function<void(const detail::Triangle&)>& emit) const override {
        detail::Triangle t;
        for (size_t i = 0; i + 2 < p_.size(); i += 3) {
            for (int k = 0; k < 3; ++k) {
                t.p[k] = p_[i + size_t(k)];
                t.c[k] = c_[i + size_t(k)];
            }
            emit(t);
        }
    }

private:
    const std::vector<glm::vec3>& p_;
    const std::vector<glm::vec4>& c_;
};

// ---- 4. Entry points ----------------------------------------------------------------------

void check_extension(const std::string& extension) {
    const auto& known = mesh_import_extensions();
    if (std::find(known.begin(), known.end(), extension) != known.end()) return;
    std::string list;
    for (const std::string& e : known) list += (list.empty() ? "" : ", ") + e;
    throw MeshImportError((extension.empty() ? std::string("a file without an extension") : extension) +
                          " is not a mesh format import reads (" + list + ")");
}

ImportedLayer import_bytes(std::string_view bytes, const std::string& name, bool side_files,
                           const ImportOptions& options) {
    const std::string extension = lower_extension(name);
    check_extension(extension);
    detail::precheck_mesh_bytes(bytes, extension);
    if (options.progress) options.progress("reading", 0.0);
    auto importer = std::make_unique<Assimp::Importer>();
    auto* files = new MeshFiles(name, bytes, side_files);
    const aiScene* scene = read_scene(*importer, files, name, extension);
    const AssimpTriangles triangles(scene, options.colour);
    ImportOptions named = options;
    if (named.name.empty()) named.name = std::filesystem::path(name).stem().string();
    return detail::voxelise(triangles, named, [&] { importer.reset(); });
}

// Every failure as one line naming the file.
template <typename Import>
ImportedLayer naming(const std::string& name, uint32_t depth, const Import& import) {
    try {
        return import();
    } catch (const std::bad_alloc&) {
        throw MeshImportError(name + ": out of memory while importing it at depth " + std::to_string(depth) +
                              " (a lower --depth needs less)");
    } catch (const std::exception& e) {
        const std::string what = e.what();
        // read_input_file's messages already start with the path.
        throw MeshImportError(what.rfind(name + ":", 0) == 0 ? what : name + ": " + what);
    }
}

}  // namespace

const std::vector<std::string>& mesh_import_extensions() {
    static const std::vector<std::string> known = {".obj", ".ply", ".stl", ".glb", ".gltf"};
    return known;
}

ImportedLayer voxelise_triangles(const std::vector<glm::vec3>& positions,
                                 const std::vector<glm::vec4>& colours, const ImportOptions& options) {
    if (positions.empty() || positions.size() % 3 != 0 || colours.size() != positions.size())
        throw MeshImportError("import: the mesh has no triangles");
    try {
        return detail::voxelise(VectorTriangles(positions, colours), options);
    } catch (const MeshImportError& e) {
        throw MeshImportError(std::string("import: ") + e.what());
    }
}

ImportedLayer voxelise_mesh_file(const std::string& path, const ImportOptions& options) {
    return naming(path, options.depth, [&] {
        require_regular_file(path, "the mesh");  // a FIFO or a device is no mesh, whatever its name
        check_extension(lower_extension(path));
        const std::string bytes = read_input_file(path, "the mesh", kMaxMeshFileBytes);
        return import_bytes(bytes, path, true, options);
    });
}

ImportedLayer voxelise_mesh_bytes(std::string_view bytes, const std::string& name,
                                  const ImportOptions& options) {
    return naming(name, options.depth, [&] { return import_bytes(bytes, name, false, options); });
}

}  // namespace pv::interchange
