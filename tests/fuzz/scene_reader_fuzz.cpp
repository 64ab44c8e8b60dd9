// libFuzzer target for the scene reader (decode_scene): any bytes either decode or give a
// SceneFileError; never a crash, a hang or a sanitizer report. What decodes must re-encode to bytes
// that decode to the same scene. Built with FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION, which skips
// the checksum comparison so that mutations reach zstd and the parsers behind it.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>

#include "polyvox/interchange/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace pv::interchange;
    SceneData scene;
    try {
        scene = decode_scene(std::span<const uint8_t>(data, size), "fuzz");
    } catch (const SceneFileError&) {
        return 0;
    }
    const std::vector<uint8_t> once = encode_scene(scene);
    const std::vector<uint8_t> twice = encode_scene(decode_scene(once, "re-encoded"));
    if (once != twice) {
        std::fprintf(stderr, "re-encoding a decoded scene is not stable\n");
        std::abort();
    }
    return 0;
}
