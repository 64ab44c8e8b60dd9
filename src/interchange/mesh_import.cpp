// mesh_import.cpp — reading a mesh file safely with Assimp, then voxelising it
// (mesh_import_voxeliser.cpp).
//   1. Files     — the mesh from memory, the files it names read through the same limits
//   2. Assimp    — only the format's own reader, validated, no other post-processing
//   3. Placement — units to metres, a Z-up mesh turned Y-up
//   4. Materials — base colours in sRGB, base-colour textures found and decoded
//   5. Triangles — every mesh instance of the node tree, polygons as fans, counted first
//   6. Fitting   — the mesh's size, the depth a given voxel size needs
//   7. Entry points
#include "polyvox/interchange/mesh_import.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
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
#include "mesh_import_texture.h"
#include "mesh_import_voxeliser.h"
#include "polyvox/core/files.h"
#include "polyvox/core/srgb.h"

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

    // Another file beside the mesh (a texture), read whole within the same budget; throws.
    std::string read_beside(const std::string& file, const std::string& what) {
        const uint64_t left = kMaxMeshFileBytes - std::min(kMaxMeshFileBytes, side_bytes_);
        std::string bytes = read_input_file(file, what, left);
        side_bytes_ += bytes.size();
        return bytes;
    }
    bool reads_side_files() const { return side_files_; }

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

// ---- 3. Placement -------------------------------------------------------------------------

// Mesh coordinates to PolyVox's: times the scale (metres per unit), and for a Z-up mesh a turn of
// -90 degrees about x, so +z becomes +y and +y becomes -z (a rotation, never a mirror).
struct Placement {
    double scale = 1.0;
    UpAxis up = UpAxis::kY;

    glm::vec3 operator()(double x, double y, double z) const {
        const glm::dvec3 p = up == UpAxis::kZ ? glm::dvec3(x, z, -y) : glm::dvec3(x, y, z);
        return glm::vec3(p * scale);
    }
    // A size in metres on PolyVox's axes back to the mesh's units and axes.
    glm::dvec3 mesh_size(const glm::dvec3& metres) const {
        const glm::dvec3 s = up == UpAxis::kZ ? glm::dvec3(metres.x, metres.z, metres.y) : metres;
        return s / scale;
    }
};

// ---- 4. Materials -------------------------------------------------------------------------

// What a material gives the triangles of its meshes. Voxel colours are sRGB-encoded; glTF's
// colours (baseColorFactor, COLOR_0) are linear by its specification and are encoded here, the
// other formats' colours are taken as they are (display colours).
struct Look {
    glm::vec4 colour;         // sRGB: where the mesh has no vertex colours
    glm::vec4 linear_factor;  // glTF: the base colour factor the vertex colours are multiplied by
    const detail::Texture* texture = nullptr;
    unsigned uv_channel = 0;
};

glm::vec4 finite_colour(const aiColor4D& c, const glm::vec4& fallback) {
    const glm::vec4 v(c.r, c.g, c.b, 1.0f);
    return std::isfinite(v.r) && std::isfinite(v.g) && std::isfinite(v.b) ? v : fallback;
}

glm::vec4 encode_srgb(const glm::vec4& linear) {
    return {linear_to_srgb(linear.r), linear_to_srgb(linear.g), linear_to_srgb(linear.b), 1.0f};
}

detail::TextureWrap wrap_of(aiTextureMapMode mode) {
    switch (mode) {
        case aiTextureMapMode_Clamp:
        case aiTextureMapMode_Decal:
            return detail::TextureWrap::kClamp;
        case aiTextureMapMode_Mirror:
            return detail::TextureWrap::kMirror;
        default:
            return detail::TextureWrap::kRepeat;
    }
}

