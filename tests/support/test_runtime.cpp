#include "support/test_runtime.h"

#include <fstream>
#include <sstream>

namespace pv::test {

cl::Runtime& runtime() {
    static cl::Runtime instance = cl::Runtime::create();
    return instance;
}

std::string test_kernel_source(const std::string& name) {
    const std::string path = std::string(POLYVOX_SOURCE_DIR) + "/tests/kernels/" + name;
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

cl_program test_program(const std::string& name) {
    return runtime().program_from_source("tests/kernels/" + name, test_kernel_source(name));
}

}  // namespace pv::test
