// scene_file.cpp — the .pvox format (docs/scene-format.md): compaction, checks, encode, decode.
//
// Sections:
//   1. Little-endian writer and bounds-checked reader
//   2. Compaction and the checks every reader and writer applies
//   3. Section framing: zstd + XXH3
//   4. encode_scene / decode_scene
#include "polyvox/interchange/scene_file.h"

#include "polyvox/core/finite.h"
#include "polyvox/interchange/scene_rules.h"

#include <sys/mman.h>
#include <xxhash.h>
#include <zstd.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <deque>
#include <memory>

#include "polyvox/gpu/stroke.h"

namespace pv::interchange {

static_assert(std::endian::native == std::endian::little,
              "scene files store nodes as little-endian pv_node bytes");

namespace {

constexpr size_t kFileHeaderBytes = 32;
constexpr size_t kSectionHeaderBytes = 32;
constexpr uint32_t kSectionZstd = 1u;
constexpr uint64_t kMaxTableBytes = 16u << 20;  // SETT and LAYR, raw
constexpr uint32_t kMaxLayers = 65536;
constexpr uint32_t kMaxNameBytes = 4096;
constexpr uint32_t kMaxToolBytes = 64;
constexpr uint32_t kMaxPalette = 4096;
constexpr uint32_t kLayerVisible = 1u, kLayerMirror = 2u;
constexpr int kZstdLevel = 3;
constexpr uint64_t kFirstGuessRatio = 16;  // raw bytes per stored byte the reader first makes room for

constexpr uint32_t fourcc(const char (&s)[5]) {
    return uint32_t(uint8_t(s[0])) | uint32_t(uint8_t(s[1])) << 8 | uint32_t(uint8_t(s[2])) << 16 |
           uint32_t(uint8_t(s[3])) << 24;
}
constexpr uint32_t kTagSettings = fourcc("SETT");
constexpr uint32_t kTagLayers = fourcc("LAYR");
constexpr uint32_t kTagNodes = fourcc("NODE");
constexpr uint32_t kTagEnd = fourcc("END ");

std::string tag_name(uint32_t tag) {
    std::string s;
    for (int k = 0; k < 4; ++k) {
        const char c = char((tag >> (8 * k)) & 0xFF);
        s += (c >= 32 && c < 127) ? c : '?';
    }
    return s;
}

// ---- 1. Writer and reader -------------------------------------------------------------------

struct Writer {
    std::vector<uint8_t> bytes;
    void raw(const void* p, size_t n) {
        const auto* b = static_cast<const uint8_t*>(p);
        bytes.insert(bytes.end(), b, b + n);
    }
    void u32(uint32_t v) {
        for (int k = 0; k < 4; ++k) bytes.push_back(uint8_t(v >> (8 * k)));
    }
    void u64(uint64_t v) {
        for (int k = 0; k < 8; ++k) bytes.push_back(uint8_t(v >> (8 * k)));
    }
    void f32(float v) { u32(std::bit_cast<uint32_t>(v)); }
    void vec(const float* v, int n) {
        for (int k = 0; k < n; ++k) f32(v[k]);
    }
    void str(const std::string& s) {
        u32(uint32_t(s.size()));
        raw(s.data(), s.size());
    }
};

class Reader {
public:
    Reader(std::span<const uint8_t> bytes, std::string where) : b_(bytes), where_(std::move(where)) {}
    size_t left() const { return b_.size() - pos_; }
    size_t pos() const { return pos_; }
    const uint8_t* take(size_t n, const char* what) {
        if (n > left())
            throw Fail(where_ + ": " + what + " needs " + std::to_string(n) + " bytes but only " +
                       std::to_string(left()) + " are left (truncated)");
        const uint8_t* p = b_.data() + pos_;
        pos_ += n;
        return p;
    }
    uint32_t u32(const char* what) {
        const uint8_t* p = take(4, what);
        return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
    }
    uint64_t u64(const char* what) {
        const uint8_t* p = take(8, what);
        uint64_t v = 0;
        for (int k = 7; k >= 0; --k) v = v << 8 | p[k];
        return v;
    }
    float f32(const char* what) { return std::bit_cast<float>(u32(what)); }
    void vec(float* v, int n, const char* what) {
        for (int k = 0; k < n; ++k) v[k] = f32(what);
    }
    std::string str(uint32_t max, const char* what) {
        const uint32_t n = u32(what);
        if (n > max)
            throw Fail(where_ + ": " + what + " is " + std::to_string(n) + " bytes long, more than the " +
                       std::to_string(max) + " allowed");
        const uint8_t* p = take(n, what);
        return std::string(reinterpret_cast<const char*>(p), n);
    }
    void expect_end() const {
        if (left() != 0) throw Fail(where_ + ": " + std::to_string(left()) + " unexpected bytes at its end");
    }
    const std::string& where() const { return where_; }

