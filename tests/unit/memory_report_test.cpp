// The memory levels' thresholds (docs/memory.md) and the report's one-line summary.
#include <gtest/gtest.h>

#include "polyvox/yggdrasil/memory_report.h"

namespace pv {
namespace {

TEST(MemoryLevels, FollowTheFreeFraction) {
    EXPECT_EQ(classify(1000, 1000), MemoryLevel::kOk);
    EXPECT_EQ(classify(1000, 350), MemoryLevel::kOk);
    EXPECT_EQ(classify(1000, 349), MemoryLevel::kLow);
    EXPECT_EQ(classify(1000, 100), MemoryLevel::kLow);
    EXPECT_EQ(classify(1000, 99), MemoryLevel::kCritical);
    EXPECT_EQ(classify(1000, 0), MemoryLevel::kCritical);
    EXPECT_EQ(classify(0, 0), MemoryLevel::kCritical);
}

TEST(MemoryLevels, TheSummaryNamesTheLevelAndAnImbalance) {
    MemoryReport r;
    r.capacity_nodes = 1u << 20;
    r.used_nodes = 1u << 19;
    r.capacity_bytes = r.capacity_nodes * 48;
    r.used_bytes = r.used_nodes * 48;
    r.heap_sets = 4;
    r.level = MemoryLevel::kLow;
    EXPECT_NE(r.summary().find("used 24.0 MiB of 48.0 MiB (50.0 %)"), std::string::npos) << r.summary();
    EXPECT_NE(r.summary().find("low"), std::string::npos);
    EXPECT_EQ(r.summary().find("balancing"), std::string::npos);
    r.needs_balancing = true;
    EXPECT_NE(r.summary().find("needs balancing"), std::string::npos);
}

}  // namespace
}  // namespace pv
