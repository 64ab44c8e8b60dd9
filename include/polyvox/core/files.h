// files.h — reading what the artist hands PolyVox and writing what it makes, safely:
//   * inputs must be regular files (a FIFO or a device would block or never end), no larger than
//     the reader's limit, and are checked before they are opened for reading;
//   * outputs are written atomically (a temporary file beside the target, written, flushed,
//     fsync'd, renamed over it, the folder fsync'd): a crash, a full disk or a kill leaves the old
//     file or the new one, never half of one. A symlink is followed (the file it names is
//     replaced or, when it does not exist yet, made; the link stays), an existing file keeps its
//     mode (and, for root, its owner), a new one gets the umask's, and temporaries
//     (".NAME.tmp-N") an interrupted earlier write left beside the target are removed once
//     they are older than kStaleTemporaryAge. A FIFO, device or folder is never replaced.
// Errors are std::runtime_error naming the file: "PATH: what went wrong: the system's reason".
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace pv {

// Throws unless `path` names a regular file (following links); returns its size in bytes.
// `what` names the input in the message ("the stroke script", "the mesh").
uint64_t require_regular_file(const std::filesystem::path& path, std::string_view what);

// The whole file, refused when it is not regular or larger than `max_bytes` (the message says
// both sizes). Opened without blocking, so a FIFO swapped in after the check cannot hang it.
std::string read_input_file(const std::filesystem::path& path, std::string_view what, uint64_t max_bytes);

// Writes `bytes` to `path` atomically (see above). Throws on any failure, leaving `path` as it was.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// A temporary this old is a leftover (a write in progress is younger), removed by the next write.
inline constexpr std::chrono::minutes kStaleTemporaryAge{1};

// Checks before any work starts that `path` could be written: its name is not empty, its folder
// exists and is a folder (after following links), and it is not a folder, FIFO or device.
// Throws naming `what` ("--png").
void check_output_path(const std::filesystem::path& path, std::string_view what);

// Makes a write past the file size limit (RLIMIT_FSIZE, `ulimit -f`) fail with EFBIG, reported
// like a full disk, instead of ending the process with SIGXFSZ. write_file_atomically calls it;
// writers of streamed files (the input log) call it too. Leaves a handler already installed.
void report_file_size_limit_as_error();

}  // namespace pv
