// vox_reader.cpp — the test reader of vox_reader.h, from the specification alone.
#include "vox_reader.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace pv::test {
namespace {

// A bounds-checked little-endian cursor over [at, end) of the file.
class Cursor {
public:
    Cursor(const std::vector<uint8_t>& bytes, size_t at, size_t end) : bytes_(bytes), at_(at), end_(end) {}
    size_t at() const { return at_; }
    bool done() const { return at_ == end_; }
    void need(size_t n, const char* what) const {
        if (end_ - at_ >= n) return;
        std::string message = "truncated ";
        message += what;
        fail(message);
    }
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error(".vox: " + what + " at byte " + std::to_string(at_));
    }
    uint8_t u8(const char* what) {
        need(1, what);
        return bytes_[at_++];
    }
    int32_t i32(const char* what) {
        need(4, what);
        uint32_t v = 0;
        for (int b = 0; b < 4; ++b) v |= uint32_t(bytes_[at_ + size_t(b)]) << (8 * b);
        at_ += 4;
        return int32_t(v);
    }
    std::string text(size_t n, const char* what) {
        need(n, what);
        std::string s(bytes_.begin() + long(at_), bytes_.begin() + long(at_ + n));
        at_ += n;
        return s;
    }
    // (a) STRING: int32 size, then that many bytes.
    std::string string(const char* what) {
        const int32_t n = i32(what);
        if (n < 0) fail(std::string("negative length of ") + what);
        return text(size_t(n), what);
    }
    // (b) DICT: int32 count, then key/value STRINGs.
    VoxDict dict(const char* what) {
        const int32_t n = i32(what);
        if (n < 0) fail(std::string("negative count of ") + what);
        VoxDict d;
        for (int32_t p = 0; p < n; ++p) {
            std::string key = string(what);
            d[key] = string(what);
        }
        return d;
    }

private:
    const std::vector<uint8_t>& bytes_;
    size_t at_, end_;
};

// (c) ROTATION: a row-major matrix with one ±1 per row.
using Matrix = std::array<std::array<int64_t, 3>, 3>;

Matrix rotation_of(const VoxDict& frame) {
    Matrix r{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    const auto it = frame.find("_r");
    if (it == frame.end()) return r;
    const int bits = std::atoi(it->second.c_str());
    const int first = bits & 3, second = (bits >> 2) & 3;
    if (first > 2 || second > 2 || first == second) throw std::runtime_error(".vox: bad _r " + it->second);
    const int third = 3 - first - second;
    r = Matrix{};
    r[0][size_t(first)] = (bits >> 4) & 1 ? -1 : 1;
    r[1][size_t(second)] = (bits >> 5) & 1 ? -1 : 1;
    r[2][size_t(third)] = (bits >> 6) & 1 ? -1 : 1;
    return r;
}

std::array<int64_t, 3> translation_of(const VoxDict& frame) {
    std::array<int64_t, 3> t{0, 0, 0};
    const auto it = frame.find("_t");
    if (it == frame.end()) return t;
    std::istringstream in(it->second);
    if (!(in >> t[0] >> t[1] >> t[2])) throw std::runtime_error(".vox: bad _t \"" + it->second + "\"");
    return t;
}

Matrix multiply(const Matrix& a, const Matrix& b) {
    Matrix m{};
    for (size_t r = 0; r < 3; ++r)
        for (size_t c = 0; c < 3; ++c)
            for (size_t k = 0; k < 3; ++k) m[r][c] += a[r][k] * b[k][c];
    return m;
}

std::array<int64_t, 3> rotate(const Matrix& m, const std::array<int64_t, 3>& v) {
    std::array<int64_t, 3> out{0, 0, 0};
    for (size_t r = 0; r < 3; ++r)
        for (size_t k = 0; k < 3; ++k) out[r] += m[r][k] * v[k];
    return out;
}

}  // namespace

