#pragma once

#include "core/ThreadCpuClock.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

// Median wall time of repeated runs, in milliseconds. Benchmarks compare two
// implementations measured by this in the same process and report the ratio.
template <typename F>
double medianMs(int repetitions, F &&work)
{
    std::vector<double> times;
    times.reserve(static_cast<size_t>(repetitions));
    for (int i = 0; i < repetitions; ++i) {
        const auto start = std::chrono::steady_clock::now();
        work();
        const auto stop = std::chrono::steady_clock::now();
        times.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

// The q-quantile (0 ≤ q ≤ 1) of the samples, nearest rank; 0 for none.
inline double percentile(std::vector<double> v, double q)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const auto i = static_cast<size_t>(std::min<double>(static_cast<double>(v.size() - 1), q * static_cast<double>(v.size())));
    return v[i];
}

// This thread's CPU time in µs: what the work costs without the time the
// scheduler gives to other processes (the machine is shared).
inline double threadCpuUs()
{
    return ssl::threadCpuTime_us();
}

// /proc/cpuinfo's model name, which every reported figure names.
inline std::string cpuModel()
{
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0)
            return line.substr(line.find(':') + 2);
    return "unknown";
}
