#pragma once

#include <string>

namespace pv::xr {

struct RuntimeProbe {
    bool present = false;
    std::string runtime_name;
    std::string runtime_version;  // "major.minor.patch"
    std::string detail;           // human-readable; on failure names the XrResult
};

// Creates and destroys a bare XrInstance (no graphics extension) to learn whether an OpenXR runtime
// is active. A missing runtime is a normal answer (present == false), never an exception.
RuntimeProbe probe_runtime();

}  // namespace pv::xr