// glTF URIs may be percent-encoded ("my%20wood.png").
std::string percent_decoded(const std::string& uri) {
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit((unsigned char)uri[i + 1]) &&
            std::isxdigit((unsigned char)uri[i + 2])) {
            out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

// A texture file named by the mesh, beside it: a relative path that stays in the mesh's folder
// (subfolders allowed); Windows separators are read as '/'.
std::filesystem::path texture_beside(const std::string& mesh, std::string name) {
    std::replace(name.begin(), name.end(), '\\', '/');
    const std::filesystem::path relative(name);
    if (name.empty()) throw MeshImportError("its name is empty");
    if (relative.is_absolute() || relative.has_root_name() || name.find(':') != std::string::npos)
        throw MeshImportError(
            "it is not a path relative to the mesh (a texture must be in the mesh's folder)");
    const std::filesystem::path normal = relative.lexically_normal();
    if (normal.empty() || *normal.begin() == ".." || normal == ".")
        throw MeshImportError("it leads out of the mesh's folder (a texture must be in it)");
    return std::filesystem::path(mesh).parent_path() / normal;
}

class Materials {
public:
    Materials(const aiScene* scene, MeshFiles* files, const std::string& mesh, const std::string& extension,
              const glm::vec4& default_colour)
        : scene_(scene),
          files_(files),
          mesh_(mesh),
          gltf_(extension == ".glb" || extension == ".gltf"),
          default_(default_colour),
          looks_(scene->mNumMaterials) {}

    bool linear_colours() const { return gltf_; }
    uint32_t textures() const { return uint32_t(textures_.size()); }

    // The look of material `index` (made once), or the default one for an index out of range.
    const Look& look(unsigned index) {
        if (index >= looks_.size()) {
            fallback_ = {default_, glm::vec4(1.0f), nullptr, 0};
            return fallback_;
        }
        if (!looks_[index]) looks_[index] = make_look(*scene_->mMaterials[index]);
        return *looks_[index];
    }

private:
    Look make_look(const aiMaterial& material) {
        Look look{default_, glm::vec4(1.0f), nullptr, 0};
        aiColor4D diffuse;
        const bool has_colour = material.Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS;
        if (gltf_ && has_colour) {
            look.linear_factor = finite_colour(diffuse, glm::vec4(1.0f));
            look.colour = encode_srgb(look.linear_factor);
        } else if (has_colour) {
            look.colour = finite_colour(diffuse, default_);
        }
        const std::string name = material.GetName().C_Str();
        for (const aiTextureType type : {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}) {
            if (material.GetTextureCount(type) == 0) continue;
            aiString path;
            aiTextureMapping mapping = aiTextureMapping_UV;
            unsigned uv = 0;
            aiTextureMapMode modes[3] = {aiTextureMapMode_Wrap, aiTextureMapMode_Wrap, aiTextureMapMode_Wrap};
            if (material.GetTexture(type, 0, &path, &mapping, &uv, nullptr, nullptr, modes) != AI_SUCCESS)
                continue;
            if (mapping != aiTextureMapping_UV || uv >= AI_MAX_NUMBER_OF_TEXTURECOORDS) break;
            const std::string what =
                "material \"" + name + "\": its base-colour texture \"" + path.C_Str() + "\"";
            look.texture = texture(path.C_Str(), what, wrap_of(modes[0]), wrap_of(modes[1]));
            look.uv_channel = uv;
            // OBJ's Kd beside a map_Kd is mostly an exporter's placeholder (Assimp's default is
            // 0.6 grey): the texture alone gives the colour. glTF multiplies by its factor.
            if (look.texture && !gltf_) look.colour = glm::vec4(1.0f);
            break;
        }
        return look;
    }

    // The texture named `path`, decoded once; null for a file beside the mesh when only bytes
    // were given (voxelise_mesh_bytes). Throws MeshImportError starting with `what`.
    const detail::Texture* texture(const std::string& path, const std::string& what, detail::TextureWrap u,
                                   detail::TextureWrap v) {
        std::string key = path;
        if (!path.empty() && path[0] != '*') {
            if (!files_->reads_side_files()) return nullptr;
            try {
                key = texture_beside(mesh_, gltf_ ? percent_decoded(path) : path).string();
            } catch (const MeshImportError& e) {
                throw MeshImportError(what + ": " + e.what());
            }
        }
        auto& slot = textures_[key];
        if (!slot) {  // one image under two samplers: the first material's wrap modes are kept
            slot = std::make_unique<detail::Texture>(load(path, key, what));
            slot->wrap_u = u;
            slot->wrap_v = v;
            pixels_ += uint64_t(slot->width) * slot->height;
        }
        return slot.get();
    }

    detail::Texture load(const std::string& path, const std::string& file, const std::string& what) {
        const uint64_t left = kMaxImportTexturePixels - std::min(kMaxImportTexturePixels, pixels_);
        if (path[0] != '*') {
            std::string bytes;
            try {
                bytes = files_->read_beside(file, "the texture file");
            } catch (const std::exception& e) {
                throw MeshImportError(what + ": " + e.what());
            }
            return detail::decode_texture(bytes, what, left);
        }
        // Embedded ("*N"): compressed bytes (a GLB's image), or BGRA texels when mHeight > 0.
        const std::string digits = path.substr(1);
        if (digits.empty() || digits.size() > 9 ||
            digits.find_first_not_of("0123456789") != std::string::npos ||
            std::stoul(digits) >= scene_->mNumTextures)
            throw MeshImportError(what + ": the file embeds " + std::to_string(scene_->mNumTextures) +
                                  " textures and has no such one");
        const aiTexture& t = *scene_->mTextures[std::stoul(digits)];
        if (!t.pcData) throw MeshImportError(what + ": the embedded texture has no data");
        if (t.mHeight == 0)
            return detail::decode_texture(std::string_view(reinterpret_cast<const char*>(t.pcData), t.mWidth),
                                          what, left);
        const uint64_t pixels = uint64_t(t.mWidth) * t.mHeight;
        if (pixels > kMaxTexturePixels || pixels > left)
            throw MeshImportError(what + ": it is " + std::to_string(t.mWidth) + " x " +
                                  std::to_string(t.mHeight) + " pixels, beyond the limit (" +
                                  std::to_string(kMaxTexturePixels) + ")");
        return detail::texture_from_bgra8(reinterpret_cast<const uint8_t*>(t.pcData), t.mWidth, t.mHeight);
    }

    const aiScene* scene_;
    MeshFiles* files_;
    std::string mesh_;
    bool gltf_;
    glm::vec4 default_;
    std::vector<std::optional<Look>> looks_;
    Look fallback_;
    std::map<std::string, std::unique_ptr<detail::Texture>> textures_;
    uint64_t pixels_ = 0;
};

// ---- 5. Triangles -------------------------------------------------------------------------

constexpr uint64_t kMaxNodeInstances = 1u << 20;

struct Instance {
    const aiMesh* mesh;
    aiMatrix4x4 transform;
    Look look;
};

uint64_t fan_triangles(const aiMesh* mesh) {
    uint64_t n = 0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
        if (mesh->mFaces[f].mNumIndices >= 3) n += mesh->mFaces[f].mNumIndices - 2;
    return n;
}

class AssimpTriangles : public detail::TriangleSource {
public:
    AssimpTriangles(const aiScene* scene, Materials& materials, const Placement& placement)
        : placement_(placement), linear_(materials.linear_colours()) {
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
                const aiMesh* mesh = scene->mMeshes[m];
                instances_.push_back({mesh, transform, materials.look(mesh->mMaterialIndex)});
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
            const aiVector3D* uvs = in.look.texture ? mesh->mTextureCoords[in.look.uv_channel] : nullptr;
            t.texture = uvs ? in.look.texture : nullptr;  // without coordinates, the base colour alone
            const auto corner = [&](unsigned index, int slot) {
                if (index >= mesh->mNumVertices)  // validation catches this; never read past the array
                    throw MeshImportError("a face uses vertex " + std::to_string(index) + " of a mesh with " +
                                          std::to_string(mesh->mNumVertices));
                const aiVector3D p = in.transform * mesh->mVertices[index];
                t.p[slot] = placement_(p.x, p.y, p.z);
                if (!coloured)
                    t.c[slot] = in.look.colour;
                else if (linear_)
                    t.c[slot] = encode_srgb(in.look.linear_factor *
                                            finite_colour(mesh->mColors[0][index], glm::vec4(1.0f)));
                else
                    t.c[slot] = finite_colour(mesh->mColors[0][index], in.look.colour);
                if (uvs) t.uv[slot] = {uvs[index].x, uvs[index].y};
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
    Placement placement_;
    bool linear_;
    std::vector<Instance> instances_;
    uint64_t triangles_ = 0;
};

class VectorTriangles : public detail::TriangleSource {
public:
    VectorTriangles(const std::vector<glm::vec3>& p, const std::vector<glm::vec4>& c,
                    const Placement& placement)
        : p_(p), c_(c), placement_(placement) {}
    void visit(const std::function<void(const detail::Triangle&)>& emit) const override {
        detail::Triangle t;
        for (size_t i = 0; i + 2 < p_.size(); i += 3) {
            for (int k = 0; k < 3; ++k) {
                const glm::vec3& p = p_[i + size_t(k)];
                t.p[k] = placement_(p.x, p.y, p.z);
                t.c[k] = c_[i + size_t(k)];
            }
            emit(t);
        }
    }

private:
    const std::vector<glm::vec3>& p_;
    const std::vector<glm::vec4>& c_;
    Placement placement_;
};

// ---- 6. Fitting ---------------------------------------------------------------------------

std::string millimetres(double metres) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g mm", metres * 1000.0);
    return text;
}

Placement placement_of(const ImportOptions& options) {
    if (!std::isfinite(options.scale) || options.scale < kMinImportScale ||
        options.scale > 1.0 / kMinImportScale)
        throw MeshImportError("the scale " + std::to_string(options.scale) + " is outside " +
                              std::to_string(kMinImportScale) + ".." + std::to_string(1.0 / kMinImportScale));
    if (!std::isfinite(options.voxel_size) || options.voxel_size < 0.0)
        throw MeshImportError("the voxel size must be a positive number of metres");
    return {options.scale, options.up};
}

// Voxelises `source`: its size measured first (the same floats the voxeliser sees), the depth
// chosen when the voxel size is given, then the voxeliser (mesh_import_voxeliser.cpp).
ImportedLayer fit_and_voxelise(const detail::TriangleSource& source, const Placement& placement,
                               ImportOptions options, const std::function<void()>& release = {}) {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    source.visit([&](const detail::Triangle& t) {
        for (const glm::vec3& p : t.p)
            if (std::isfinite(p.x) && std::isfinite(p.y) &&
                std::isfinite(p.z)) {  // the voxeliser refuses NaN
                lo = glm::min(lo, glm::dvec3(p));
                hi = glm::max(hi, glm::dvec3(p));
            }
    });
    const glm::dvec3 size = hi.x >= lo.x ? hi - lo : glm::dvec3(0.0);
    const double longest = std::max({size.x, size.y, size.z});
    if (options.voxel_size > 0.0 && longest > 0.0) {
        const double across = longest / options.voxel_size;
        options.depth = kMinImportDepth;
        while (options.depth <= kMaxImportDepth && across > double((1u << options.depth) - 2))
            ++options.depth;
        if (options.depth > kMaxImportDepth) {
            char text[256];
            std::snprintf(text, sizeof text,
                          "at a voxel of %s the mesh (%.4g m across) is %.0f voxels across; depth %u holds "
                          "%u: use --voxel-size %s or more",
                          millimetres(options.voxel_size).c_str(), longest, std::ceil(across),
                          kMaxImportDepth, (1u << kMaxImportDepth) - 2,
                          millimetres(longest / double((1u << kMaxImportDepth) - 2) * 1.001).c_str());
            throw MeshImportError(text);
        }
    }
    ImportedLayer out = detail::voxelise(source, options, release);
    out.size = size;
    out.mesh_size = placement.mesh_size(size);
    return out;
}

// ---- 7. Entry points ----------------------------------------------------------------------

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
    const Placement placement = placement_of(options);
    Materials materials(scene, files, name, extension, options.colour);
    const AssimpTriangles triangles(scene, materials, placement);
    ImportOptions named = options;
    if (named.name.empty()) named.name = std::filesystem::path(name).stem().string();
    ImportedLayer out = fit_and_voxelise(triangles, placement, named, [&] { importer.reset(); });
    out.textures = materials.textures();
    return out;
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

std::optional<double> metres_per_unit(std::string_view unit) {
    if (unit == "mm") return 0.001;
    if (unit == "cm") return 0.01;
    if (unit == "m") return 1.0;
    if (unit == "in") return 0.0254;
    return std::nullopt;
}

std::string default_mesh_unit(const std::string& path) {
    return lower_extension(path) == ".stl" ? "mm" : "m";
}

const std::vector<std::string>& mesh_import_extensions() {
    static const std::vector<std::string> known = {".obj", ".ply", ".stl", ".glb", ".gltf"};
    return known;
}

ImportedLayer voxelise_triangles(const std::vector<glm::vec3>& positions,
                                 const std::vector<glm::vec4>& colours, const ImportOptions& options) {
    if (positions.empty() || positions.size() % 3 != 0 || colours.size() != positions.size())
        throw MeshImportError("import: the mesh has no triangles");
    try {
        const Placement placement = placement_of(options);
        return fit_and_voxelise(VectorTriangles(positions, colours, placement), placement, options);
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
