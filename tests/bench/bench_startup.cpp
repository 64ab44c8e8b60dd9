// Start-up as the artist meets it: seconds from starting `polyvox --desktop` to its first frame
// (the app's own "first frame after" line; needs a display: scripts/bench runs it under Xvfb
// when there is none), and the first stroke of each tool in a fresh process, with the tools
// compiled on the frame that first uses them (before) and built ahead by the ToolPrebuilder
// (now) — in the same run.
#include <benchmark/benchmark.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <string>
#include <thread>

#include "bench_context.h"
#include "polyvox/yggdrasil/tool_executer.h"
#include "polyvox/yggdrasil/tool_program.h"

namespace pv {
namespace {

double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// Runs the app for one frame and returns the seconds its "first frame after" line gives.
double first_frame_seconds(const std::filesystem::path& documents) {
    const std::string command = std::string("'") + POLYVOX_BINARY +
                                "' --desktop --frames 1 --autosave 0 --documents '" + documents.string() +
                                "' 2>&1";
    FILE* out = popen(command.c_str(), "r");
    if (!out) throw std::runtime_error("bench_startup: cannot run " + command);
    std::string text;
    std::array<char, 4096> buffer{};
    while (fgets(buffer.data(), int(buffer.size()), out)) text += buffer.data();
    const int status = pclose(out);
    std::smatch m;
    if (status != 0 || !std::regex_search(text, m, std::regex(R"(first frame after ([0-9.]+) s)")))
        throw std::runtime_error("bench_startup: `" + command + "` did not report a first frame:\n" + text);
    return std::stod(m[1].str());
}

void BM_StartToFirstFrame(benchmark::State& st) {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) {
        st.SkipWithError("needs a display (scripts/bench starts Xvfb when there is none)");
        return;
    }
    const std::filesystem::path documents =
        std::filesystem::temp_directory_path() / ("polyvox-bench-startup-" + std::to_string(getpid()));
    double total = 0.0, worst = 0.0;
    for (auto _ : st) {
        const double s = first_frame_seconds(documents);
        total += s;
        worst = std::max(worst, s);
    }
    std::filesystem::remove_all(documents);
    st.counters["first_frame_s"] = total / double(st.iterations());
    st.counters["worst_s"] = worst;
}
BENCHMARK(BM_StartToFirstFrame)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

// The first stroke of every tool on a fresh Runtime (nothing compiled in this process yet).
void BM_FirstStrokeOfEachTool(benchmark::State& st) {
    const bool prebuilt = st.range(0) != 0;
    double worst = 0.0, total = 0.0;
    for (auto _ : st) {
        cl::Runtime rt = cl::Runtime::create();
        VoxelState state(rt, {.capacity_nodes = 1u << 18, .max_svos = 1});
        ToolExecuter executer(state);
        const SvoId svo = state.create_svo(9);
        executer.apply(svo, "add", make_stroke(200, 200, 200, 300, 200, 200, 60));  // material to work on
        st.PauseTiming();
        if (prebuilt) {
            // As at start: the prebuilder runs while the artist looks at the first frames.
            ToolPrebuilder prebuilder(rt);
            while (!prebuilder.done()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        st.ResumeTiming();
        for (const ToolInfo& tool : list_tools()) {
            if (tool.name == "add") continue;  // used above
            const auto t = std::chrono::steady_clock::now();
            executer.apply(svo, tool.name, make_stroke(220, 200, 200, 260, 210, 200, 20));
            state.runtime().finish();
            const double ms = ms_since(t);
            total += ms;
            worst = std::max(worst, ms);
        }
    }
    st.counters["first_stroke_worst_ms"] = worst;
    st.counters["first_stroke_mean_ms"] = total / double(st.iterations() * (list_tools().size() - 1));
}
BENCHMARK(BM_FirstStrokeOfEachTool)
    ->ArgName("prebuilt")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace pv

BENCHMARK_MAIN();
