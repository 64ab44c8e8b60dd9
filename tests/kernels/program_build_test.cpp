// Kernel build failures name the file and carry the build log; programs are built once.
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
