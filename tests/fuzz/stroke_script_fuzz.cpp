// libFuzzer target for the stroke-script reader (parse_replay, from memory): any bytes either read
// as a script or give one ReplayError naming the place; never a crash, a hang, a sanitizer report
// or another exception. What reads holds only values in the documented ranges.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <variant>

#include "polyvox/core/finite.h"
#include "polyvox/core/json_input.h"
#include "polyvox/interchange/replay.h"

namespace {

[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "stroke script reader: %s\n", what);
    std::abort();
}

bool unit_length(const glm::quat& q) { return std::abs(glm::length(q) - 1.0f) < 1e-3f; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace pv::interchange;
    const std::string text(reinterpret_cast<const char*>(data), size);
    ReplayScript script;
    try {
        script = parse_replay(pv::parse_json(text, "fuzz.json"), "fuzz.json");
    } catch (const pv::JsonInputError& e) {  // a syntax error
        if (std::string(e.what()).rfind("fuzz.json: not JSON at line ", 0) != 0) broken(e.what());
        return 0;
    } catch (const ReplayError& e) {
        if (std::string(e.what()).rfind("fuzz.json: ", 0) != 0) broken(e.what());
        return 0;
    }
    if (script.commands.size() > kMaxScriptCommands + kMaxScriptSegments) broken("too many commands");
    if (script.sources.size() != script.commands.size()) broken("a command without its source");
    for (const Command& c : script.commands) {
        if (const auto* s = std::get_if<PaintSegment>(&c)) {
            if (!pv::finite(s->p0) || !pv::finite(s->p1) || !unit_length(s->orientation))
                broken("a bad segment");
            if (!(s->weight >= 0.0f && s->weight <= 1.0f)) broken("a weight out of range");
            if (!(s->brush.extent.x > 0.0f) || !pv::finite(s->brush.extent)) broken("a bad tip");
        } else if (const auto* l = std::get_if<CreateLayer>(&c)) {
            if (l->depth < PV_MIN_DEPTH || l->depth > PV_MAX_DEPTH || !(l->voxel_size > 0.0f) ||
                !unit_length(l->orientation))
                broken("a bad layer");
        }
    }
    return 0;
}
