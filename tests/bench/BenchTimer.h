#pragma once

#include <algorithm>
#include <chrono>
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
