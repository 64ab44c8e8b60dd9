// gltf_validator.h — expect_valid_gltf(path): the Khronos glTF validator
// (tests/tools/gltf_validate.mjs, run with node) must find no error and no warning in a .glb or
// .gltf a test wrote. A missing node or validator package fails the test: scripts/setup installs
// both.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <string>

#ifndef POLYVOX_SOURCE_DIR
#error "POLYVOX_SOURCE_DIR must name the source tree (tests/CMakeLists.txt defines it)"
#endif

namespace pv::test {

inline constexpr const char* kGltfValidateScript = POLYVOX_SOURCE_DIR "/tests/tools/gltf_validate.mjs";

// The path in single quotes for the shell, its own quotes escaped.
inline std::string shell_quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// The validator's report on `path` (stdout and stderr) and its exit status (-1: it did not run).
inline int run_gltf_validator(const std::string& path, std::string& report) {
    const std::string command =
        "node " + shell_quoted(kGltfValidateScript) + " " + shell_quoted(path) + " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return -1;
    std::array<char, 4096> buffer{};
    while (size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) report.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline void expect_valid_gltf(const std::string& path) {
    std::string report;
    const int status = run_gltf_validator(path, report);
    // 127: the shell found no node; 2: the script found no validator package.
    if (status == 0) std::printf("%s", report.c_str());  // infos and hints, for the log
    EXPECT_EQ(status, 0) << "the glTF validator on " << path << " exited with " << status
                         << (status == 127 ? " (is node installed? run scripts/setup)" : "") << ":\n"
                         << report;
}

}  // namespace pv::test