    // Thrown with the message only; decode_scene prefixes the file name.
    struct Fail : std::runtime_error {
        using std::runtime_error::runtime_error;
    };

private:
    std::span<const uint8_t> b_;
    size_t pos_ = 0;
    std::string where_;
};

using Fail = Reader::Fail;

}  // namespace

uint64_t SceneData::total_nodes() const {
    uint64_t n = 0;
    for (const SceneLayer& l : layers) n += l.nodes.size();
    return n;
}

// ---- 2. Compaction and checks ---------------------------------------------------------------

std::vector<pv_node> compact_svo(const VoxelStateSnapshot& s, uint32_t root, uint32_t depth,
                                 const std::string& what) {
    const size_t n = s.nodes.size();
    if (root >= n)
        throw SceneFileError(what + ": root " + std::to_string(root) + " is outside the Data Buffer");
    if (depth < PV_MIN_DEPTH || depth > PV_MAX_DEPTH)
        throw SceneFileError(what + ": depth " + std::to_string(depth) + " is outside " +
                             std::to_string(PV_MIN_DEPTH) + ".." + std::to_string(PV_MAX_DEPTH));
    std::vector<uint32_t> renumber(n, PV_NONE);
    std::vector<uint32_t> order{root};  // old indices in breadth-first order
    std::vector<uint8_t> level{0};
    renumber[root] = 0;
    for (size_t q = 0; q < order.size(); ++q) {
        const pv_node& node = s.nodes[order[q]];
        if (node.meta != PV_META_EMPTY && node.meta != PV_META_SOLID && node.meta != PV_META_MIXED)
            throw SceneFileError(what + ": node " + std::to_string(order[q]) + " in the tree has meta " +
                                 std::to_string(node.meta));
        for (uint32_t c : node.child) {
            if (c == PV_NONE) continue;
            if (c >= n)
                throw SceneFileError(what + ": node " + std::to_string(order[q]) + " has child " +
                                     std::to_string(c) + ", outside the Data Buffer");
            if (renumber[c] != PV_NONE)
                throw SceneFileError(what + ": node " + std::to_string(c) +
                                     " is reached twice (a cycle or a shared node)");
            if (level[q] >= depth)
                throw SceneFileError(what + ": node " + std::to_string(order[q]) +
                                     " at the leaf level has children");
            renumber[c] = uint32_t(order.size());
            order.push_back(c);
            level.push_back(uint8_t(level[q] + 1));
        }
    }
    std::vector<pv_node> out(order.size());
    for (size_t q = 0; q < order.size(); ++q) {
        out[q] = s.nodes[order[q]];
        for (uint32_t& c : out[q].child)
            if (c != PV_NONE) c = renumber[c];
    }
    return out;
}

std::string check_compacted(const std::vector<pv_node>& nodes, uint32_t depth) {
    if (depth < PV_MIN_DEPTH || depth > PV_MAX_DEPTH)
        return "depth " + std::to_string(depth) + " is outside " + std::to_string(PV_MIN_DEPTH) + ".." +
               std::to_string(PV_MAX_DEPTH);
    if (nodes.empty()) return "has no nodes (not even a root)";
    if (nodes.size() >= PV_NONE) return "has too many nodes";
    const uint32_t n = uint32_t(nodes.size());
    // One byte a node: 0 while no node before it refers to it, else its level + 1. A node's parent
    // is looked for only to name it in a message, so the sound case touches 1 byte per node beside
    // the nodes themselves (a 1 M-node scene: 1 MiB, not the 5 MiB of a parent array).
    std::vector<uint8_t> level(n, 0);
    level[0] = 1;
    const auto first_parent = [&](uint32_t c) {
        for (uint32_t p = 0;; ++p)
            for (uint32_t x : nodes[p].child)
                if (x == c) return p;
    };
    for (uint32_t i = 0; i < n; ++i) {
        const pv_node& node = nodes[i];
        const uint8_t here = level[i];
        if (here == 0)
            return "node " + std::to_string(i) +
                   " is not referenced by any node before it (a stray node, or out of order)";
        if (node.meta != PV_META_EMPTY && node.meta != PV_META_SOLID && node.meta != PV_META_MIXED)
            return "node " + std::to_string(i) + " has unknown meta value " + std::to_string(node.meta);
        // Most nodes are leaves: one test for eight PV_NONE children.
        const uint32_t* const c8 = node.child;
        if ((c8[0] & c8[1] & c8[2] & c8[3] & c8[4] & c8[5] & c8[6] & c8[7]) == PV_NONE) continue;
        bool has_children = false;
        for (uint32_t c : node.child) {
            if (c == PV_NONE) continue;
            has_children = true;
            if (c >= n)
                return "node " + std::to_string(i) + " has child index " + std::to_string(c) +
                       ", out of range (" + std::to_string(n) + " nodes)";
            if (c <= i)
                return "node " + std::to_string(i) + " refers back to node " + std::to_string(c) +
                       " (a cycle, or a node shared or out of order)";
            if (level[c] != 0)
                return "node " + std::to_string(c) + " is referenced twice (by nodes " +
                       std::to_string(first_parent(c)) + " and " + std::to_string(i) + ")";
            // At most depth + 2 (a leaf-level node's child, refused below), so a byte holds it.
            level[c] = uint8_t(here + 1);
        }
        if (has_children && node.meta != PV_META_MIXED)
            return "node " + std::to_string(i) + " is " + (node.meta == PV_META_SOLID ? "SOLID" : "EMPTY") +
                   " but has children";
        if (has_children && uint32_t(here - 1) >= depth)
            return "node " + std::to_string(i) + " lies at the leaf level (" + std::to_string(depth) +
                   ") but has children";
    }
    return {};
}

namespace detail {

std::string check_scene(const SceneData& scene) {
    const Brush& b = scene.brush;
    if (std::string why = rules::check_tool_name(b.tool); !why.empty()) return "the brush: " + why;
    if (!finite(b.extent)) return "the brush's extent is not three finite numbers";
    if (std::string why = rules::check_brush_extent(b.extent); !why.empty()) return "the brush: " + why;
    if (b.shape != PV_TIP_ELLIPSOID && b.shape != PV_TIP_BOX)
        return "the brush's shape " + std::to_string(b.shape) + " is unknown";
    if (!finite(b.colour) || !finite(b.params)) return "the brush's colour or parameters are not finite";
    if (scene.palette.size() > kMaxPalette)
        return "the palette has more than " + std::to_string(kMaxPalette) + " colours";
    for (const glm::vec4& c : scene.palette)
        if (!finite(c)) return "a palette colour is not finite";
    if (scene.layers.size() > kMaxLayers) return "more than " + std::to_string(kMaxLayers) + " layers";
    uint64_t total = 0;
    for (size_t i = 0; i < scene.layers.size(); ++i) {
        const SceneLayer& sl = scene.layers[i];
        const Layer& l = sl.layer;
        // The name in messages only when it is printable text (a terminal escape stays out).
        const std::string which =
            "layer " + std::to_string(i) +
            (rules::check_layer_name(l.name).empty() && l.name.size() <= 80 ? " (\"" + l.name + "\")" : "");
        for (size_t j = 0; j < i; ++j)
            if (scene.layers[j].layer.id == l.id)
                return which + " has the id " + to_string(l.id) + " of an earlier layer";
        if (std::string why = rules::check_layer_name(l.name); !why.empty()) return which + ": " + why;
        if (std::string why = rules::check_placement(l.position, l.orientation, l.voxel_size, sl.depth);
            !why.empty())
            return which + ": " + why;
        if (l.mirror && (!finite(l.mirror->point) || !finite(l.mirror->normal) ||
                         glm::dot(l.mirror->normal, l.mirror->normal) <= 0.0f))
            return which + ": the mirror plane is not finite or has a zero normal";
        const std::string tree = check_compacted(sl.nodes, sl.depth);
        if (!tree.empty()) return which + ": " + tree;
        total += sl.nodes.size();
    }
    if (total >= PV_NONE)
        return "the layers hold " + std::to_string(total) + " nodes, more than a Data Buffer can index";
    if (scene.selected && std::none_of(scene.layers.begin(), scene.layers.end(),
                                       [&](const SceneLayer& l) { return l.layer.id == *scene.selected; }))
        return "the selected layer id " + to_string(*scene.selected) + " is not a layer's id";
    return {};
}

}  // namespace detail

// ---- 3. Section framing -----------------------------------------------------------------------

namespace {

uint64_t section_checksum(const uint8_t* header24, const uint8_t* stored, size_t n) {
    return XXH3_64bits_withSeed(stored, n, XXH3_64bits(header24, 24));
}

void put_section(Writer& out, uint32_t tag, const std::vector<uint8_t>& raw, bool compress) {
    std::vector<uint8_t> stored;
    if (compress && !raw.empty()) {
        stored.resize(ZSTD_compressBound(raw.size()));
        const size_t n = ZSTD_compress(stored.data(), stored.size(), raw.data(), raw.size(), kZstdLevel);
        if (ZSTD_isError(n)) throw SceneFileError(std::string("zstd failed: ") + ZSTD_getErrorName(n));
        stored.resize(n);
    } else {
        stored = raw;
        compress = false;
    }
    Writer h;
    h.u32(tag);
    h.u32(compress ? kSectionZstd : 0u);
    h.u64(stored.size());
    h.u64(raw.size());
    h.u64(section_checksum(h.bytes.data(), stored.data(), stored.size()));
    out.raw(h.bytes.data(), h.bytes.size());
    out.raw(stored.data(), stored.size());
}

// A large buffer about to be filled front to back (a layer's nodes): 2 MiB pages (Linux's
// transparent huge pages, "madvise" mode on Debian) make the kernel's page faults and zeroing of
// it about a tenth of what 4 KiB pages cost; for 51 MB, some 40 of the 50 ms the fill took.
// Advice only: where it is refused the buffer works as before.
void advise_huge_pages(void* start, size_t bytes) {
    constexpr uintptr_t kPage = 4096;
    if (bytes < (size_t{8} << 20)) return;
    const uintptr_t first = (reinterpret_cast<uintptr_t>(start) + kPage - 1) & ~(kPage - 1);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(start) + bytes) & ~(kPage - 1);
    if (end > first) ::madvise(reinterpret_cast<void*>(first), end - first, MADV_HUGEPAGE);
}

// Reads one framed section; checks its tag, bounds, checksum and sizes before decompressing, then
// decompresses it straight into `out` (resized to the raw size in units of T), so a NODE section
// lands in the layer's node array with no second copy. `max_raw` bounds the declared raw size (it
// is checked against exactly `expect_raw` when set).
template <typename T>
void get_section_into(Reader& in, uint32_t index, uint32_t tag, uint64_t max_raw,
                      std::optional<uint64_t> expect_raw, std::vector<T>& out) {
    const std::string what = "section " + std::to_string(index) + " (" + tag_name(tag) + ")";
    if (in.left() == 0) throw Fail("the file ends before " + what + " (truncated)");
    const uint8_t* header = in.take(kSectionHeaderBytes, (what + "'s header").c_str());
    Reader h(std::span<const uint8_t>(header, kSectionHeaderBytes), what);
    const uint32_t got_tag = h.u32("tag"), flags = h.u32("flags");
    const uint64_t stored_size = h.u64("stored size"), raw_size = h.u64("raw size"),
                   checksum = h.u64("checksum");
    if (stored_size > in.left())
        throw Fail(what + " says it holds " + std::to_string(stored_size) + " bytes but only " +
                   std::to_string(in.left()) + " are left (truncated)");
    const uint8_t* stored = in.take(size_t(stored_size), what.c_str());
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION  // lets fuzzers' mutations reach what lies behind
    if (section_checksum(header, stored, size_t(stored_size)) != checksum)
        throw Fail(what + ": checksum mismatch (the file is damaged)");
#else
    (void)checksum;
#endif
    if (got_tag != tag) throw Fail(what + ": found a section tagged \"" + tag_name(got_tag) + "\" instead");
    if (flags & ~kSectionZstd) throw Fail(what + ": unknown section flags " + std::to_string(flags));
    if (raw_size > max_raw || (expect_raw && raw_size != *expect_raw))
        throw Fail(what + ": its size " + std::to_string(raw_size) + " bytes is not the " +
                   (expect_raw ? std::to_string(*expect_raw) : "at most " + std::to_string(max_raw)) +
                   " expected");
    if (raw_size % sizeof(T) != 0)
        throw Fail(what + ": its size " + std::to_string(raw_size) + " bytes is not a multiple of " +
                   std::to_string(sizeof(T)));
    const auto resize_bytes = [&](uint64_t bytes) {
        const size_t n = size_t((bytes + sizeof(T) - 1) / sizeof(T));
        if (n > out.capacity()) {
            out.reserve(n);
            advise_huge_pages(out.data() + out.size(), (out.capacity() - out.size()) * sizeof(T));
        }
        out.resize(n);
    };
    const auto into = [&] { return reinterpret_cast<uint8_t*>(out.data()); };
    if (!(flags & kSectionZstd)) {
        if (stored_size != raw_size) throw Fail(what + ": an uncompressed section whose sizes differ");
        resize_bytes(raw_size);
        if (raw_size) std::memcpy(into(), stored, size_t(raw_size));
        return;
    }
    const unsigned long long content = ZSTD_getFrameContentSize(stored, size_t(stored_size));
    if (content != raw_size)
        throw Fail(what + ": the zstd frame does not hold the declared " + std::to_string(raw_size) +
                   " bytes");
    // Streamed into a buffer that grows only as bytes come out: the declared size is a claim
    // (a 255-byte file can declare 3 GB), the output is what the frame really holds. The first
    // guess, 16 times the stored bytes, holds a painting's nodes whole (about 9 times), so the
    // buffer is usually filled once, in place, and never copied.
    std::unique_ptr<ZSTD_DCtx, size_t (*)(ZSTD_DCtx*)> dctx(ZSTD_createDCtx(), ZSTD_freeDCtx);
    if (!dctx) throw std::bad_alloc();
    ZSTD_inBuffer input{stored, size_t(stored_size), 0};
    uint64_t room =
        std::min<uint64_t>(raw_size, std::max<uint64_t>(stored_size * kFirstGuessRatio, 1u << 20));
    resize_bytes(room);
    size_t produced = 0;
    for (;;) {
        ZSTD_outBuffer output{into(), size_t(room), produced};
        const size_t r = ZSTD_decompressStream(dctx.get(), &output, &input);
        produced = output.pos;
        if (ZSTD_isError(r)) throw Fail(what + ": zstd cannot decompress it (" + ZSTD_getErrorName(r) + ")");
        if (r == 0) break;  // the frame is complete
        if (produced == room) {
            if (room == raw_size)
                throw Fail(what + ": the zstd frame holds more than the declared " +
                           std::to_string(raw_size) + " bytes");
            room = std::min<uint64_t>(raw_size, room * 2);
            resize_bytes(room);
        } else if (input.pos == input.size) {
            throw Fail(what + ": the zstd frame ends after " + std::to_string(produced) +
                       " of the declared " + std::to_string(raw_size) + " bytes (truncated or forged)");
        }
    }
    if (produced != raw_size || input.pos != input.size)
        throw Fail(what + ": the zstd frame holds " + std::to_string(produced) + " bytes, not the declared " +
                   std::to_string(raw_size));
    resize_bytes(produced);
}

std::vector<uint8_t> get_section(Reader& in, uint32_t index, uint32_t tag, uint64_t max_raw,
                                 std::optional<uint64_t> expect_raw) {
    std::vector<uint8_t> raw;
    get_section_into(in, index, tag, max_raw, expect_raw, raw);
    return raw;
}

}  // namespace

