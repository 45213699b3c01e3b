// Reading whole files, and writing files that are never half-written: the one way the project
// writes a file (meshes, JSON reports, PNG frames, .pvd collections, CSV). A write goes to a
// temporary file beside the target, every write and the close are checked, the data is flushed
// to the disk, and only then is the temporary renamed over the target. A failure leaves the
// target as it was and no temporary behind.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace cautery {

//! \brief A file could not be written; what() reads "PATH: cannot write: REASON".
class WriteError : public std::runtime_error {
   public:
    WriteError(std::string path, std::string reason);
    //! \brief The path as the caller gave it.
    [[nodiscard]] const std::string& path() const noexcept { return path_; }
    //! \brief Why, without the path ("No space left on device", "is a directory", ...).
    [[nodiscard]] const std::string& reason() const noexcept { return reason_; }

   private:
    std::string path_;
    std::string reason_;
};

//! \brief The whole file at `path` as bytes. Throws ParseError (line 0, "cannot open").
std::string read_file(const std::string& path);

//! \brief Writes `bytes` to `path` atomically: the file holds either its old content or all of
//! `bytes`, never a part. A new file gets the usual permissions (0666 less the umask), a
//! replaced one keeps its mode. A symbolic link is followed (the file it names is replaced).
//! A target that exists and is not a regular file (/dev/null, /dev/stdout, a FIFO) cannot be
//! replaced; it is written in place, every write checked. Throws WriteError.
void write_file(const std::string& path, std::string_view bytes);

//! \brief One file of a set written together.
struct FileContent {
    std::string path;
    std::string_view bytes;
};

//! \brief Writes several files all or none (as far as a file system allows): every temporary is
//! written and flushed first, and only when all of them are complete are they renamed over
//! their targets. For pairs such as TetGen's .node and .ele. Throws WriteError.
void write_files(std::span<const FileContent> files);

//! \brief A file written piece by piece, or by another program, that appears at its target only
//! on commit(): the same temporary-and-rename as write_file. Destroyed without a successful
//! commit(), it removes its temporary and leaves the target untouched.
class AtomicFile {
   public:
    //! \brief Creates the temporary beside `path`. Throws WriteError (the directory does not
    //! exist or is not writable, `path` is a directory, ...).
    explicit AtomicFile(std::string path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    //! \brief Appends `bytes`; throws WriteError on any failure (the file is then abandoned).
    void write(std::string_view bytes);
    //! \brief The temporary's path, for a program that writes the file by name (it must write
    //! the file in place, as fopen(..., "w") does, not replace it).
    [[nodiscard]] const std::string& temporary_path() const noexcept { return temp_; }
    //! \brief The target as given.
    [[nodiscard]] const std::string& path() const noexcept { return path_; }
    //! \brief Flushes the data to the disk, closes, and renames the temporary over the target.
    //! Throws WriteError; the target is then untouched and the temporary removed.
    void commit();

   private:
    friend void write_files(std::span<const FileContent> files);
    void finish();  // flush to disk and close, checked
    void rename_into_place();
    void abandon() noexcept;
    [[noreturn]] void fail(const std::string& reason);

    std::string path_;    // as given, for messages
    std::string target_;  // the file replaced (symbolic links followed)
    std::string temp_;    // empty when writing in place (a device or FIFO)
    int fd_ = -1;
    bool in_place_ = false;
    bool done_ = false;
};

//! \brief Fails with the WriteError write_file would give, before any long work: the directory
//! must exist and accept a new file (a temporary is created and removed), and `path` must not
//! be a directory. Writes nothing else and leaves an existing target untouched.
void check_writable_path(const std::string& path);

}  // namespace cautery
