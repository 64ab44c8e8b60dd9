// scene_file_disk.cpp — saving and loading .pvox files: a save never leaves a broken file
// (core/files.h: temporary file in the same folder, fsync, rename over the old one, fsync the
// folder; links followed, the mode kept, stale temporaries removed).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "polyvox/core/files.h"
#include "polyvox/interchange/scene_file.h"

namespace pv::interchange {
namespace {

std::string os_error(const std::string& path, const char* what) {
    return path + ": " + what + ": " + std::strerror(errno);
}

}  // namespace

void save_scene(const std::string& path, const SceneData& scene) {
    const std::vector<uint8_t> bytes = encode_scene(scene, path);
    try {
        write_file_atomically(path, {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
    } catch (const std::runtime_error& e) {
        throw SceneFileError(e.what());
    }
}

SceneData load_scene(const std::string& path) {
    // Opened without blocking and checked to be a regular file first (a FIFO would wait forever),
    // then the magic bytes before anything else is read: a 1 GB file that is not a scene costs
    // 8 bytes, not 1 GB.
    try {
        require_regular_file(path, "the scene file");
    } catch (const std::runtime_error& e) {
        throw SceneFileError(e.what());
    }
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) throw SceneFileError(os_error(path, "cannot open"));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0) throw SceneFileError(os_error(path, "cannot tell its size"));
    if (!S_ISREG(st.st_mode)) throw SceneFileError(path + ": the scene file is not a regular file");
    const auto read_all = [&](uint8_t* into, size_t n) {
        size_t done = 0;
        while (done < n) {
            const ssize_t got = ::read(fd, into + done, n - done);
            if (got < 0 && errno == EINTR) continue;
            if (got < 0) throw SceneFileError(os_error(path, "reading failed"));
            if (got == 0) break;
            done += size_t(got);
        }
        return done;
    };
    uint8_t magic[sizeof kSceneMagic];
    const size_t got = read_all(magic, sizeof magic);
    if (got < sizeof magic || std::memcmp(magic, kSceneMagic, sizeof magic) != 0)
        throw SceneFileError(path + ": not a PolyVox scene file (" +
                             (got < sizeof magic ? std::string("too short for its magic bytes")
                                                 : std::string("wrong magic bytes")) +
                             ")");
    const uint64_t size = static_cast<uint64_t>(st.st_size);
    if (size > kMaxSceneFileBytes)
        throw SceneFileError(path + ": the file is " + std::to_string(size >> 20) +
                             " MiB; a scene file is at most " + std::to_string(kMaxSceneFileBytes >> 30) +
                             " GiB");
    std::vector<uint8_t> bytes;
    try {
        bytes.resize(size_t(size));
    } catch (const std::bad_alloc&) {
        throw SceneFileError(path + ": not enough memory to read its " + std::to_string(size >> 20) + " MiB");
    }
    std::memcpy(bytes.data(), magic, sizeof magic);
    bytes.resize(sizeof magic + read_all(bytes.data() + sizeof magic, bytes.size() - sizeof magic));
    return decode_scene(bytes, path);
}

}  // namespace pv::interchange