// ---- 4. encode / decode -----------------------------------------------------------------------

namespace detail {

std::vector<uint8_t> encode_scene_unchecked(const SceneData& scene) {
    Writer settings;
    const Brush& b = scene.brush;
    settings.str(b.tool);
    settings.vec(&b.extent.x, 3);
    settings.u32(b.shape);
    settings.vec(&b.colour.x, 4);
    settings.vec(&b.params.x, 4);
    settings.u32(scene.selected ? scene.selected->value : PV_NONE);
    settings.u32(uint32_t(scene.palette.size()));
    for (const glm::vec4& c : scene.palette) settings.vec(&c.x, 4);

    Writer table;
    table.u32(uint32_t(scene.layers.size()));
    for (const SceneLayer& sl : scene.layers) {
        const Layer& l = sl.layer;
        table.u32(l.id.value);
        table.str(l.name);
        table.vec(&l.position.x, 3);
        const float q[4] = {l.orientation.w, l.orientation.x, l.orientation.y, l.orientation.z};
        table.vec(q, 4);
        table.f32(l.voxel_size);
        table.u32(sl.depth);
        table.u32((l.visible ? kLayerVisible : 0u) | (l.mirror ? kLayerMirror : 0u));
        const MirrorPlane m = l.mirror.value_or(MirrorPlane{glm::vec3(0.0f), glm::vec3(0.0f)});
        table.vec(&m.point.x, 3);
        table.vec(&m.normal.x, 3);
        table.u32(uint32_t(sl.nodes.size()));
    }

    Writer out;
    out.raw(kSceneMagic, sizeof kSceneMagic);
    out.u32(kSceneFormatVersion);
    out.u32(0);  // flags
    out.u32(uint32_t(3 + scene.layers.size()));
    out.u32(0);  // reserved
    out.u64(XXH3_64bits(out.bytes.data(), 24));
    put_section(out, kTagSettings, settings.bytes, true);
    put_section(out, kTagLayers, table.bytes, true);
    for (const SceneLayer& sl : scene.layers) {
        std::vector<uint8_t> raw(sl.nodes.size() * sizeof(pv_node));
        if (!raw.empty()) std::memcpy(raw.data(), sl.nodes.data(), raw.size());
        put_section(out, kTagNodes, raw, true);
    }
    put_section(out, kTagEnd, {}, false);
    return std::move(out.bytes);
}

}  // namespace detail

