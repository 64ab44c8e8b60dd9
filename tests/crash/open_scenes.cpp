// polyvox_crash_open — opens scene files (recovery files) as polyvox does, and writes each one's
// voxels as the CSV `polyvox --voxels` writes: one OpenCL runtime for all of them, so the crash test
// (crash_safety.py) does not start polyvox once a file.
//
//   polyvox_crash_open SCENE.pvox OUT.csv [SCENE.pvox OUT.csv ...]
// Exit 0 when every file opened; else 1, naming each that did not (the others are still written).
#include <fstream>
#include <iostream>

#include "polyvox/interchange/engine.h"
#include "polyvox/interchange/replay.h"
#include "polyvox/interchange/scene_io.h"

int main(int argc, char** argv) {
    if (argc < 3 || argc % 2 != 1) {
        std::cerr << "usage: polyvox_crash_open SCENE.pvox OUT.csv [SCENE.pvox OUT.csv ...]\n";
        return 2;
    }
    int failed = 0;
    try {
        pv::cl::Runtime runtime = pv::cl::Runtime::create();
        for (int i = 1; i + 1 < argc; i += 2) {
            try {
                pv::interchange::Engine engine(runtime);
                pv::interchange::open_scene_file(engine, argv[i]);
                std::ofstream out(argv[i + 1]);
                pv::interchange::write_voxels_csv(engine, out);
                if (!out) throw std::runtime_error(std::string("cannot write ") + argv[i + 1]);
                std::cout << "opened " << argv[i] << " (" << engine.layers().size() << " layers)\n";
            } catch (const std::exception& e) {
                std::cout << "FAILED to open " << argv[i] << ": " << e.what() << '\n';
                ++failed;
            }
        }
    } catch (const std::exception& e) {
        std::cerr << "polyvox_crash_open: " << e.what() << '\n';
        return 1;
    }
    return failed ? 1 : 0;
}
