// libFuzzer target for the input-timeline reader (InputTimeline::parse, from memory): any bytes
// either read as a timeline or give one std::invalid_argument naming the file; never a crash, a
// hang, a sanitizer report or another exception. What reads has increasing times within the
// documented hour, and sampling it anywhere (even far outside) is safe.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "polyvox/input/input_script.h"

namespace {

[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "input timeline reader: %s\n", what);
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace pv::input;
    const std::string text(reinterpret_cast<const char*>(data), size);
    InputTimeline timeline;
    try {
        timeline = InputTimeline::parse(text, "fuzz.json");
    } catch (const std::invalid_argument& e) {
        if (std::string(e.what()).rfind("fuzz.json: ", 0) != 0) broken(e.what());
        return 0;
    }
    const auto& keys = timeline.keys();
    if (keys.empty() || keys.size() > kMaxTimelineKeys) broken("a key count out of range");
    for (size_t i = 0; i < keys.size(); ++i) {
        if (!(keys[i].t >= 0.0 && keys[i].t <= kMaxTimelineSeconds)) broken("a time out of range");
        if (i > 0 && !(keys[i].t > keys[i - 1].t)) broken("times that do not increase");
    }
    for (const double t : {-1.0, 0.0, 0.5 * timeline.duration(), timeline.duration(), 1e300, std::nan("")}) {
        const InputFrame f = timeline.sample(t);
        if (!std::isfinite(f.head.position.x) || !std::isfinite(f.hands[0].trigger))
            broken("a sample is not finite");
    }
    return 0;
}
