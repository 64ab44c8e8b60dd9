#include "polyvox/xr/runtime_probe.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

namespace {

// Points the loader at a runtime manifest that does not exist, which looks like a machine with no
// OpenXR runtime whatever is installed where the test runs; restores the caller's value afterwards.
class NoRuntimeEnv {
public:
    NoRuntimeEnv() {
        if (const char* old = std::getenv("XR_RUNTIME_JSON")) old_ = old;
        setenv("XR_RUNTIME_JSON", "/nonexistent/polyvox/no_such_runtime.json", 1);
    }
    ~NoRuntimeEnv() {
        if (old_) {
            setenv("XR_RUNTIME_JSON", old_->c_str(), 1);
        } else {
            unsetenv("XR_RUNTIME_JSON");
        }
    }

private:
    std::optional<std::string> old_;
};

TEST(RuntimeProbe, MissingRuntimeIsANormalAnswer) {
    NoRuntimeEnv env;
    const pv::xr::RuntimeProbe probe = pv::xr::probe_runtime();

    EXPECT_FALSE(probe.present);
    EXPECT_TRUE(probe.runtime_name.empty());
    EXPECT_NE(probe.detail.find("xrCreateInstance returned XR_ERROR_"), std::string::npos) << probe.detail;
    EXPECT_NE(probe.detail.find("no OpenXR runtime is active"), std::string::npos) << probe.detail;
}

TEST(RuntimeProbe, ProbingTwiceIsSafe) {
    NoRuntimeEnv env;
    const auto first = pv::xr::probe_runtime();
    const auto second = pv::xr::probe_runtime();
    EXPECT_EQ(first.present, second.present);
    EXPECT_EQ(first.detail, second.detail);
}

}  // namespace
