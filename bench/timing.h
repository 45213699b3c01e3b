// Timing that holds on a shared machine: the wall time of a region and whether the thread was
// descheduled inside it (an involuntary context switch, or wall time exceeding the thread's CPU
// time by more than 50 us: a VM's vCPU descheduled by the hypervisor shows no switch in the
// guest), so that a preempted sample can be undone and run again instead of reporting the time
// another process or guest had the CPU.
#pragma once

#include <chrono>

#include "sim/preemption.h"

namespace cautery::bench {

using Clock = std::chrono::steady_clock;

inline double seconds_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

struct TimedRegion {
    double seconds = 0;      //!< wall time
    double cpu_seconds = 0;  //!< thread CPU time (includes ~two clock reads of overhead)
    bool preempted = false;  //!< the thread was switched out inside the region
};

//! \brief Runs f() once, timed. The slow probes (getrusage, the CPU clock: microseconds on a
//! VM) sit outside the wall-clock reads.
template <class F>
TimedRegion time_region(F&& f) {
    const long c0 = sim::involuntary_switches();
    const double cpu0 = sim::thread_cpu_seconds();
    const auto w0 = Clock::now();
    f();
    const auto w1 = Clock::now();
    const double cpu1 = sim::thread_cpu_seconds();
    const long c1 = sim::involuntary_switches();
    const double wall = seconds_between(w0, w1), cpu = cpu1 - cpu0;
    return {wall, cpu, sim::preempted(c1 - c0, wall, cpu)};
}

//! What measure() saw: the seconds to report, and whether all its tries were preempted (then
//! the seconds are the thread CPU time of the last try, not wall time).
struct Measurement {
    double seconds = 0;
    int retries = 0;
    bool fell_back_to_cpu = false;
};

//! \brief Times work(); when the thread was preempted inside it, calls undo() and tries again,
//! up to `tries` times; the last try falls back to the thread CPU time (which excludes the time
//! the thread waited) if it was preempted too. A region of more than a millisecond of CPU is
//! preempted every time on a busy machine: it goes to CPU time at once. undo() must restore
//! exactly what work() changed.
template <class Work, class Undo>
Measurement measure(Work&& work, Undo&& undo, int tries = 4) {
    Measurement m;
    for (int i = 0;; ++i) {
        const TimedRegion r = time_region(work);
        if (!r.preempted) {
            m.seconds = r.seconds;
            return m;
        }
        if (i + 1 >= tries || r.cpu_seconds > 1e-3) {
            m.seconds = r.cpu_seconds < r.seconds ? r.cpu_seconds : r.seconds;
            m.fell_back_to_cpu = true;
            return m;
        }
        undo();
        ++m.retries;
    }
}

}  // namespace cautery::bench
