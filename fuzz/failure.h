// How a fuzz target reports a broken invariant: the message on stderr, then abort() so that
// libFuzzer saves the input. CAUTERY_FUZZ_EXIT_ON_FAILURE=1 exits with status 3 instead, for the
// ctest self-tests that check a sabotaged run is caught.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace cautery::fuzz {

//! \brief Prints "\n=== cautery fuzz: <message>\n" to stderr and aborts (or exits 3, see above).
[[noreturn]] inline void report_and_abort(const std::string& message) {
    std::fprintf(stderr, "\n=== cautery fuzz: %s\n", message.c_str());
    std::fflush(stderr);
    const char* exit_instead = std::getenv("CAUTERY_FUZZ_EXIT_ON_FAILURE");
    if (exit_instead != nullptr && *exit_instead == '1') std::exit(3);
    std::abort();
}

}  // namespace cautery::fuzz
