// files.cpp — see files.h. POSIX calls, because the C++ streams cannot fsync, open without
// blocking or keep a file's mode.
#include "polyvox/core/files.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <random>
#include <stdexcept>
#include <system_error>

namespace pv {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, std::string_view what) {
    throw std::runtime_error(path.string() + ": " + std::string(what));
}

[[noreturn]] void fail_errno(const std::filesystem::path& path, std::string_view what) {
    const int e = errno;
    throw std::runtime_error(path.string() + ": " + std::string(what) + ": " + std::strerror(e));
}

const char* kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

void check_regular(const std::filesystem::path& path, std::string_view what, const struct stat& st) {
    if (!S_ISREG(st.st_mode))
        fail(path, std::string(what) + " is " + kind_of(st.st_mode) + ", not a regular file");
}

// Closes the descriptor and removes the temporary file unless released.
struct TempFile {
    int fd = -1;
    std::string path;
    ~TempFile() {
        if (fd >= 0) ::close(fd);
        if (!path.empty()) ::unlink(path.c_str());
    }
};

std::string temp_prefix(const std::filesystem::path& target) {
    return "." + target.filename().string() + ".tmp-";
}

// The file a write to `path` replaces: symbolic links followed one by one (a link to a file that
// does not exist yet names the file to create, as `cmd > link` would), so the link itself stays.
std::filesystem::path follow_links(const std::filesystem::path& path) {
    std::filesystem::path target = path;
    for (int hops = 0;; ++hops) {
        struct stat st {};
        if (::lstat(target.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return target;
        if (hops == 40) fail(path, "too many levels of symbolic links");
        std::error_code ec;
        const std::filesystem::path next = std::filesystem::read_symlink(target, ec);
        if (ec) fail(path, "cannot follow the symbolic link " + target.string() + ": " + ec.message());
        target = next.is_absolute() ? next : target.parent_path() / next;
    }
}

std::filesystem::path folder_of(const std::filesystem::path& file) {
    const std::filesystem::path folder = file.parent_path();
    return folder.empty() ? std::filesystem::path(".") : folder;
}

// Leftovers of writes to this target that were interrupted (a kill between create and rename).
// Only ours: the ".NAME.tmp-" prefix this file makes, regular files, older than a minute (a
// write in progress in another PolyVox is younger).
void remove_stale_temporaries(const std::filesystem::path& folder, const std::filesystem::path& target) {
    std::error_code ec;
    const std::string prefix = temp_prefix(target);
    const auto now = std::filesystem::file_time_type::clock::now();
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        std::error_code entry_ec;
        if (name.rfind(prefix, 0) != 0 || !it->is_regular_file(entry_ec) || it->is_symlink(entry_ec))
            continue;
        const auto written = it->last_write_time(entry_ec);
        if (!entry_ec && now - written > kStaleTemporaryAge) std::filesystem::remove(it->path(), entry_ec);
    }
}

}  // namespace

void report_file_size_limit_as_error() {
    // SIGXFSZ's default action ends the process; ignored, the write fails with EFBIG instead and
    // is reported like a full disk. A handler someone installed is left alone.
    struct sigaction current {};
    if (::sigaction(SIGXFSZ, nullptr, &current) == 0 && current.sa_handler == SIG_DFL)
        ::signal(SIGXFSZ, SIG_IGN);
}

uint64_t require_regular_file(const std::filesystem::path& path, std::string_view what) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) fail_errno(path, "cannot open " + std::string(what));
    check_regular(path, what, st);
    return static_cast<uint64_t>(st.st_size);
}

std::string read_input_file(const std::filesystem::path& path, std::string_view what, uint64_t max_bytes) {
    require_regular_file(path, what);
    // O_NONBLOCK: should the path have become a FIFO since the check, open does not wait.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) fail_errno(path, "cannot open " + std::string(what));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0) fail_errno(path, "cannot read " + std::string(what));
    check_regular(path, what, st);
    const uint64_t size = static_cast<uint64_t>(st.st_size);
    if (size > max_bytes)
        fail(path, std::string(what) + " is " + std::to_string(size) + " bytes; the limit is " +
                       std::to_string(max_bytes) + " bytes");
    std::string bytes(size, '\0');
    size_t done = 0;
    while (done < size) {
        const ssize_t n = ::read(fd, bytes.data() + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) fail_errno(path, "reading " + std::string(what) + " failed");
        if (n == 0) break;  // shrank while read: what is there
        done += size_t(n);
    }
    bytes.resize(done);
    return bytes;
}

void check_output_path(const std::filesystem::path& path, std::string_view what) {
    if (path.empty()) throw std::runtime_error(std::string(what) + ": the file name is empty");
    const std::filesystem::path target = follow_links(path);
    struct stat st {};
    if (::stat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
        fail(path, std::string(what) + " names " + kind_of(st.st_mode) + ", not a file it could write");
    const std::filesystem::path folder = folder_of(target);
    if (::stat(folder.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        fail(path, std::string(what) + ": the folder " + folder.string() + " does not exist");
    if (::access(folder.c_str(), W_OK) != 0)
        fail_errno(path, std::string(what) + ": cannot write in " + folder.string());
}

void write_file_atomically(const std::filesystem::path& requested, std::string_view bytes) {
    if (requested.empty()) throw std::runtime_error("the output file name is empty");
    report_file_size_limit_as_error();
    const std::filesystem::path target = follow_links(requested);
    const std::filesystem::path folder = folder_of(target);
    struct stat existing {};
    const bool exists = ::stat(target.c_str(), &existing) == 0;
    // Renaming over a folder fails anyway; over a FIFO or a device it would replace what the
    // user made there with a plain file.
    if (exists && !S_ISREG(existing.st_mode))
        fail(requested, std::string("is ") + kind_of(existing.st_mode) + ", not a file it could replace");
    remove_stale_temporaries(folder, target);

    TempFile tmp;
    std::random_device rd;
    for (int attempt = 0; attempt < 16 && tmp.fd < 0; ++attempt) {
        const std::string candidate =
            (folder / (temp_prefix(target) + std::to_string(rd() % 1000000u))).string();
        // 0666: a new file gets the mode the user's umask gives any new file.
        tmp.fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (tmp.fd >= 0)
            tmp.path = candidate;
        else if (errno != EEXIST)
            fail_errno(requested, "cannot create a temporary file beside it");
    }
    if (tmp.fd < 0) fail(requested, "cannot create a temporary file beside it");
    if (exists) {
        // Keep the file's mode, and its owner where we may (root writing a user's file).
        if (::fchmod(tmp.fd, existing.st_mode & 07777) != 0) fail_errno(requested, "cannot keep its mode");
        if (::geteuid() == 0 && ::fchown(tmp.fd, existing.st_uid, existing.st_gid) != 0)
            fail_errno(requested, "cannot keep its owner");
    }
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(tmp.fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) fail_errno(requested, "writing failed");
        if (n == 0) fail(requested, "writing failed: no space left");
        done += size_t(n);
    }
    if (::fsync(tmp.fd) != 0) fail_errno(requested, "flushing to disk failed");
    const int fd = tmp.fd;
    tmp.fd = -1;
    if (::close(fd) != 0) fail_errno(requested, "closing failed");
    if (::rename(tmp.path.c_str(), target.c_str()) != 0)
        fail_errno(requested, "renaming the new file over it failed");
    tmp.path.clear();
    // Make the rename itself durable.
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

}  // namespace pv
