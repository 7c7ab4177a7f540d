#pragma once

#include <cstddef>
#include <vector>

namespace ssl::loop {

// Rolling percentiles of the last N samples (latency, loop time).
class LatencyStats
{
public:
    explicit LatencyStats(size_t window = 600) : m_window(window) { m_samples.reserve(window); }
    void add(double value);
    void clear();
    size_t count() const { return m_samples.size(); }
    std::size_t totalCount() const { return m_total; }
    double last() const { return m_last; }
    double mean() const;
    double max() const;
    // p in [0, 100]; 0 when empty.
    double percentile(double p) const;

private:
    size_t m_window;
    std::vector<double> m_samples; // ring buffer once full
    size_t m_next = 0;
    std::size_t m_total = 0;
    double m_last = 0.0;
};

} // namespace ssl::loop
