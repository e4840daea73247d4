// timing.hpp - wall-clock timing of a callable: the median of several runs on std::chrono::steady_clock.
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace vsh {

// Runs f() `runs` times (at least once) and returns the median duration in seconds.
template <class F>
double median_seconds(int runs, F &&f)
{
    if (runs < 1)
        runs = 1;
    std::vector<double> seconds;
    seconds.reserve(static_cast<size_t>(runs));
    for (int i = 0; i < runs; ++i) {
        const auto start = std::chrono::steady_clock::now();
        f();
        const auto stop = std::chrono::steady_clock::now();
        seconds.push_back(std::chrono::duration<double>(stop - start).count());
    }
    std::sort(seconds.begin(), seconds.end());
    const size_t n = seconds.size();
    return n % 2 ? seconds[n / 2] : 0.5 * (seconds[n / 2 - 1] + seconds[n / 2]);
}

} // namespace vsh
