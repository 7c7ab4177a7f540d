#pragma once

#include "lti/TimeSeries.h"

#include <optional>

namespace ssl::lti {

// Classic step-response figures. Times in seconds from the step; NaN where a
// figure does not exist (no peak for a monotone response, a level never crossed).
struct StepMetrics
{
    double riseTime_s = 0.0;     // 10 % → 90 % of the final value
    double peakTime_s = 0.0;     // time of the maximum excursion past the final value
    double peakValue = 0.0;
    double overshoot_pct = 0.0;  // (peak − final) / |final| · 100, 0 if none
    double settlingTime_s = 0.0; // last time outside a ±2 % band around the final value
    double steadyState = 0.0;    // final value
    double steadyStateError = 0.0; // reference − final value
    bool settled = false;        // the response is inside the band at the end
};

struct StepMetricsOptions
{
    double reference = 1.0;                // the commanded value
    std::optional<double> finalValue;      // e.g. the DC gain; default: the last sample
    double settlingBand = 0.02;            // fraction of |final value|
    double stepTime_s = 0.0;               // when the step was applied
};

StepMetrics measureStep(const TimeSeries &response, const StepMetricsOptions &options);

} // namespace ssl::lti
