#pragma once

#include <ctime>

namespace ssl {

// CPU time the calling thread has used, µs. A stage's cost on one core: a
// wall clock counts the time another process had the core (a loaded
// machine's p99 is the scheduler's, not ours).
inline double threadCpuTime_us()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

} // namespace ssl
