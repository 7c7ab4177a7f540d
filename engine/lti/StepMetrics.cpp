#include "lti/StepMetrics.h"

#include <cmath>
#include <limits>

namespace ssl::lti {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// First time the response reaches `level` (moving away from the start value),
// linearly interpolated between samples.
double firstCrossing(const TimeSeries &r, size_t from, double level, double direction)
{
    for (size_t i = from; i < r.size(); ++i) {
        if (direction * (r.value[i] - level) >= 0.0) {
            if (i == from)
                return r.t[i];
            const double v0 = r.value[i - 1];
            const double v1 = r.value[i];
            const double f = (v1 == v0) ? 0.0 : (level - v0) / (v1 - v0);
            return r.t[i - 1] + f * (r.t[i] - r.t[i - 1]);
        }
    }
    return kNaN;
}

} // namespace

StepMetrics measureStep(const TimeSeries &r, const StepMetricsOptions &o)
{
    StepMetrics m;
    if (r.empty()) {
        m.riseTime_s = m.peakTime_s = m.settlingTime_s = kNaN;
        return m;
    }
    size_t start = 0;
    while (start < r.size() && r.t[start] < o.stepTime_s)
        ++start;
    const double initial = start < r.size() ? r.value[start] : r.value.back();
    const double final = o.finalValue.value_or(r.value.back());
    m.steadyState = final;
    m.steadyStateError = o.reference - final;

    const double span = final - initial;
    const double direction = span >= 0.0 ? 1.0 : -1.0;
    const double t10 = firstCrossing(r, start, initial + 0.1 * span, direction);
    const double t90 = firstCrossing(r, start, initial + 0.9 * span, direction);
    m.riseTime_s = (std::isnan(t10) || std::isnan(t90)) ? kNaN : t90 - t10;

    // Peak: the largest excursion beyond the final value, in the step direction.
    size_t peak = start;
    for (size_t i = start; i < r.size(); ++i)
        if (direction * (r.value[i] - r.value[peak]) > 0.0)
            peak = i;
    m.peakValue = r.value[peak];
    const double excess = direction * (r.value[peak] - final);
    if (excess > 0.0 && final != 0.0) {
        m.overshoot_pct = 100.0 * excess / std::abs(final);
        m.peakTime_s = r.t[peak] - o.stepTime_s;
    } else {
        m.overshoot_pct = 0.0;
        m.peakTime_s = kNaN;
    }

    // Settling: just after the last sample outside the band.
    const double band = o.settlingBand * std::abs(final);
    size_t lastOutside = r.size();
    for (size_t i = r.size(); i-- > start;) {
        if (std::abs(r.value[i] - final) > band) {
            lastOutside = i;
            break;
        }
    }
    if (lastOutside == r.size()) {
        m.settlingTime_s = 0.0;
        m.settled = true;
    } else if (lastOutside + 1 < r.size()) {
        // Interpolate where the response enters the band for the last time.
        const double v0 = r.value[lastOutside];
        const double v1 = r.value[lastOutside + 1];
        const double edge = final + (v0 > final ? band : -band);
        const double f = (v1 == v0) ? 1.0 : (edge - v0) / (v1 - v0);
        m.settlingTime_s = r.t[lastOutside] + f * (r.t[lastOutside + 1] - r.t[lastOutside]) - o.stepTime_s;
        m.settled = true;
    } else {
        m.settlingTime_s = kNaN;
        m.settled = false;
    }
    return m;
}

} // namespace ssl::lti
