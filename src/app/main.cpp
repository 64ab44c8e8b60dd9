// polyvox — the application's entry point. Until the Interchange exists, the one mode is --info.
#include <CLI/CLI.hpp>

#include <iostream>

#include "device_report.h"
#include "render_command.h"

int main(int argc, char** argv) {
    CLI::App app{"PolyVox: paint solid, coloured 3D geometry into sparse voxel octrees"};
    pv::app::InfoOptions info;
    bool show_info = false;
    app.add_flag("--info", show_info, "Print the OpenCL devices, the chosen one, the heap-set count and the OpenXR runtime");
    app.add_option("--cl-device", info.cl_device,
                   "Use the OpenCL device whose platform or device name contains this text (also POLYVOX_CL_DEVICE)");
    app.add_option("--heap-sets", info.heap_sets, "Number of heap sets (default: derived from the device)")
        ->check(CLI::PositiveNumber);
    pv::app::RenderOptions render;
    CLI::App* render_cmd = pv::app::add_render_command(app, render);
    CLI11_PARSE(app, argc, argv);

    try {
        if (render_cmd->parsed()) return pv::app::run_render_command(render);
        if (show_info) return pv::app::print_device_report(std::cout, info);
        std::cout << "PolyVox " << POLYVOX_VERSION
                  << ": painting arrives with the Interchange; for now `polyvox --info` reports the devices.\n";
        return pv::app::print_device_report(std::cout, info);
    } catch (const std::exception& e) {
        std::cerr << "polyvox: " << e.what() << '\n';
        return 1;
    }
}
