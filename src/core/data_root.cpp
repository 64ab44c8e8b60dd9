#include "polyvox/core/data_root.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace pv {
namespace fs = std::filesystem;

namespace {

bool is_data_root(const fs::path& dir) {
    std::error_code ec;
    return fs::is_directory(dir / "kernels", ec) &&
           fs::is_regular_file(dir / "include/polyvox/gpu/node_layout.h", ec);
}

fs::path executable_dir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe.parent_path();
}

}  // namespace

std::string data_root() {
    std::vector<fs::path> candidates;
    if (const char* env = std::getenv("POLYVOX_DATA_DIR")) candidates.emplace_back(env);
    const fs::path exe_dir = executable_dir();
    if (!exe_dir.empty()) {
        candidates.push_back(exe_dir);
        candidates.push_back(exe_dir / "../share/polyvox");
    }
    candidates.emplace_back(POLYVOX_SOURCE_DIR);
    for (const fs::path& dir : candidates) {
        if (!is_data_root(dir)) continue;
        const std::string root = fs::weakly_canonical(dir).string();
        if (root.find(' ') != std::string::npos)
            throw std::runtime_error("PolyVox's data folder " + root +
                                     " contains a space, which OpenCL compilers cannot take in -I; move it");
        return root;
    }
    std::string tried;
    for (const fs::path& dir : candidates) tried += " " + dir.string();
    throw std::runtime_error("cannot find PolyVox's kernels/ and include/ folders; tried:" + tried +
                             " (set POLYVOX_DATA_DIR to the source tree)");
}

std::string read_data_file(const std::string& relative_path) {
    const fs::path path = fs::path(data_root()) / relative_path;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace pv
