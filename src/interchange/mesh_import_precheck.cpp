// mesh_import_precheck.cpp — see mesh_import_precheck.h.
//   1. PLY   2. STL   3. OBJ   4. glTF JSON   5. GLB   6. dispatch
#include "mesh_import_precheck.h"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "polyvox/interchange/mesh_import.h"

namespace pv::interchange::detail {
namespace {

using json = nlohmann::json;

[[noreturn]] void refuse(const std::string& what) { throw MeshImportError(what); }

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

// ---- 1. PLY -------------------------------------------------------------------------------

constexpr size_t kMaxPlyHeaderBytes = 1u << 20;

struct PlyProperty {
    std::string name;
    bool list = false;
    int count_bytes = 0;  // list: the length's type
    int item_bytes = 0;   // the value's (or each list item's) type
};

struct PlyElement {
    std::string name;
    uint64_t count = 0;
    std::vector<PlyProperty> properties;
};

int ply_type_bytes(const std::string& t) {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
        return 4;
    if (t == "double" || t == "float64") return 8;
    return 0;
}

std::vector<std::string> words(std::string_view line) {
    std::vector<std::string> out;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && is_space(line[i])) ++i;
        const size_t start = i;
        while (i < line.size() && !is_space(line[i])) ++i;
        if (i > start) out.emplace_back(line.substr(start, i - start));
    }
    return out;
}

bool parse_count(const std::string& s, uint64_t& out) {
    if (s.empty() || s.size() > 19) return false;
    out = 0;
    for (char c : s) {
        if (c < '0' || c > '9') return false;
        out = out * 10 + uint64_t(c - '0');
    }
    return true;
}

// Reads the body of a binary PLY element by element: every instance and list must be there.
void walk_binary_ply(std::string_view body, const std::vector<PlyElement>& elements, bool big_endian) {
    size_t at = 0;
    for (const PlyElement& e : elements)
        for (uint64_t n = 0; n < e.count; ++n)
            for (const PlyProperty& p : e.properties) {
                const auto short_of = [&] {
                    refuse("the PLY body ends inside element \"" + e.name + "\" " + std::to_string(n) +
                           " of " + std::to_string(e.count) + " that the header declares (truncated?)");
                };
                uint64_t items = 1;
                if (p.list) {
                    if (body.size() - at < size_t(p.count_bytes)) short_of();
                    uint64_t length = 0;
                    for (int b = 0; b < p.count_bytes; ++b) {
                        const uint8_t byte =
                            uint8_t(body[at + size_t(big_endian ? b : p.count_bytes - 1 - b)]);
                        length = length << 8 | byte;
                    }
                    if (p.count_bytes == 4 && (length >> 31)) length = UINT64_MAX;  // a negative int
                    at += size_t(p.count_bytes);
                    items = length;
                }
                if (items > (body.size() - at) / size_t(p.item_bytes)) short_of();
                at += size_t(items) * size_t(p.item_bytes);
            }
}

// The same for an ASCII body, token by token (Assimp reads one instance per line).
void walk_ascii_ply(std::string_view body, const std::vector<PlyElement>& elements) {
    size_t at = 0;
    const auto token = [&](std::string_view& out) {
        while (at < body.size() && is_space(body[at])) ++at;
        const size_t start = at;
        while (at < body.size() && !is_space(body[at])) ++at;
        out = body.substr(start, at - start);
        return !out.empty();
    };
    for (const PlyElement& e : elements)
        for (uint64_t n = 0; n < e.count; ++n)
            for (const PlyProperty& p : e.properties) {
                const auto short_of = [&] {
                    refuse("the PLY body ends inside element \"" + e.name + "\" " + std::to_string(n) +
                           " of " + std::to_string(e.count) + " that the header declares (truncated?)");
                };
                std::string_view t;
                // Every ASCII value is a number (Assimp's reader leaks what it had on anything else).
                const auto number = [&] {
                    if (!token(t)) short_of();
                    if (t.find_first_not_of("0123456789+-.eE") != std::string_view::npos ||
                        t.find_first_of("0123456789") == std::string_view::npos)
                        refuse("element \"" + e.name + "\" " + std::to_string(n) + ": property \"" + p.name +
                               "\" holds \"" + std::string(t.substr(0, 24)) + "\", not a number");
                };
                number();
                if (!p.list) continue;
                uint64_t length = 0;
                if (!parse_count(std::string(t), length))
                    refuse("element \"" + e.name + "\" " + std::to_string(n) + ": the length of list \"" +
                           p.name + "\" is \"" + std::string(t.substr(0, 24)) + "\", not a whole number");
                if (length > (body.size() - at) / 2 + 1) short_of();
                for (uint64_t k = 0; k < length; ++k) number();
            }
}

