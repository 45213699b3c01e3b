// The exit codes of the `cautery` command, shared by every subcommand, and the way a subcommand
// asks for one (it throws; main() turns the exception into the process's exit status).
#pragma once

#include <CLI/CLI.hpp>

namespace cautery::app {

inline constexpr int kExitOk = 0;          //!< done; for check: the mesh is valid
inline constexpr int kExitInvalid = 1;     //!< the mesh is not manifold or not conformal
inline constexpr int kExitBadInput = 2;    //!< unreadable file, bad arguments, cannot write
inline constexpr int kExitUnresolved = 3;  //!< remove: some target had no removable set
inline constexpr int kExitInternal = 4;    //!< a bug: a carved mesh failed validation, etc.

//! \brief Ends the running subcommand with `code`; the message, if any, is printed already.
[[noreturn]] inline void exit_with(int code) { throw CLI::RuntimeError(code); }

}  // namespace cautery::app
