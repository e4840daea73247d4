// thread_clock.hpp - this thread's CPU time (CLOCK_THREAD_CPUTIME_ID), the clock the host timings report.
#pragma once

#include <time.h>

namespace vsh {

// Seconds of CPU time this thread has used.  Time spent waiting for a CPU on a shared machine is
// not counted, which is why the tradeoff and frame timings use it rather than the wall clock.
inline double thread_cpu_seconds()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

} // namespace vsh
