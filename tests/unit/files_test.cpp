// files_test.cpp — core/files.h: inputs that are not regular files are refused without blocking,
// sizes are bounded, and atomic writes follow links, keep modes, replace whole files and clean up
// what interrupted writes left.
#include "polyvox/core/files.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <stdexcept>
#include <string>

namespace fs = std::filesystem;

namespace {

class FilesTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("polyvox_files_test_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    static std::string read(const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), {}};
    }
    static void write(const fs::path& p, const std::string& bytes) {
        std::ofstream(p, std::ios::binary) << bytes;
    }
    static mode_t mode(const fs::path& p) {
        struct stat st {};
        EXPECT_EQ(::stat(p.c_str(), &st), 0);
        return st.st_mode & 07777;
    }
    // Entries in the test's folder (temporaries included).
    int count_files() const {
        int n = 0;
        for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++n;
        return n;
    }
    static std::string message_of(const std::function<void()>& f) {
        try {
            f();
        } catch (const std::runtime_error& e) {
            return e.what();
        }
        return "(no error)";
    }

    fs::path dir_;
};

TEST_F(FilesTest, FifoIsRefusedWithoutBlocking) {
    const fs::path fifo = dir_ / "script.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    // Run it apart: were it to block on open, the test fails on the timeout instead of hanging.
    auto result = std::async(std::launch::async, [&] {
        return message_of([&] { pv::read_input_file(fifo, "the stroke script", 1 << 20); });
    });
    if (result.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
        // Blocked in open: a writer releases it, so the test fails instead of hanging.
        const int writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
        if (writer >= 0) ::close(writer);
        FAIL() << "read_input_file blocked on a FIFO";
    }
    const std::string m = result.get();
    EXPECT_NE(m.find(fifo.string()), std::string::npos) << m;
    EXPECT_NE(m.find("the stroke script is a FIFO, not a regular file"), std::string::npos) << m;
    EXPECT_THROW(pv::require_regular_file(dir_, "the mesh"), std::runtime_error);
}

TEST_F(FilesTest, SizeLimitNamesBothSizes) {
    write(dir_ / "big.json", std::string(1001, 'x'));
    const std::string m = message_of([&] { pv::read_input_file(dir_ / "big.json", "the timeline", 1000); });
    EXPECT_NE(m.find("the timeline is 1001 bytes; the limit is 1000 bytes"), std::string::npos) << m;
    EXPECT_EQ(pv::read_input_file(dir_ / "big.json", "the timeline", 1001).size(), 1001u);
}

TEST_F(FilesTest, ReplacesTheWholeFileAndLeavesNoTemporary) {
    const fs::path p = dir_ / "painting.pvox";
    write(p, std::string(100000, 'o'));
    pv::write_file_atomically(p, "new");
    EXPECT_EQ(read(p), "new");
    EXPECT_EQ(count_files(), 1);
}

TEST_F(FilesTest, FollowsSymlinkAndKeepsIt) {
    fs::create_directories(dir_ / "real");
    write(dir_ / "real" / "model.glb", "old");
    fs::create_symlink("real/model.glb", dir_ / "model.glb");
    pv::write_file_atomically(dir_ / "model.glb", "new");
    EXPECT_TRUE(fs::is_symlink(dir_ / "model.glb"));
    EXPECT_EQ(fs::read_symlink(dir_ / "model.glb"), "real/model.glb");
    EXPECT_EQ(read(dir_ / "real" / "model.glb"), "new");
}

TEST_F(FilesTest, DanglingSymlinkMakesTheFileItNames) {
    fs::create_symlink("made.csv", dir_ / "link.csv");
    pv::write_file_atomically(dir_ / "link.csv", "voxels");
    EXPECT_TRUE(fs::is_symlink(dir_ / "link.csv"));
    EXPECT_EQ(read(dir_ / "made.csv"), "voxels");
}

