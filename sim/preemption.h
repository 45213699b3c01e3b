// Whether the machine took the CPU away from this thread during a timed region: the probes and
// the test that the simulator's step times and bench/'s samples share. The probes are slow on a
// VM (a few microseconds each): read them outside the wall-clock reads.
#pragma once

#include <sys/resource.h>
#include <time.h>

namespace cautery::sim {

//! Times the machine switched this thread out for something else (involuntary context switches).
inline long involuntary_switches() {
    rusage r{};
    getrusage(RUSAGE_THREAD, &r);
    return r.ru_nivcsw;
}

//! This thread's CPU time in seconds. On Linux it leaves out the time a VM's hypervisor gave the
//! vCPU to another guest (steal time), which no context switch of the guest shows.
inline double thread_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

//! Wall time a region may spend off the CPU (clock reads, a short interrupt) and still count as
//! one the machine left alone.
inline constexpr double kOffCpuSlackSeconds = 50e-6;

//! \brief A region of `wall_seconds` that used `cpu_seconds` of this thread and saw
//! `switches` involuntary switches was preempted: something else ran, or the vCPU was
//! descheduled for more than the slack.
[[nodiscard]] inline bool preempted(long switches, double wall_seconds, double cpu_seconds) {
    return switches != 0 || wall_seconds > cpu_seconds + kOffCpuSlackSeconds;
}

}  // namespace cautery::sim
