#include "polyvox/xr/runtime_probe.h"

#include <openxr/openxr.h>

#include <cstring>
#include <exception>

#include "polyvox/xr/xr_check.h"

namespace pv::xr {
namespace {

RuntimeProbe probe_or_throw() {
    XrInstanceCreateInfo create_info{};
    create_info.type = XR_TYPE_INSTANCE_CREATE_INFO;
    std::strncpy(create_info.applicationInfo.applicationName, "PolyVox probe",
                 XR_MAX_APPLICATION_NAME_SIZE - 1);
    std::strncpy(create_info.applicationInfo.engineName, "PolyVox", XR_MAX_ENGINE_NAME_SIZE - 1);
    create_info.applicationInfo.applicationVersion = 1;
    // Ask for 1.0 exactly: every conformant runtime accepts it, newer headers would raise the floor.
    create_info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);

    RuntimeProbe probe;
    XrInstance instance = XR_NULL_HANDLE;
    const XrResult created = xrCreateInstance(&create_info, &instance);
    if (means_no_runtime(created)) {
        probe.detail = "xrCreateInstance returned " + result_name(created) + ": no OpenXR runtime is active";
        return probe;
    }
    if (XR_FAILED(created)) {
        probe.detail =
            "xrCreateInstance returned " + result_name(created) + ": the OpenXR runtime is unusable";
        return probe;
    }

    probe.present = true;
    XrInstanceProperties props{};
    props.type = XR_TYPE_INSTANCE_PROPERTIES;
    const XrResult queried = xrGetInstanceProperties(instance, &props);
    if (XR_SUCCEEDED(queried)) {
        probe.runtime_name = props.runtimeName;
        probe.runtime_version = version_text(props.runtimeVersion);
        probe.detail = "OpenXR runtime " + probe.runtime_name + " " + probe.runtime_version + " is active";
    } else {
        probe.detail =
            "an OpenXR runtime is active but xrGetInstanceProperties returned " + result_name(queried);
    }
    xrDestroyInstance(instance);
    return probe;
}

}  // namespace

RuntimeProbe probe_runtime() {
    // A broken runtime may throw from inside the loader; the probe must still answer.
    try {
        return probe_or_throw();
    } catch (const std::exception& e) {
        RuntimeProbe probe;
        probe.detail = std::string("OpenXR probe failed: ") + e.what();
        return probe;
    } catch (...) {
        RuntimeProbe probe;
        probe.detail = "OpenXR probe failed with an unknown exception";
        return probe;
    }
}

}  // namespace pv::xr
