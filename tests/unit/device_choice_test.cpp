#include <gtest/gtest.h>

#include "polyvox/cl/cl_device.h"

namespace pv::cl {
namespace {

DeviceInfo fake(const char* platform, const char* name, cl_device_type type) {
    DeviceInfo d;
    d.platform_name = platform;
    d.device_name = name;
    d.type = type;
    return d;
}

const std::vector<DeviceInfo> kMachine = {
    fake("Portable Computing Language", "pthread-AMD EPYC", CL_DEVICE_TYPE_CPU),
    fake("NVIDIA CUDA", "NVIDIA H100", CL_DEVICE_TYPE_GPU)};

TEST(DeviceChoice, PrefersAGpu) {
    const DeviceChoice c = choose_device(kMachine, "");
    EXPECT_EQ(c.device.device_name, "NVIDIA H100");
    EXPECT_NE(c.reason.find("GPU"), std::string::npos);
}

TEST(DeviceChoice, FallsBackToTheCpu) {
    const DeviceChoice c = choose_device({kMachine[0]}, "");
    EXPECT_EQ(c.device.device_name, "pthread-AMD EPYC");
    EXPECT_NE(c.reason.find("no GPU"), std::string::npos);
}

TEST(DeviceChoice, APreferenceMatchesPlatformOrDeviceCaseInsensitively) {
    EXPECT_EQ(choose_device(kMachine, "portable").device.device_name, "pthread-AMD EPYC");
    EXPECT_EQ(choose_device(kMachine, "epyc").device.device_name, "pthread-AMD EPYC");
    EXPECT_EQ(choose_device(kMachine, "h100").device.device_name, "NVIDIA H100");
}

TEST(DeviceChoice, AnUnmatchedPreferenceListsWhatExists) {
    try {
        choose_device(kMachine, "radeon");
        FAIL();
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("\"radeon\""), std::string::npos) << what;
        EXPECT_NE(what.find("NVIDIA H100"), std::string::npos) << what;
    }
}

TEST(DeviceChoice, NoDeviceAtAllSaysHowToGetOne) {
    try {
        choose_device({}, "");
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("pocl-opencl-icd"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace pv::cl
