// The files a subcommand reads and writes: a mesh in any format io/ knows (by extension), and
// the guards every output passes before the long work starts (it must not name an input unless
// --in-place is given, and its directory must accept it). A failure ends the command through
// fail() (exit code 2; under --json, an error object on stdout).
#pragma once

#include <string>
#include <vector>

#include "io/read_result.h"

namespace cautery::app {

//! \brief read_mesh(path), or fail(command, kExitBadInput) with the reader's
//! "FILE:LINE: problem" (JSON: {"file", "valid": false, "error": {..., "file", "line",
//! "problem"}}).
[[nodiscard]] ReadResult load_mesh(const std::string& path, const std::string& command);

//! \brief Whether write_mesh knows the extension of `path` (.vtk, .vtu, .node/.ele, .msh, .mesh).
[[nodiscard]] bool writable_extension(const std::string& path);

//! \brief Whether the format of `path` keeps removed_at (.vtk and .vtu do); the others get
//! only the alive tets.
[[nodiscard]] bool keeps_removed_at(const std::string& path);

//! \brief The files behind a mesh path: x.node or x.ele name the pair x.node and x.ele, which
//! are read and written together; any other path is itself.
[[nodiscard]] std::vector<std::string> mesh_files(const std::string& path);

//! \brief Whether `a` and `b` are the same file: the same device and inode when both exist (hard
//! links, symbolic links, ./x and x), else the same absolute path with the links resolved.
[[nodiscard]] bool same_file(const std::string& a, const std::string& b);

//! \brief An output of a command: the flag that named it (for messages) and its files.
struct Output {
    std::string flag;                //!< e.g. "-o", "--save"
    std::vector<std::string> files;  //!< the files it will write (mesh_files() for a mesh)
};

//! \brief Refuses (fail, exit 2) an output that names an input file, unless `in_place`; then
//! checks that every output file can be written (io's check_writable_path), so that a bad path
//! fails before the work, not after it. Outputs with no files are skipped.
void check_outputs(const std::string& command, const std::vector<Output>& outputs,
                   const std::vector<std::string>& inputs, bool in_place);

//! \brief write_mesh(path, data) (atomic: a failure leaves the target as it was), or
//! fail(command, kExitBadInput) with why.
void save_mesh(const std::string& path, const MeshData& data, const std::string& command);

}  // namespace cautery::app