std::vector<uint8_t> encode_scene(const SceneData& scene, const std::string& name) {
    const std::string wrong = detail::check_scene(scene);
    if (!wrong.empty()) throw SceneFileError(name + ": cannot save: " + wrong);
    return detail::encode_scene_unchecked(scene);
}

namespace {

SceneData decode_unchecked(std::span<const uint8_t> bytes) {
    Reader in(bytes, "the file");
    const uint8_t* header = in.take(kFileHeaderBytes, "the file header");
    if (std::memcmp(header, kSceneMagic, sizeof kSceneMagic) != 0)
        throw Fail("not a PolyVox scene file (wrong magic bytes)");
    Reader h(std::span<const uint8_t>(header + 8, kFileHeaderBytes - 8), "the file header");
    const uint32_t version = h.u32("version"), flags = h.u32("flags"), sections = h.u32("section count"),
                   reserved = h.u32("reserved");
    const uint64_t checksum = h.u64("checksum");
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
    if (XXH3_64bits(header, 24) != checksum)
        throw Fail("the file header's checksum does not match (the file is damaged)");
#else
    (void)checksum;
#endif
    if (version > kSceneFormatVersion)
        throw Fail("format version " + std::to_string(version) + " is newer than this PolyVox reads (" +
                   std::to_string(kSceneOldestVersion) + ".." + std::to_string(kSceneFormatVersion) +
                   "); update PolyVox");
    if (version < kSceneOldestVersion)
        throw Fail("format version " + std::to_string(version) + " is not a valid version");
    if (flags != 0 || reserved != 0)
        throw Fail("the header sets flags " + std::to_string(flags) + " this version does not know");

    SceneData scene;
    {
        const std::vector<uint8_t> raw = get_section(in, 0, kTagSettings, kMaxTableBytes, std::nullopt);
        Reader s(raw, "the settings section");
        Brush& b = scene.brush;
        b.tool = s.str(kMaxToolBytes, "the brush's tool");
        s.vec(&b.extent.x, 3, "the brush's extent");
        b.shape = s.u32("the brush's shape");
        s.vec(&b.colour.x, 4, "the brush's colour");
        s.vec(&b.params.x, 4, "the brush's parameters");
        const uint32_t selected = s.u32("the selected layer");
        if (selected != PV_NONE) scene.selected = LayerId{selected};
        const uint32_t colours = s.u32("the palette size");
        if (colours > kMaxPalette)
            throw Fail("the palette has " + std::to_string(colours) + " colours, more than allowed");
        scene.palette.resize(colours);
        for (glm::vec4& c : scene.palette) s.vec(&c.x, 4, "a palette colour");
        s.expect_end();
    }
    std::vector<uint64_t> node_counts;
    {
        const std::vector<uint8_t> raw = get_section(in, 1, kTagLayers, kMaxTableBytes, std::nullopt);
        Reader t(raw, "the layer table");
        const uint32_t count = t.u32("the layer count");
        if (count > kMaxLayers)
            throw Fail("the layer table has " + std::to_string(count) + " layers, more than allowed");
        if (sections != 3 + uint64_t(count))
            throw Fail("the header names " + std::to_string(sections) + " sections but " +
                       std::to_string(count) + " layers need " + std::to_string(3 + uint64_t(count)));
        for (uint32_t i = 0; i < count; ++i) {
            SceneLayer sl;
            Layer& l = sl.layer;
            l.id = LayerId{t.u32("a layer id")};
            l.name = t.str(kMaxNameBytes, "a layer name");
            t.vec(&l.position.x, 3, "a layer position");
            float q[4];
            t.vec(q, 4, "a layer orientation");
            l.orientation = glm::quat(q[0], q[1], q[2], q[3]);
            l.voxel_size = t.f32("a voxel size");
            sl.depth = t.u32("a layer depth");
            const uint32_t lf = t.u32("layer flags");
            if (lf & ~(kLayerVisible | kLayerMirror))
                throw Fail("layer " + std::to_string(i) + " has unknown flags " + std::to_string(lf));
            l.visible = (lf & kLayerVisible) != 0;
            MirrorPlane m;
            t.vec(&m.point.x, 3, "a mirror point");
            t.vec(&m.normal.x, 3, "a mirror normal");
            if (lf & kLayerMirror) l.mirror = m;
            const uint32_t nodes = t.u32("a node count");
            if (nodes == 0) throw Fail("layer " + std::to_string(i) + " has no nodes (not even a root)");
            if (sl.depth < PV_MIN_DEPTH || sl.depth > PV_MAX_DEPTH)
                throw Fail("layer " + std::to_string(i) + ": depth " + std::to_string(sl.depth) +
                           " is outside " + std::to_string(PV_MIN_DEPTH) + ".." +
                           std::to_string(PV_MAX_DEPTH));
            node_counts.push_back(nodes);
            scene.layers.push_back(std::move(sl));
        }
        t.expect_end();
    }
    uint64_t total = 0;
    for (uint64_t n : node_counts) total += n;
    if (total >= PV_NONE)
        throw Fail("the layers hold " + std::to_string(total) + " nodes, more than a Data Buffer can index");
    for (size_t i = 0; i < scene.layers.size(); ++i) {
        const uint64_t raw_bytes = node_counts[i] * sizeof(pv_node);
        get_section_into(in, uint32_t(2 + i), kTagNodes, raw_bytes, raw_bytes, scene.layers[i].nodes);
    }
    get_section(in, uint32_t(2 + scene.layers.size()), kTagEnd, 0, 0);
    in.expect_end();
    const std::string wrong = detail::check_scene(scene);
    if (!wrong.empty()) throw Fail(wrong);
    return scene;
}

}  // namespace

SceneData decode_scene(std::span<const uint8_t> bytes, const std::string& name) {
    try {
        return decode_unchecked(bytes);
    } catch (const Fail& e) {
        throw SceneFileError(name + ": " + e.what());
    } catch (const std::bad_alloc&) {
        throw SceneFileError(name + ": not enough memory to read it");
    }
}

}  // namespace pv::interchange
