#pragma once

#include <cstddef>
#include <vector>

namespace ssl::lti {

// Sampled signal: t[i] in seconds, value[i] in the signal's own unit.
struct TimeSeries
{
    std::vector<double> t;
    std::vector<double> value;

    std::size_t size() const { return t.size(); }
    bool empty() const { return t.empty(); }
    void reserve(std::size_t n)
    {
        t.reserve(n);
        value.reserve(n);
    }
    void append(double time_s, double v)
    {
        t.push_back(time_s);
        value.push_back(v);
    }
    double lastValue() const { return value.empty() ? 0.0 : value.back(); }
};

} // namespace ssl::lti
