// read_file, and write_file / write_files / AtomicFile: a temporary beside the target, checked
// writes, fsync, close, rename. POSIX calls rather than iostreams, so that every failure has
// its errno and nothing is buffered out of sight.
#include "io/file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include "io/parse_error.h"

namespace cautery {

namespace {

namespace fs = std::filesystem;

std::string errno_text(int e) { return std::strerror(e); }

// The file a path names once symbolic links are followed (the link itself when it dangles:
// then the target is created where the last link points).
std::string follow_links(const std::string& path) {
    fs::path p(path);
    for (int hops = 0; hops < 40; ++hops) {
        std::error_code ec;
        if (!fs::is_symlink(fs::symlink_status(p, ec))) return p.string();
        const fs::path next = fs::read_symlink(p, ec);
        if (ec) return p.string();
        p = next.is_absolute() ? next : p.parent_path() / next;
    }
    throw WriteError(path, "too many levels of symbolic links");
}

std::string directory_of(const std::string& file) {
    const fs::path dir = fs::path(file).parent_path();
    return dir.empty() ? std::string(".") : dir.string();
}

// Why a file cannot be created in `dir`, from the errno of the failed open.
std::string create_failure(const std::string& dir, int e) {
    std::error_code ec;
    if (e == ENOENT && !fs::exists(dir, ec)) return "the directory '" + dir + "' does not exist";
    if (e == ENOTDIR) return "'" + dir + "' is not a directory";
    return errno_text(e) + " (creating a file in '" + dir + "')";
}

struct Target {
    std::string file;  // links followed
    bool exists = false;
    bool regular = false;
    struct stat st {};
};

// What is at `path`; fails for a directory and for an existing file we may not write.
Target inspect(const std::string& path) {
    Target t;
    t.file = follow_links(path);
    if (t.file.empty() || t.file.back() == '/') throw WriteError(path, "names a directory");
    if (::stat(t.file.c_str(), &t.st) == 0) {
        t.exists = true;
        if (S_ISDIR(t.st.st_mode)) throw WriteError(path, "is a directory");
        t.regular = S_ISREG(t.st.st_mode);
        // A read-only file is protected by its owner: a rename could replace it, but should not.
        if (::access(t.file.c_str(), W_OK) != 0) throw WriteError(path, errno_text(errno));
    } else if (errno != ENOENT) {
        throw WriteError(path, errno_text(errno));
    }
    return t;
}

// Creates a new, empty file beside `file`; returns its descriptor and sets `temp`. The name
// starts with a dot (hidden from listings and globs) and names the process that made it.
int create_temporary(const std::string& path, const std::string& file, std::string& temp) {
    static std::atomic<unsigned> counter{0};
    const std::string dir = directory_of(file);
    std::string base = fs::path(file).filename().string();
    if (base.size() > 180) base.resize(180);  // stay below NAME_MAX with the suffix
    for (int attempt = 0; attempt < 100; ++attempt) {
        temp = (fs::path(dir) / ("." + base + ".tmp-" + std::to_string(::getpid()) + "-" +
                                 std::to_string(counter++)))
                   .string();
        const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) return fd;
        if (errno != EEXIST) {
            const int e = errno;
            temp.clear();
            throw WriteError(path, create_failure(dir, e));
        }
    }
    temp.clear();
    throw WriteError(path, "cannot find a free temporary name in '" + dir + "'");
}

}  // namespace

WriteError::WriteError(std::string path, std::string reason)
    : std::runtime_error(path + ": cannot write: " + reason),
      path_(std::move(path)),
      reason_(std::move(reason)) {}

std::string read_file(const std::string& path) {
    struct Closer {
        void operator()(std::FILE* f) const { std::fclose(f); }
    };
    errno = 0;
    std::unique_ptr<std::FILE, Closer> f(std::fopen(path.c_str(), "rb"));
    if (!f) throw ParseError(path, 0, "cannot open (" + errno_text(errno) + ")");
    std::string out;
    char buf[1 << 16];
    for (;;) {
        const std::size_t n = std::fread(buf, 1, sizeof buf, f.get());
        out.append(buf, n);
        if (n < sizeof buf) break;
    }
    if (std::ferror(f.get())) throw ParseError(path, 0, "cannot open (" + errno_text(errno) + ")");
    return out;
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
    const Target t = inspect(path_);
    target_ = t.file;
    if (t.exists && !t.regular) {
        // A device or FIFO: nothing to rename over; write it directly.
        in_place_ = true;
        fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd_ < 0) throw WriteError(path_, errno_text(errno));
        return;
    }
    fd_ = create_temporary(path_, target_, temp_);
    if (t.exists) {
        // Keep the replaced file's mode (and owner, where we may).
        if (::fchmod(fd_, t.st.st_mode & 07777) != 0) fail(errno_text(errno));
        [[maybe_unused]] const int ignored = ::fchown(fd_, t.st.st_uid, t.st.st_gid);
    }
}

AtomicFile::~AtomicFile() {
    if (!done_) abandon();
}

void AtomicFile::abandon() noexcept {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (!temp_.empty()) ::unlink(temp_.c_str());
    temp_.clear();
    done_ = true;
}

void AtomicFile::fail(const std::string& reason) {
    abandon();
    throw WriteError(path_, reason);
}

void AtomicFile::write(std::string_view bytes) {
    if (done_ || fd_ < 0) throw WriteError(path_, "the file was already committed or abandoned");
    while (!bytes.empty()) {
        const std::size_t chunk = std::min<std::size_t>(bytes.size(), std::size_t{1} << 30);
        const ssize_t n = ::write(fd_, bytes.data(), chunk);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail(errno_text(errno));
        }
        if (n == 0) fail("the write made no progress");
        bytes.remove_prefix(static_cast<std::size_t>(n));
    }
}

void AtomicFile::finish() {
    if (done_ || fd_ < 0) throw WriteError(path_, "the file was already committed or abandoned");
    // Without fsync a crash after the rename could leave an empty file under the old name.
    if (!in_place_ && ::fsync(fd_) != 0 && errno != EINVAL) fail(errno_text(errno));
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail(errno_text(errno));
}

void AtomicFile::rename_into_place() {
    if (!in_place_ && ::rename(temp_.c_str(), target_.c_str()) != 0) fail(errno_text(errno));
    temp_.clear();
    done_ = true;
}

void AtomicFile::commit() {
    finish();
    rename_into_place();
}

void write_file(const std::string& path, std::string_view bytes) {
    AtomicFile f(path);
    f.write(bytes);
    f.commit();
}

void write_files(std::span<const FileContent> files) {
    std::vector<std::unique_ptr<AtomicFile>> open;
    open.reserve(files.size());
    for (const FileContent& c : files) {
        open.push_back(std::make_unique<AtomicFile>(c.path));
        open.back()->write(c.bytes);
        open.back()->finish();
    }
    for (const auto& f : open) f->rename_into_place();
}

void check_writable_path(const std::string& path) {
    const Target t = inspect(path);
    if (t.exists && !t.regular) return;  // inspect() checked that we may write it
    std::string temp;
    const int fd = create_temporary(path, t.file, temp);
    ::close(fd);
    ::unlink(temp.c_str());
}

}  // namespace cautery
