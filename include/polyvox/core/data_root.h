// data_root.h — where PolyVox finds the files it reads at run time: kernels/, shaders/, assets/
// and the shared C headers under include/polyvox/gpu/ (the kernels and shaders include them).
#pragma once

#include <string>

namespace pv {

// The folder holding kernels/ and include/polyvox/gpu/: $POLYVOX_DATA_DIR, the binary's folder
// (and its ../share/polyvox), or the source tree this binary was built from, in that order.
// Throws std::runtime_error naming every folder tried.
std::string data_root();

// Reads a file under data_root(); the error names the path.
std::string read_data_file(const std::string& relative_path);

}  // namespace pv
