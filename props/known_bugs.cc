// Bugs the properties found outside props/, each reduced to a minimal reproducer and left failing
// on purpose until its owner fixes it (the lead has been told). A hang is turned into a failure
// by running the call in a child process with a deadline.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "gen/generators.h"

namespace cautery::props {
namespace {

//! Runs f in a child process (its own process group, so helpers it forks die with it); true
//! when it exits normally within `seconds`.
template <class F>
bool finishes_within(double seconds, F&& f) {
    const pid_t pid = ::fork();
    if (pid < 0) return false;
    if (pid == 0) {
        ::setpgid(0, 0);
        f();
        ::_exit(0);
    }
    ::setpgid(pid, pid);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (std::chrono::steady_clock::now() < deadline) {
        if (::waitpid(pid, &status, WNOHANG) == pid)
            return WIFEXITED(status) && WEXITSTATUS(status) == 0;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(-pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    return false;
}

// KNOWN BUG in gen/ (found by the props generators, 2026-12-13): gen::generate("sheet", 5, 0)
// never returns; its TetGen child keeps running (seen for more than 6 cpu minutes). Also
// ("sheet", 12, 1..3). Other shapes at these targets take milliseconds, and the sheet did too
// before f83344b ("more fit runs for small targets"): 25 tets in 7 ms. Until it is fixed, the
// property generators ask for sheets of 30 tets or more (generators.h).
TEST(KnownBug, GenSheetWithFewTetsFinishes) {
    for (const auto& [target, seed] : {std::pair<std::size_t, std::uint64_t>{5, 0}, {12, 1}}) {
        EXPECT_TRUE(finishes_within(30, [&] { (void)gen::generate("sheet", target, seed); }))
            << "gen::generate(\"sheet\", " << target << ", " << seed
            << ") did not finish within 30 s";
    }
}

}  // namespace
}  // namespace cautery::props
