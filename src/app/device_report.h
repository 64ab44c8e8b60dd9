// device_report.h — what `polyvox --info` prints: OpenCL devices, the choice, heap sets, OpenXR.
#pragma once

#include <ostream>
#include <string>

namespace pv::app {

struct InfoOptions {
    std::string cl_device;   // --cl-device, else POLYVOX_CL_DEVICE
    uint32_t heap_sets = 0;  // --heap-sets, 0 = derived from the device
};

// Returns the process exit code: 0 when a device was chosen, 1 when none can be used.
int print_device_report(std::ostream& out, const InfoOptions& options);

}  // namespace pv::app
