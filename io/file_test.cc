// write_file and friends: a failed write leaves the old file byte for byte and no temporary;
// devices are written in place, never replaced; links are followed; modes are kept.
#include "io/file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "io/mesh_io.h"

namespace cautery {
namespace {

namespace fs = std::filesystem;

class WriteFile : public ::testing::Test {
   protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("cautery-file-test-" + std::to_string(::getpid()) + "-" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(dir_, ec);
    }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    // Every name in the directory, sorted: a leftover temporary shows up here.
    std::vector<std::string> listing() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
        std::sort(names.begin(), names.end());
        return names;
    }

    fs::path dir_;
};

const std::string kOld = "old content\nthat must survive\n";

TEST_F(WriteFile, WritesANewFileAndReplacesAnOldOne) {
    write_file(path("a.txt"), kOld);
    EXPECT_EQ(read_file(path("a.txt")), kOld);
    const std::string bigger(100000, 'x');
    write_file(path("a.txt"), bigger);
    EXPECT_EQ(read_file(path("a.txt")), bigger);
    write_file(path("a.txt"), "");
    EXPECT_EQ(read_file(path("a.txt")), "");
    EXPECT_EQ(listing(), std::vector<std::string>{"a.txt"});
}

TEST_F(WriteFile, NewFileHasTheUmaskModeAndAReplacedOneKeepsItsMode) {
    const mode_t mask = ::umask(022);
    write_file(path("new.txt"), "x");
    struct stat st {};
    ASSERT_EQ(::stat(path("new.txt").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0644u);
    ASSERT_EQ(::chmod(path("new.txt").c_str(), 0640), 0);
    write_file(path("new.txt"), "y");
    ASSERT_EQ(::stat(path("new.txt").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
    ::umask(mask);
}

TEST_F(WriteFile, ATargetThatIsADirectoryIsRefusedAndLeftAlone) {
    fs::create_directory(path("d.vtu"));
    write_file(path("d.vtu/inside"), kOld);
    try {
        write_file(path("d.vtu"), "new");
        FAIL() << "no error";
    } catch (const WriteError& e) {
        EXPECT_EQ(e.reason(), "is a directory");
        EXPECT_EQ(std::string(e.what()), path("d.vtu") + ": cannot write: is a directory");
    }
    EXPECT_EQ(read_file(path("d.vtu/inside")), kOld);
    EXPECT_EQ(listing(), std::vector<std::string>{"d.vtu"});
    EXPECT_THROW(write_mesh(path("d.vtu"), MeshData{}), WriteError);
    EXPECT_THROW(write_file(path("") + "/", "x"), WriteError);
}

TEST_F(WriteFile, AMissingDirectoryIsNamed) {
    try {
        write_file(path("no/such/dir/x.msh"), "x");
        FAIL() << "no error";
    } catch (const WriteError& e) {
        EXPECT_NE(e.reason().find("does not exist"), std::string::npos) << e.what();
        EXPECT_NE(e.reason().find(path("no/such/dir")), std::string::npos) << e.what();
    }
    EXPECT_TRUE(listing().empty());
}

// The disk fills up in the middle of the write (a file size limit stands in for a full disk:
// it works for root too, and the kernel refuses the write with EFBIG).
TEST_F(WriteFile, AWriteThatFailsHalfWayLeavesTheOldFileByteIdentical) {
    write_file(path("mesh.vtu"), kOld);
    rlimit old_limit{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = old_limit;
    small.rlim_cur = 4096;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string error;
    try {
        write_file(path("mesh.vtu"), std::string(1 << 20, 'n'));
    } catch (const WriteError& e) {
        error = e.reason();
    }
    ::setrlimit(RLIMIT_FSIZE, &old_limit);
    std::signal(SIGXFSZ, old_handler);
    EXPECT_EQ(error, std::strerror(EFBIG));
    EXPECT_EQ(read_file(path("mesh.vtu")), kOld);
    EXPECT_EQ(listing(), std::vector<std::string>{"mesh.vtu"});
}

TEST_F(WriteFile, DevFullReportsTheFullDiskAndStaysADevice) {
    struct stat st {};
    if (::stat("/dev/full", &st) != 0 || !S_ISCHR(st.st_mode)) GTEST_SKIP() << "no /dev/full";
    try {
        write_file("/dev/full", std::string(100, 'x'));
        FAIL() << "no error";
    } catch (const WriteError& e) {
        EXPECT_EQ(e.reason(), std::strerror(ENOSPC));
    }
    ASSERT_EQ(::stat("/dev/full", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/full was replaced";
}

TEST_F(WriteFile, DevNullIsWrittenInPlaceNotReplaced) {
    struct stat st {};
    if (::stat("/dev/null", &st) != 0 || !S_ISCHR(st.st_mode)) GTEST_SKIP() << "no /dev/null";
    write_file("/dev/null", "discarded");
    check_writable_path("/dev/null");
    ASSERT_EQ(::stat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null was replaced";
}

// Whether `write` throws WriteError when run without privileges: as root (CI), in a child
// process that has become "nobody", for whom permissions count.
template <class F>
bool refused_without_privileges(F write) {
    auto refused = [&] {
        try {
            write();
        } catch (const WriteError&) {
            return true;
        }
        return false;
    };
    if (::geteuid() != 0) return refused();
    const pid_t child = ::fork();
    if (child == 0) {
        if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(2);
        ::_exit(refused() ? 0 : 1);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

TEST_F(WriteFile, ADirectoryWithoutWritePermissionLeavesTheOldFile) {
    write_file(path("x.msh"), kOld);
    fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::others_read |
                              fs::perms::others_exec);
    EXPECT_TRUE(refused_without_privileges([&] { write_file(path("x.msh"), "new"); }));
    EXPECT_TRUE(refused_without_privileges([&] { check_writable_path(path("x.msh")); }));
    fs::permissions(dir_, fs::perms::owner_all);
    EXPECT_EQ(read_file(path("x.msh")), kOld);
    EXPECT_EQ(listing(), std::vector<std::string>{"x.msh"});
}

TEST_F(WriteFile, AReadOnlyFileIsNotReplaced) {
    write_file(path("ro.vtk"), kOld);
    // The directory is writable by all, so only the file's own mode can refuse the rename.
    fs::permissions(dir_, fs::perms::all);
    fs::permissions(path("ro.vtk"), fs::perms::owner_read | fs::perms::others_read);
    EXPECT_TRUE(refused_without_privileges([&] { write_file(path("ro.vtk"), "new"); }));
    EXPECT_EQ(read_file(path("ro.vtk")), kOld);
    EXPECT_EQ(listing(), std::vector<std::string>{"ro.vtk"});
}

TEST_F(WriteFile, ASymbolicLinkIsFollowed) {
    fs::create_directory(path("real"));
    write_file(path("real/mesh.vtu"), kOld);
    fs::create_symlink("real/mesh.vtu", path("link.vtu"));
    write_file(path("link.vtu"), "new");
    EXPECT_TRUE(fs::is_symlink(path("link.vtu")));
    EXPECT_EQ(read_file(path("real/mesh.vtu")), "new");
    EXPECT_EQ(listing(), (std::vector<std::string>{"link.vtu", "real"}));
}

TEST_F(WriteFile, AnAtomicFileAppearsOnlyOnCommit) {
    write_file(path("frame.png"), kOld);
    {
        AtomicFile f(path("frame.png"));
        f.write("partial");
        EXPECT_EQ(read_file(path("frame.png")), kOld);
        EXPECT_EQ(listing().size(), 2u);  // the target and the temporary
    }                                     // destroyed without commit
    EXPECT_EQ(read_file(path("frame.png")), kOld);
    EXPECT_EQ(listing(), std::vector<std::string>{"frame.png"});

    // Another program writes the temporary by name; commit puts it in place.
    AtomicFile f(path("frame.png"));
    std::FILE* other = std::fopen(f.temporary_path().c_str(), "w");
    ASSERT_NE(other, nullptr);
    std::fputs("by another program", other);
    std::fclose(other);
    f.commit();
    EXPECT_EQ(read_file(path("frame.png")), "by another program");
    EXPECT_EQ(listing(), std::vector<std::string>{"frame.png"});
    EXPECT_THROW(f.write("late"), WriteError);
}

TEST_F(WriteFile, FilesWrittenTogetherAreAllOrNone) {
    write_file(path("m.node"), kOld);
    fs::create_directory(path("m.ele"));
    MeshData m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.tets = {{0, 1, 2, 3}};
    EXPECT_THROW(write_mesh(path("m.node"), m), WriteError);
    EXPECT_EQ(read_file(path("m.node")), kOld);
    EXPECT_EQ(listing(), (std::vector<std::string>{"m.ele", "m.node"}));
    fs::remove(path("m.ele"));
    write_mesh(path("m.ele"), m);
    EXPECT_EQ(read_mesh(path("m.node")).mesh, m);
}

TEST_F(WriteFile, CheckWritablePathCreatesNothing) {
    check_writable_path(path("out.vtu"));
    EXPECT_TRUE(listing().empty());
    write_file(path("out.vtu"), kOld);
    check_writable_path(path("out.vtu"));
    EXPECT_EQ(read_file(path("out.vtu")), kOld);
    EXPECT_EQ(listing(), std::vector<std::string>{"out.vtu"});
    EXPECT_THROW(check_writable_path(dir_.string()), WriteError);
    EXPECT_THROW(check_writable_path(path("missing/out.vtu")), WriteError);
}

}  // namespace
}  // namespace cautery
