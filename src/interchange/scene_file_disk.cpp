// scene_file_disk.cpp — saving and loading .pvox files: a save never leaves a broken file
// (temporary file in the same folder, fsync, rename over the old one, fsync the folder).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "polyvox/interchange/scene_file.h"

namespace pv::interchange {
namespace {

std::string os_error(const std::string& path, const char* what) {
    return path + ": " + what + ": " + std::strerror(errno);
}

// Closes the descriptor and removes the temporary file unless release()d.
struct TempFile {
    int fd = -1;
    std::string path;
    ~TempFile() {
        if (fd >= 0) ::close(fd);
        if (!path.empty()) ::unlink(path.c_str());
    }
};

}  // namespace

void save_scene(const std::string& path, const SceneData& scene) {
    const std::vector<uint8_t> bytes = encode_scene(scene, path);
    const std::filesystem::path target(path);
    std::filesystem::path folder = target.parent_path();
    if (folder.empty()) folder = ".";
    TempFile tmp;
    std::random_device rd;
    for (int attempt = 0; attempt < 16 && tmp.fd < 0; ++attempt) {
        const std::string candidate =
            (folder / ("." + target.filename().string() + ".tmp-" + std::to_string(rd() % 1000000u)))
                .string();
        tmp.fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
        if (tmp.fd >= 0)
            tmp.path = candidate;
        else if (errno != EEXIST)
            throw SceneFileError(os_error(path, "cannot create a temporary file beside it"));
    }
    if (tmp.fd < 0) throw SceneFileError(path + ": cannot create a temporary file beside it");
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(tmp.fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw SceneFileError(os_error(path, "writing failed"));
        done += size_t(n);
    }
    if (::fsync(tmp.fd) != 0) throw SceneFileError(os_error(path, "flushing to disk failed"));
    if (::close(tmp.fd) != 0) {
        tmp.fd = -1;
        throw SceneFileError(os_error(path, "closing failed"));
    }
    tmp.fd = -1;
    if (::rename(tmp.path.c_str(), path.c_str()) != 0)
        throw SceneFileError(os_error(path, "renaming the new file over it failed"));
    tmp.path.clear();
    // Make the rename itself durable.
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

SceneData load_scene(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw SceneFileError(os_error(path, "cannot open"));
    const std::streamoff size = in.tellg();
    if (size < 0) throw SceneFileError(os_error(path, "cannot tell its size"));
    std::vector<uint8_t> bytes(static_cast<size_t>(size));
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), size))
        throw SceneFileError(os_error(path, "reading failed"));
    return decode_scene(bytes, path);
}

}  // namespace pv::interchange