void check_ply(std::string_view bytes) {
    if (bytes.substr(0, 4) != "ply\n" && bytes.substr(0, 5) != "ply\r\n")
        refuse("a PLY file starts with the line \"ply\"");
    // Line by line up to a line that is exactly "end_header" (Assimp loops on one that is not).
    std::vector<PlyElement> elements;
    std::string format;
    size_t line_start = 0, line_number = 0, body = std::string_view::npos;
    while (body == std::string_view::npos) {
        const size_t line_end = bytes.find('\n', line_start);
        if (line_end == std::string_view::npos || line_end > kMaxPlyHeaderBytes)
            refuse("no \"end_header\" line in the first " + std::to_string(kMaxPlyHeaderBytes >> 10) +
                   " KiB");
        const std::vector<std::string> w = words(bytes.substr(line_start, line_end - line_start));
        ++line_number;
        const std::string where = "PLY header line " + std::to_string(line_number);
        line_start = line_end + 1;
        if (w.empty() || (line_number == 1 && w[0] == "ply") || w[0] == "comment" || w[0] == "obj_info")
            continue;
        if (w[0] == "end_header") {
            if (w.size() != 1) refuse(where + ": \"end_header\" must stand alone on its line");
            body = line_start;
        } else if (w[0] == "format") {
            if (w.size() < 2 ||
                (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
                refuse(where + ": the format is not ascii, binary_little_endian or binary_big_endian");
            format = w[1];
        } else if (w[0] == "element") {
            PlyElement e;
            if (w.size() != 3 || !parse_count(w[2], e.count))
                refuse(where + ": expected \"element NAME COUNT\"");
            if (e.count > UINT32_MAX)
                refuse(where + ": element \"" + w[1] + "\" has " + w[2] +
                       " instances; the most Assimp reads is " + std::to_string(UINT32_MAX));
            e.name = w[1];
            elements.push_back(std::move(e));
        } else if (w[0] == "property") {
            if (elements.empty()) refuse(where + ": a property before any element");
            PlyProperty p;
            if (w.size() == 5 && w[1] == "list") {
                p.list = true;
                p.count_bytes = ply_type_bytes(w[2]);
                p.item_bytes = ply_type_bytes(w[3]);
                p.name = w[4];
                if (p.count_bytes == 0 || p.count_bytes == 8 || p.item_bytes == 0)
                    refuse(where + ": list \"" + p.name +
                           "\" has an unknown or a floating-point length type");
            } else if (w.size() == 3) {
                p.item_bytes = ply_type_bytes(w[1]);
                p.name = w[2];
                if (p.item_bytes == 0) refuse(where + ": \"" + w[1] + "\" is not a PLY type");
            } else {
                refuse(where + ": expected \"property TYPE NAME\" or \"property list TYPE TYPE NAME\"");
            }
            elements.back().properties.push_back(p);
        } else {
            refuse(where + ": \"" + w[0].substr(0, 24) + "\" is not a PLY header keyword");
        }
    }
    if (format.empty()) refuse("the PLY header has no format line");
    for (const PlyElement& e : elements)
        if (e.properties.empty() && e.count > 0) refuse("PLY element \"" + e.name + "\" has no properties");
    const std::string_view data = bytes.substr(body);
    if (format == "ascii")
        walk_ascii_ply(data, elements);
    else
        walk_binary_ply(data, elements, format == "binary_big_endian");
}

// ---- 2. STL -------------------------------------------------------------------------------

uint32_t le32(std::string_view b, size_t at) {
    uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = v << 8 | uint8_t(b[at + size_t(k)]);
    return v;
}

void check_stl(std::string_view bytes) {
    const bool binary_size_fits = bytes.size() >= 84 && uint64_t(le32(bytes, 80)) * 50 + 84 == bytes.size();
    if (binary_size_fits || bytes.substr(0, 5) == "solid") return;  // binary as declared, or ASCII
    if (bytes.size() < 84)
        refuse("a binary STL file has an 84-byte header; this one is " + std::to_string(bytes.size()) +
               " bytes");
    refuse("the binary STL header declares " + std::to_string(le32(bytes, 80)) + " triangles (" +
           std::to_string(uint64_t(le32(bytes, 80)) * 50 + 84) + " bytes) but the file has " +
           std::to_string(bytes.size()) + " bytes");
}

// ---- 3. OBJ -------------------------------------------------------------------------------

void check_obj(std::string_view bytes) {
    const size_t nul = bytes.find('\0');
    if (nul != std::string_view::npos)
        refuse("byte " + std::to_string(nul) + " is NUL: an OBJ file is text (is it an OBJ file?)");
}

// ---- 4. glTF JSON -------------------------------------------------------------------------

constexpr int kMaxJsonNesting = 64;         // Assimp's JSON parser recurses
constexpr size_t kMaxGltfArray = 1u << 16;  // entries of any top-level array, primitives of a mesh
constexpr size_t kMaxGltfNamed = 1024;      // cameras and lights: validated against every node
constexpr size_t kMaxGltfTreeDepth = 1024;  // Assimp builds the node tree recursively

void check_nesting(std::string_view text) {
    int depth = 0;
    bool in_string = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonNesting)
                refuse("the glTF JSON nests deeper than " + std::to_string(kMaxJsonNesting) +
                       " levels at byte " + std::to_string(i));
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

// The member `key` of `obj` as a whole number in 0..max; `fallback` when absent.
uint64_t whole(const json& obj, const char* key, const std::string& where, uint64_t fallback, uint64_t max) {
    const auto it = obj.find(key);
    if (it == obj.end()) return fallback;
    if (it->is_number_unsigned() && it->get<uint64_t>() <= max) return it->get<uint64_t>();
    if (it->is_number_integer() && it->get<int64_t>() >= 0 && uint64_t(it->get<int64_t>()) <= max)
        return uint64_t(it->get<int64_t>());
    refuse(where + "/" + key + ": must be a whole number from 0 to " + std::to_string(max));
}

const json& array_of(const json& doc, const char* key, size_t max) {
    static const json empty = json::array();
    const auto it = doc.find(key);
    if (it == doc.end()) return empty;
    if (!it->is_array()) refuse(std::string("/") + key + ": must be an array");
    if (it->size() > max)
        refuse(std::string("/") + key + ": " + std::to_string(it->size()) + " entries; the limit is " +
               std::to_string(max));
    for (size_t i = 0; i < it->size(); ++i)
        if (!(*it)[i].is_object())
            refuse(std::string("/") + key + "/" + std::to_string(i) + ": must be an object");
    return *it;
}

uint64_t index_into(const json& obj, const char* key, const std::string& where, size_t size,
                    const char* what) {
    if (!obj.contains(key)) return UINT64_MAX;
    const uint64_t i = whole(obj, key, where, 0, UINT32_MAX);
    if (i >= size) refuse(where + "/" + key + ": " + what + " " + std::to_string(i) + " does not exist");
    return i;
}

uint64_t decoded_uri_bytes(const std::string& uri) {
    const size_t comma = uri.find(',');
    if (uri.rfind("data:", 0) != 0 || comma == std::string::npos) return UINT64_MAX;  // a file
    const uint64_t payload = uri.size() - comma - 1;
    return uri.substr(0, comma).find(";base64") != std::string::npos ? payload / 4 * 3 + 3 : payload;
}

void check_gltf_json(std::string_view text, uint64_t glb_bin_bytes, bool is_glb) {
    check_nesting(text);
    json doc;
    try {
        doc = json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {
        const std::string what = e.what();
        const size_t bracket = what.find("] ");
        refuse("the glTF JSON does not parse: " +
               (bracket == std::string::npos ? what : what.substr(bracket + 2)));
    }
    if (!doc.is_object()) refuse("the glTF JSON is not an object");
    const auto asset = doc.find("asset");
    if (asset == doc.end() || !asset->is_object() || !asset->contains("version") ||
        !(*asset)["version"].is_string() || (*asset)["version"].get<std::string>().rfind("2", 0) != 0)
        refuse("/asset/version: not 2.x (only glTF 2 is read)");
    for (const char* key : {"scenes", "nodes", "meshes", "accessors", "bufferViews", "buffers", "materials",
                            "textures", "images", "samplers", "skins", "animations"})
        array_of(doc, key, kMaxGltfArray);
    array_of(doc, "cameras", kMaxGltfNamed);
    if (const auto ext = doc.find("extensions"); ext != doc.end() && ext->is_object())
        if (const auto lights = ext->find("KHR_lights_punctual"); lights != ext->end() && lights->is_object())
            array_of(*lights, "lights", kMaxGltfNamed);

    // Buffers hold no more than what backs them; views lie within their buffers.
    const json& buffers = array_of(doc, "buffers", kMaxGltfArray);
    std::vector<uint64_t> buffer_bytes;
    for (size_t i = 0; i < buffers.size(); ++i) {
        const std::string where = "/buffers/" + std::to_string(i);
        const uint64_t stated = whole(buffers[i], "byteLength", where, 0, kMaxMeshFileBytes);
        uint64_t backed = kMaxMeshFileBytes;  // a file beside it: read through the size limit
        if (const auto uri = buffers[i].find("uri"); uri != buffers[i].end()) {
            if (!uri->is_string()) refuse(where + "/uri: must be a string");
            backed = decoded_uri_bytes(uri->get<std::string>());
            if (backed == UINT64_MAX) backed = kMaxMeshFileBytes;
        } else {
            backed = is_glb && i == 0 ? glb_bin_bytes : 0;
        }
        if (stated > backed)
            refuse(where + "/byteLength: " + std::to_string(stated) + " bytes, but only " +
                   std::to_string(backed) + " are there");
        buffer_bytes.push_back(stated);
    }
    const json& views = array_of(doc, "bufferViews", kMaxGltfArray);
    std::vector<uint64_t> view_bytes, view_stride;
    for (size_t i = 0; i < views.size(); ++i) {
        const std::string where = "/bufferViews/" + std::to_string(i);
        const uint64_t b = index_into(views[i], "buffer", where, buffers.size(), "buffer");
        if (b == UINT64_MAX) refuse(where + ": has no buffer");
        const uint64_t offset = whole(views[i], "byteOffset", where, 0, kMaxMeshFileBytes);
        const uint64_t length = whole(views[i], "byteLength", where, 0, kMaxMeshFileBytes);
        if (offset + length > buffer_bytes[b])
            refuse(where + ": bytes " + std::to_string(offset) + ".." + std::to_string(offset + length) +
                   " lie beyond the " + std::to_string(buffer_bytes[b]) + " bytes of buffer " +
                   std::to_string(b));
        view_bytes.push_back(length);
        view_stride.push_back(whole(views[i], "byteStride", where, 0, 252));
    }
    // Accessors read within their views.
    const json& accessors = array_of(doc, "accessors", kMaxGltfArray);
    for (size_t i = 0; i < accessors.size(); ++i) {
        const json& a = accessors[i];
        const std::string where = "/accessors/" + std::to_string(i);
        if (a.contains("sparse")) refuse(where + "/sparse: sparse accessors are not read");
        const uint64_t count = whole(a, "count", where, 0, 3 * kMaxImportTriangles);
        const uint64_t component = whole(a, "componentType", where, 0, 65535);
        const uint64_t component_bytes = component == 5120 || component == 5121   ? 1
                                         : component == 5122 || component == 5123 ? 2
                                         : component == 5125 || component == 5126 ? 4
                                                                                  : 0;
        if (component_bytes == 0)
            refuse(where + "/componentType: " + std::to_string(component) + " is not a glTF type");
        const auto type = a.find("type");
        if (type == a.end() || !type->is_string()) refuse(where + "/type: must be a string");
        const std::string t = type->get<std::string>();
        const uint64_t components = t == "SCALAR"                ? 1
                                    : t == "VEC2"                ? 2
                                    : t == "VEC3"                ? 3
                                    : t == "VEC4" || t == "MAT2" ? 4
                                    : t == "MAT3"                ? 9
                                    : t == "MAT4"                ? 16
                                                                 : 0;
        if (components == 0) refuse(where + "/type: \"" + t.substr(0, 16) + "\" is not a glTF type");
        const uint64_t view = index_into(a, "bufferView", where, views.size(), "buffer view");
        if (view == UINT64_MAX || count == 0) continue;  // zeros, at most 3 x kMaxImportTriangles of them
        const uint64_t element = component_bytes * components;
        const uint64_t stride = view_stride[view] ? view_stride[view] : element;
        const uint64_t offset = whole(a, "byteOffset", where, 0, kMaxMeshFileBytes);
        if (offset + (count - 1) * stride + element > view_bytes[view])
            refuse(where + ": " + std::to_string(count) + " elements of " + std::to_string(element) +
                   " bytes from byte " + std::to_string(offset) + " do not fit in the " +
                   std::to_string(view_bytes[view]) + " bytes of buffer view " + std::to_string(view));
    }
    // Meshes: primitives' accessors exist.
    const json& meshes = array_of(doc, "meshes", kMaxGltfArray);
    for (size_t i = 0; i < meshes.size(); ++i) {
        const std::string where = "/meshes/" + std::to_string(i);
        const auto prims = meshes[i].find("primitives");
        if (prims == meshes[i].end() || !prims->is_array()) refuse(where + "/primitives: must be an array");
        if (prims->size() > kMaxGltfArray)
            refuse(where + "/primitives: more than " + std::to_string(kMaxGltfArray) + " entries");
        for (size_t p = 0; p < prims->size(); ++p) {
            const json& prim = (*prims)[p];
            const std::string pw = where + "/primitives/" + std::to_string(p);
            if (!prim.is_object()) refuse(pw + ": must be an object");
            index_into(prim, "indices", pw, accessors.size(), "accessor");
            const auto attributes = prim.find("attributes");
            if (attributes == prim.end() || !attributes->is_object())
                refuse(pw + "/attributes: must be an object");
            for (const auto& [name, value] : attributes->items()) {
                if (!value.is_number_unsigned() || value.get<uint64_t>() >= accessors.size())
                    refuse(pw + "/attributes/" + name.substr(0, 32) + ": not an accessor's index");
            }
        }
    }
    // The node hierarchy is a forest of bounded depth: each node has one parent at most, no cycles.
    const json& nodes = array_of(doc, "nodes", kMaxGltfArray);
    std::vector<uint32_t> parent(nodes.size(), UINT32_MAX);
    for (size_t i = 0; i < nodes.size(); ++i) {
        const std::string where = "/nodes/" + std::to_string(i);
        index_into(nodes[i], "mesh", where, meshes.size(), "mesh");
        index_into(nodes[i], "camera", where, array_of(doc, "cameras", kMaxGltfNamed).size(), "camera");
        const auto children = nodes[i].find("children");
        if (children == nodes[i].end()) continue;
        if (!children->is_array()) refuse(where + "/children: must be an array");
        for (size_t c = 0; c < children->size(); ++c) {
            const json& child = (*children)[c];
            if (!child.is_number_unsigned() || child.get<uint64_t>() >= nodes.size())
                refuse(where + "/children/" + std::to_string(c) + ": not a node's index");
            const uint64_t k = child.get<uint64_t>();
            if (parent[k] != UINT32_MAX || k == i)
                refuse(where + "/children/" + std::to_string(c) + ": node " + std::to_string(k) +
                       " already has a parent (the nodes must form a tree)");
            parent[k] = uint32_t(i);
        }
    }
    std::vector<uint32_t> depth(nodes.size(), 0);  // 0: not yet known
    for (size_t i = 0; i < nodes.size(); ++i) {
        std::vector<uint32_t> chain;
        uint32_t n = uint32_t(i);
        while (n != UINT32_MAX && depth[n] == 0) {
            chain.push_back(n);
            if (chain.size() > kMaxGltfTreeDepth)
                refuse("/nodes/" + std::to_string(i) +
                       ": its ancestors form a cycle or a chain deeper than " +
                       std::to_string(kMaxGltfTreeDepth));
            n = parent[n];
        }
        uint32_t d = n == UINT32_MAX ? 0 : depth[n];
        for (size_t c = chain.size(); c-- > 0;) depth[chain[c]] = ++d;
        if (d > kMaxGltfTreeDepth)
            refuse("/nodes/" + std::to_string(i) + ": deeper than " + std::to_string(kMaxGltfTreeDepth) +
                   " levels");
    }
    const json& scenes = array_of(doc, "scenes", kMaxGltfArray);
    for (size_t s = 0; s < scenes.size(); ++s) {
        const auto roots = scenes[s].find("nodes");
        if (roots == scenes[s].end()) continue;
        if (!roots->is_array()) refuse("/scenes/" + std::to_string(s) + "/nodes: must be an array");
        for (size_t r = 0; r < roots->size(); ++r)
            if (!(*roots)[r].is_number_unsigned() || (*roots)[r].get<uint64_t>() >= nodes.size())
                refuse("/scenes/" + std::to_string(s) + "/nodes/" + std::to_string(r) +
                       ": not a node's index");
    }
    index_into(doc, "scene", "", scenes.size(), "scene");
}

// ---- 5. GLB -------------------------------------------------------------------------------

void check_glb(std::string_view bytes) {
    if (bytes.size() < 12)
        refuse("a GLB file starts with a 12-byte header; this one is " + std::to_string(bytes.size()) +
               " bytes");
    if (bytes.substr(0, 4) != "glTF") refuse("a GLB file starts with \"glTF\"");
    const uint32_t version = le32(bytes, 4), length = le32(bytes, 8);
    if (version != 2) refuse("the GLB header's version is " + std::to_string(version) + ", not 2");
    if (length > bytes.size())
        refuse("the GLB header says the file is " + std::to_string(length) + " bytes, but it has " +
               std::to_string(bytes.size()) + " (truncated?)");
    if (length < 20)
        refuse("the GLB header's length " + std::to_string(length) + " leaves no room for the JSON chunk");
    const uint32_t json_length = le32(bytes, 12), json_type = le32(bytes, 16);
    if (json_type != 0x4E4F534Au) refuse("the first GLB chunk is not JSON");
    if (json_length > length - 20)
        refuse("the GLB JSON chunk says " + std::to_string(json_length) + " bytes, but " +
               std::to_string(length - 20) + " follow it");
    uint64_t bin_bytes = 0;
    const size_t bin_at = 20 + size_t(json_length) + (4 - json_length % 4) % 4;  // chunks are 4-byte aligned
    if (bin_at + 8 <= length) {
        const uint32_t bin_length = le32(bytes, bin_at), bin_type = le32(bytes, bin_at + 4);
        if (bin_type != 0x004E4942u) refuse("the second GLB chunk is not BIN");
        if (bin_length > length - bin_at - 8)
            refuse("the GLB BIN chunk says " + std::to_string(bin_length) + " bytes, but " +
                   std::to_string(length - bin_at - 8) + " follow it");
        bin_bytes = bin_length;
    }
    check_gltf_json(bytes.substr(20, json_length), bin_bytes, true);
}

}  // namespace

// ---- 6. dispatch --------------------------------------------------------------------------

void precheck_mesh_bytes(std::string_view bytes, std::string_view extension) {
    if (bytes.empty()) refuse("the file is empty");
    if (extension == ".ply") check_ply(bytes);
    if (extension == ".stl") check_stl(bytes);
    if (extension == ".obj") check_obj(bytes);
    if (extension == ".glb") check_glb(bytes);
    if (extension == ".gltf") check_gltf_json(bytes, 0, false);
}

}  // namespace pv::interchange::detail
