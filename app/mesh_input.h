// Reading the mesh a subcommand was given: any format io/ knows, by extension. An unreadable
// file ends the command with exit code 2 and the reader's "FILE:LINE: problem" on stderr.
#pragma once

#include <string>

#include "io/read_result.h"

namespace cautery::app {

//! \brief read_mesh(path), or exit_with(kExitBadInput) after printing why to stderr (and, when
//! `json`, {"file", "valid": false, "error": {"file", "line", "problem"}} to stdout).
[[nodiscard]] ReadResult load_mesh(const std::string& path, bool json);

//! \brief Whether write_mesh knows the extension of `path` (.vtk, .vtu, .node/.ele, .msh, .mesh).
[[nodiscard]] bool writable_extension(const std::string& path);

//! \brief Whether the format of `path` keeps removed_at (.vtk and .vtu do); the others get
//! only the alive tets.
[[nodiscard]] bool keeps_removed_at(const std::string& path);

//! \brief write_mesh(path, data), or exit_with(kExitBadInput) after printing why to stderr.
void save_mesh(const std::string& path, const MeshData& data);

}  // namespace cautery::app
