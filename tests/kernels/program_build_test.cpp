// Kernel build failures name the file and carry the build log; programs are built once, also
// when several threads ask at once; tools built ahead by the ToolPrebuilder are not built again.
#include <chrono>
#include <thread>

#include "polyvox/yggdrasil/tool_executer.h"
#include "polyvox/yggdrasil/tool_program.h"
#include "support/test_runtime.h"

namespace pv {
namespace {

TEST(ProgramBuild, AFailingBuildNamesTheFileAndCarriesTheLog) {
    const std::string broken = "kernel void broken(global int* x) { x[0] = undeclared_name; }\n";
    try {
        test::runtime().program_from_source("kernels/tools/broken_for_test.cl", broken);
        FAIL() << "the broken kernel built";
    } catch (const BuildError& e) {
        EXPECT_EQ(e.file(), "kernels/tools/broken_for_test.cl");
        EXPECT_NE(e.log().find("undeclared_name"), std::string::npos) << e.log();
        EXPECT_NE(std::string(e.what()).find("CL_BUILD_PROGRAM_FAILURE"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("broken_for_test.cl"), std::string::npos) << e.what();
    }
}

TEST(ProgramBuild, ProgramsAreCachedPerProcess) {
    cl_program first = test::runtime().program_from_file("voxel_state.cl");
    cl_program second = test::runtime().program_from_file("voxel_state.cl");
    EXPECT_EQ(first, second);
}

TEST(ProgramBuild, ConcurrentCallersOfOneProgramBuildItOnce) {
    cl::Runtime rt = cl::Runtime::create();
    const std::string source = "kernel void twice(global int* x) { x[get_global_id(0)] += 2; }\n";
    const uint64_t before = rt.builds();
    cl_program a = nullptr, b = nullptr;
    std::thread other([&] { a = rt.program_from_source("kernels/twice_for_test.cl", source); });
    b = rt.program_from_source("kernels/twice_for_test.cl", source);
    other.join();
    EXPECT_EQ(a, b);
    EXPECT_EQ(rt.builds(), before + 1);
}

TEST(ProgramBuild, APrebuiltToolIsNotBuiltAgainWhenFirstUsed) {
    cl::Runtime rt = cl::Runtime::create();
    const std::vector<ToolInfo> tools = list_tools();
    ASSERT_GE(tools.size(), 4u);
    {
        ToolPrebuilder prebuilder(rt);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
        while (!prebuilder.done() && std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        ASSERT_TRUE(prebuilder.done());
        EXPECT_EQ(prebuilder.built(), int(tools.size()));
    }
    VoxelState state(rt, {.capacity_nodes = 4096, .heap_sets = 4, .max_svos = 1});
    ToolExecuter executer(state);
    const uint64_t before = rt.builds();
    for (const ToolInfo& tool : tools) executer.load(tool.name);
    EXPECT_EQ(rt.builds(), before) << "a tool was compiled on its first use";
}

TEST(ProgramBuild, AMissingKernelNameIsACheckedError) {
    cl_program program = test::runtime().program_from_file("voxel_state.cl");
    try {
        test::runtime().kernel(program, "no_such_kernel");
        FAIL();
    } catch (const cl::ClError& e) {
        EXPECT_EQ(e.code(), CL_INVALID_KERNEL_NAME);
        EXPECT_NE(std::string(e.what()).find("clCreateKernel(no_such_kernel)"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("CL_INVALID_KERNEL_NAME"), std::string::npos) << e.what();
    }
}

TEST(ProgramBuild, AMissingKernelFileIsAClearError) {
    EXPECT_THROW(test::runtime().program_from_file("does_not_exist.cl"), std::runtime_error);
}

}  // namespace
}  // namespace pv