VoxFileData read_vox(const std::vector<uint8_t>& bytes) {
    VoxFileData file;
    Cursor head(bytes, 0, bytes.size());
    if (head.text(4, "magic") != "VOX ") head.fail("no 'VOX ' magic");
    file.version = head.i32("version");
    if (head.text(4, "MAIN id") != "MAIN") head.fail("the first chunk is not MAIN");
    const int32_t main_content = head.i32("MAIN content size");
    const int32_t main_children = head.i32("MAIN children size");
    if (main_content < 0 || main_children < 0) head.fail("negative MAIN sizes");
    head.need(size_t(main_content) + size_t(main_children), "MAIN");
    const size_t children_at = head.at() + size_t(main_content);
    if (children_at + size_t(main_children) != bytes.size()) head.fail("bytes after MAIN's children");

    Cursor chunks(bytes, children_at, children_at + size_t(main_children));
    bool size_pending = false;
    while (!chunks.done()) {
        const std::string id = chunks.text(4, "chunk id");
        const int32_t n = chunks.i32("chunk content size");
        const int32_t m = chunks.i32("chunk children size");
        if (n < 0 || m < 0) chunks.fail("negative chunk size of " + id);
        chunks.need(size_t(n) + size_t(m), id.c_str());
        Cursor c(bytes, chunks.at(), chunks.at() + size_t(n));
        file.chunk_ids.push_back(id);
        if (id == "SIZE") {
            if (size_pending) c.fail("SIZE without XYZI");
            VoxModelData model;
            model.size_x = c.i32("size x");
            model.size_y = c.i32("size y");
            model.size_z = c.i32("size z");
            file.models.push_back(model);
            size_pending = true;
        } else if (id == "XYZI") {
            if (!size_pending) c.fail("XYZI without SIZE");
            const int32_t count = c.i32("voxel count");
            if (count < 0) c.fail("negative voxel count");
            c.need(size_t(count) * 4, "voxels");
            VoxModelData& model = file.models.back();
            for (int32_t v = 0; v < count; ++v) {
                VoxVoxel voxel{c.u8("x"), c.u8("y"), c.u8("z"), c.u8("index")};
                if (voxel.x >= model.size_x || voxel.y >= model.size_y || voxel.z >= model.size_z)
                    c.fail("voxel outside its model's SIZE");
                model.voxels.push_back(voxel);
            }
            size_pending = false;
        } else if (id == "RGBA") {
            // Chunk colour i (0..254) is palette index i + 1.
            for (size_t i = 0; i < 256; ++i) {
                uint32_t rgba = 0;
                for (int b = 0; b < 4; ++b) rgba |= uint32_t(c.u8("palette")) << (8 * b);
                if (i < 255) file.palette[i + 1] = rgba;
            }
            file.has_palette = true;
        } else if (id == "nTRN") {
            const int32_t node = c.i32("node id");
            VoxTransformNode t;
            t.attributes = c.dict("node attributes");
            t.child = c.i32("child id");
            t.reserved = c.i32("reserved id");
            t.layer = c.i32("layer id");
            t.frames = c.i32("frames");
            for (int32_t f = 0; f < t.frames; ++f) {
                VoxDict frame = c.dict("frame attributes");
                if (f == 0) t.frame = frame;
            }
            if (!file.transforms.emplace(node, t).second) c.fail("node id used twice");
        } else if (id == "nGRP") {
            const int32_t node = c.i32("node id");
            VoxGroupNode g;
            g.attributes = c.dict("node attributes");
            const int32_t count = c.i32("children");
            for (int32_t k = 0; k < count; ++k) g.children.push_back(c.i32("child id"));
            if (!file.groups.emplace(node, g).second) c.fail("node id used twice");
        } else if (id == "nSHP") {
            const int32_t node = c.i32("node id");
            VoxShapeNode s;
            s.attributes = c.dict("node attributes");
            const int32_t count = c.i32("models");
            for (int32_t k = 0; k < count; ++k) {
                s.models.push_back(c.i32("model id"));
                c.dict("model attributes");
            }
            if (!file.shapes.emplace(node, s).second) c.fail("node id used twice");
        } else if (id == "LAYR") {
            VoxLayerChunk l;
            l.id = c.i32("layer id");
            l.attributes = c.dict("layer attributes");
            l.reserved = c.i32("reserved id");
            file.layers.push_back(l);
        } else {
            c.text(size_t(n), "unknown chunk");
        }
        if (!c.done()) c.fail("chunk " + id + " has bytes left over");
        chunks.text(size_t(n) + size_t(m), id.c_str());
    }
    if (size_pending) chunks.fail("SIZE without XYZI at the end");
    return file;
}

std::vector<PlacedVoxel> placed_voxels(const VoxFileData& file) {
    std::vector<PlacedVoxel> out;
    struct Frame {
        Matrix rotation;
        std::array<int64_t, 3> translation;
        std::string name;
        int32_t layer;
    };
    int visited = 0;
    const int limit = int(file.transforms.size() + file.groups.size() + file.shapes.size()) + 1;
    // Depth first from the root transform; `parent` is the world transform above `node`.
    auto visit = [&](auto& self, int32_t node, const Frame& parent) -> void {
        if (++visited > limit) throw std::runtime_error(".vox: the scene graph has a cycle");
        if (const auto t = file.transforms.find(node); t != file.transforms.end()) {
            Frame here = parent;
            here.rotation = multiply(parent.rotation, rotation_of(t->second.frame));
            const std::array<int64_t, 3> moved = rotate(parent.rotation, translation_of(t->second.frame));
            for (size_t a = 0; a < 3; ++a) here.translation[a] = parent.translation[a] + moved[a];
            if (const auto name = t->second.attributes.find("_name"); name != t->second.attributes.end())
                here.name = name->second;
            here.layer = t->second.layer;
            return self(self, t->second.child, here);
        }
        if (const auto g = file.groups.find(node); g != file.groups.end()) {
            for (int32_t child : g->second.children) self(self, child, parent);
            return;
        }
        if (const auto s = file.shapes.find(node); s != file.shapes.end()) {
            for (int32_t m : s->second.models) {
                if (m < 0 || size_t(m) >= file.models.size())
                    throw std::runtime_error(".vox: shape names model " + std::to_string(m));
                const VoxModelData& model = file.models[size_t(m)];
                const std::array<int64_t, 3> pivot{model.size_x / 2, model.size_y / 2, model.size_z / 2};
                for (const VoxVoxel& v : model.voxels) {
                    const std::array<int64_t, 3> local{int64_t(v.x) - pivot[0], int64_t(v.y) - pivot[1],
                                                       int64_t(v.z) - pivot[2]};
                    const std::array<int64_t, 3> w = rotate(parent.rotation, local);
                    out.push_back({w[0] + parent.translation[0], w[1] + parent.translation[1],
                                   w[2] + parent.translation[2], v.index, m, parent.name, parent.layer});
                }
            }
            return;
        }
        throw std::runtime_error(".vox: the scene graph names node " + std::to_string(node) +
                                 ", which is missing");
    };
    visit(visit, 0, Frame{Matrix{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {0, 0, 0}, "", -1});
    return out;
}

}  // namespace pv::test