TEST_F(FilesTest, KeepsTheMode) {
    const fs::path p = dir_ / "image.png";
    write(p, "old");
    fs::permissions(p, fs::perms::owner_read | fs::perms::owner_write);
    pv::write_file_atomically(p, "new");
    EXPECT_EQ(mode(p), 0600u);
    fs::permissions(p, fs::perms::owner_all | fs::perms::group_read);
    pv::write_file_atomically(p, "newer");
    EXPECT_EQ(mode(p), 0740u);
}

TEST_F(FilesTest, FullDiskLeavesTheOldFile) {
    const fs::path p = dir_ / "model.obj";
    write(p, "old");
    // A file size limit, as `ulimit -f` sets: the write fails with EFBIG (SIGXFSZ is ignored).
    struct rlimit old_limit {};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
    struct rlimit small = old_limit;
    small.rlim_cur = 4096;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    const std::string m = message_of([&] { pv::write_file_atomically(p, std::string(10000, 'n')); });
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &old_limit), 0);
    EXPECT_NE(m.find(p.string() + ": writing failed: File too large"), std::string::npos) << m;
    EXPECT_EQ(read(p), "old");
    EXPECT_EQ(count_files(), 1);
}

TEST_F(FilesTest, RefusesFoldersAndFifos) {
    fs::create_directories(dir_ / "out.png");
    EXPECT_NE(message_of([&] { pv::write_file_atomically(dir_ / "out.png", "x"); }).find("is a folder"),
              std::string::npos);
    ASSERT_EQ(::mkfifo((dir_ / "pipe.glb").c_str(), 0644), 0);
    EXPECT_NE(message_of([&] { pv::write_file_atomically(dir_ / "pipe.glb", "x"); }).find("is a FIFO"),
              std::string::npos);
    struct stat st {};
    ASSERT_EQ(::lstat((dir_ / "pipe.glb").c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced";
}

TEST_F(FilesTest, StaleTemporariesGoFreshOnesStay) {
    const fs::path p = dir_ / "recovery.pvox";
    const fs::path stale = dir_ / ".recovery.pvox.tmp-123456";
    const fs::path fresh = dir_ / ".recovery.pvox.tmp-654321";
    const fs::path other = dir_ / ".painting.pvox.tmp-111111";
    for (const fs::path& t : {stale, fresh, other}) write(t, std::string(5000, 't'));
    const auto old = fs::file_time_type::clock::now() - pv::kStaleTemporaryAge - std::chrono::minutes(5);
    fs::last_write_time(stale, old);
    fs::last_write_time(other, old);
    pv::write_file_atomically(p, "saved");
    EXPECT_FALSE(fs::exists(stale));
    EXPECT_TRUE(fs::exists(fresh)) << "a write in progress elsewhere was removed";
    EXPECT_TRUE(fs::exists(other)) << "another file's temporary was removed";
    EXPECT_EQ(read(p), "saved");
}

TEST_F(FilesTest, CheckOutputPathSaysWhatIsWrong) {
    EXPECT_NE(message_of([&] { pv::check_output_path("", "--out"); }).find("--out: the file name is empty"),
              std::string::npos);
    const std::string missing = message_of([&] { pv::check_output_path(dir_ / "no" / "x.png", "--png"); });
    EXPECT_NE(missing.find("--png: the folder " + (dir_ / "no").string() + " does not exist"),
              std::string::npos)
        << missing;
    fs::create_directories(dir_ / "d.csv");
    EXPECT_NE(message_of([&] {
                  pv::check_output_path(dir_ / "d.csv", "--voxels");
              }).find("--voxels names a folder"),
              std::string::npos);
    fs::create_symlink("no/x.png", dir_ / "dangling.png");
    EXPECT_NE(
        message_of([&] { pv::check_output_path(dir_ / "dangling.png", "--png"); }).find("does not exist"),
        std::string::npos);
    EXPECT_NO_THROW(pv::check_output_path(dir_ / "new.pvox", "--out"));
}

}  // namespace
