// The exit codes of the `cautery` command, shared by every subcommand, and the way a subcommand
// ends with one (it throws; main() turns the exception into the process's exit status).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace cautery::app {

inline constexpr int kExitOk = 0;          //!< done; for check: the mesh is valid
inline constexpr int kExitInvalid = 1;     //!< the mesh is not manifold or not conformal
inline constexpr int kExitBadInput = 2;    //!< unreadable file, bad arguments, cannot write
inline constexpr int kExitUnresolved = 3;  //!< remove: some target had no removable set
inline constexpr int kExitInternal = 4;    //!< a bug: a carved mesh failed validation, etc.

//! \brief What exit_with() throws: main() returns `code` as the process's exit status. Not a
//! std::exception, so that no `catch (const std::exception&)` on the way takes it for an error.
struct ExitRequest {
    int code;
};

//! \brief Ends the running subcommand with `code`; the message, if any, is printed already.
[[noreturn]] inline void exit_with(int code) { throw ExitRequest{code}; }

//! \brief Whether failures answer in JSON on stdout too (the command line holds --json); set
//! by main() before parsing, so that a usage error answers in JSON as well.
void set_json_errors(bool on);
[[nodiscard]] bool json_errors();

//! \brief {"error": {"command", "message", "exit_code", ...fields}}: the object every failure
//! prints on stdout under --json. `fields` (an object, or null) adds to the error object.
[[nodiscard]] nlohmann::json error_json(const std::string& command, const std::string& message,
                                        int code, const nlohmann::json& fields = nullptr);

//! \brief Prints "cautery COMMAND: message" on stderr and, under --json, error_json() on
//! stdout; then exit_with(code).
[[noreturn]] void fail(const std::string& command, int code, const std::string& message,
                       const nlohmann::json& fields = nullptr);

//! \brief fail() with the whole JSON document given (an error_json() with more beside it).
//! `prefixed` false: stderr gets the message alone (a reader's "FILE:LINE: problem", which
//! editors and scripts parse from the start of the line).
[[noreturn]] void fail_with(const std::string& command, int code, const std::string& message,
                            const nlohmann::json& document, bool prefixed = true);

}  // namespace cautery::app
