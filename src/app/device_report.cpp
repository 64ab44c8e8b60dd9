#include "device_report.h"

#include <iomanip>

#include "polyvox/cl/cl_device.h"
#include "polyvox/render/node_mirror.h"
#include "polyvox/voxel_state/voxel_state.h"
#include "polyvox/xr/runtime_probe.h"

namespace pv::app {
namespace {

std::string mebibytes(cl_ulong bytes) { return std::to_string(bytes >> 20) + " MiB"; }

}  // namespace

int print_device_report(std::ostream& out, const InfoOptions& options) {
    int exit_code = 0;
    out << "PolyVox device report\n\nOpenCL devices:\n";
    try {
        const std::vector<cl::DeviceInfo> devices = cl::list_devices();
        if (devices.empty()) out << "  (none)\n";
        for (const cl::DeviceInfo& d : devices)
            out << "  - " << d.platform_name << " / " << d.device_name << " [" << d.type_name() << ", "
                << d.compute_units << " compute units, " << mebibytes(d.global_mem_bytes) << ", "
                << d.device_version << ", " << d.c_version << (d.gl_sharing ? ", cl_khr_gl_sharing" : "")
                << "]\n";

        const std::string preference =
            options.cl_device.empty() ? cl::preference_from_environment() : options.cl_device;
        const cl::DeviceChoice choice = cl::choose_device(devices, preference);
        const uint32_t sets = options.heap_sets ? options.heap_sets : default_heap_sets(choice.device);
        out << "\nChosen: " << choice.device.platform_name << " / " << choice.device.device_name
            << ", because " << choice.reason << ".\n";
        out << "Heap sets: " << sets
            << (options.heap_sets
                    ? " (from --heap-sets)"
                    : " (" + std::to_string(choice.device.compute_units) + " compute units x " +
                          std::to_string(choice.device.is_gpu() ? kHeapSetsPerGpuUnit : kHeapSetsPerCpuUnit) +
                          " per " + choice.device.type_name() + " unit)")
            << "\n";
        out << "Data Buffer default: " << kDefaultCapacityNodes << " nodes ("
            << mebibytes(cl_ulong{kDefaultCapacityNodes} * sizeof(pv_node)) << ")\n";
        const render::DataPathChoice path = render::choose_data_path(choice.device);
        out << "Renderer data path: " << render::to_string(path.path) << " (" << path.reason << ")\n";
    } catch (const std::exception& e) {
        out << "\nNo usable OpenCL device: " << e.what() << "\n";
        exit_code = 1;
    }

    const xr::RuntimeProbe xr_probe = xr::probe_runtime();
    out << "\nOpenXR runtime: ";
    if (xr_probe.present)
        out << xr_probe.runtime_name << " " << xr_probe.runtime_version << "\n";
    else
        out << "none (" << xr_probe.detail << ")\n";
    return exit_code;
}

}  // namespace pv::app
