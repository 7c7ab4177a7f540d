#include "loop/LatencyStats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ssl::loop {

void LatencyStats::add(double value)
{
    m_last = value;
    ++m_total;
    if (m_samples.size() < m_window) {
        m_samples.push_back(value);
        return;
    }
    m_samples[m_next] = value;
    m_next = (m_next + 1) % m_window;
}

void LatencyStats::clear()
{
    m_samples.clear();
    m_next = 0;
    m_total = 0;
    m_last = 0.0;
}

double LatencyStats::mean() const
{
    if (m_samples.empty())
        return 0.0;
    return std::accumulate(m_samples.begin(), m_samples.end(), 0.0) / static_cast<double>(m_samples.size());
}

double LatencyStats::max() const
{
    return m_samples.empty() ? 0.0 : *std::max_element(m_samples.begin(), m_samples.end());
}

double LatencyStats::percentile(double p) const
{
    if (m_samples.empty())
        return 0.0;
    std::vector<double> s = m_samples;
    // Nearest rank: the smallest sample with at least p % of samples ≤ it.
    const double rank = std::ceil(std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(s.size()));
    const size_t k = static_cast<size_t>(std::max(rank, 1.0)) - 1;
    std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(k), s.end());
    return s[k];
}

} // namespace ssl::loop
