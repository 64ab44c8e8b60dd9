// libFuzzer target for the mesh importer (voxelise_mesh_bytes): any bytes either import or give a
// MeshImportError; never a crash, a hang, an unbounded allocation or a sanitizer report. The
// format is taken from the bytes (as a file's extension would give it), so the seeds in
// tests/fuzz/mesh_seeds are plain mesh files and mutations can cross from one format to another.
// Depth 5 keeps each run quick; the limits that matter for size are checked before any depth.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "polyvox/interchange/mesh_import.h"

namespace {

std::string name_for(std::string_view b) {
    if (b.substr(0, 4) == "glTF") return "fuzz.glb";
    if (b.substr(0, 3) == "ply") return "fuzz.ply";
    if (b.substr(0, 5) == "solid" || (b.size() >= 84 && b.substr(0, 80).find_first_not_of('\0') == b.npos))
        return "fuzz.stl";
    if (b.substr(0, 1) == "{") return "fuzz.gltf";
    return "fuzz.obj";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace pv::interchange;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        const ImportedLayer imported = voxelise_mesh_bytes(bytes, name_for(bytes), {.depth = 5});
        if (check_compacted(imported.layer.nodes, 5) != "") {
            std::fprintf(stderr, "the imported tree is not a sound compacted SVO\n");
            std::abort();
        }
    } catch (const MeshImportError&) {
    }
    return 0;
}
