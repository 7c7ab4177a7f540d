#include "lti/ClosedLoopVerification.h"

#include "lti/ControllerDesign.h"

#include <algorithm>
#include <cmath>

namespace ssl::lti {

TimeSeries hallEstimate(const TimeSeries &y, const std::vector<double> &at)
{
    constexpr double kTransitionsPerRev = 6.0;
    constexpr int kWindow = 6; // one electrical period
    // Transition times: where the revolutions R(t) = ∫ y dt cross k/6.
    std::vector<double> transitions;
    double revs = 0.0;
    for (size_t i = 1; i < y.size(); ++i) {
        const double dt = y.t[i] - y.t[i - 1];
        const double a = std::max(0.0, y.value[i - 1]), b = std::max(0.0, y.value[i]);
        const double next = revs + 0.5 * (a + b) * dt;
        // Within the segment R is quadratic in τ: R = revs + a τ + (b − a) τ² / (2 dt).
        while (!(dt <= 0.0) && (static_cast<double>(transitions.size()) + 1.0) / kTransitionsPerRev <= next) {
            const double target = (static_cast<double>(transitions.size()) + 1.0) / kTransitionsPerRev - revs;
            const double qa = (b - a) / (2.0 * dt);
            double tau = 0.0;
            if (std::abs(qa) < 1e-12)
                tau = a > 0.0 ? target / a : dt;
            else
                tau = (-a + std::sqrt(std::max(0.0, a * a + 4.0 * qa * target))) / (2.0 * qa);
            transitions.push_back(y.t[i - 1] + std::clamp(tau, 0.0, dt));
        }
        revs = next;
    }
    TimeSeries out;
    out.reserve(at.size());
    size_t k = 0; // transitions before the current instant
    for (double t : at) {
        while (k < transitions.size() && transitions[k] <= t)
            ++k;
        const int n = std::min(static_cast<int>(k) - 1, kWindow);
        double v = 0.0;
        if (n > 0) {
            const double span = transitions[k - 1] - transitions[k - 1 - static_cast<size_t>(n)];
            v = span > 0.0 ? n / (kTransitionsPerRev * span) : 0.0;
        }
        out.append(t, v);
    }
    return out;
}

ClosedLoopVerification verifyClosedLoopStep(const TimeSeries &measured, const WheelMotorConfig &design,
                                            double setpoint_hz, bool includeDelay)
{
    constexpr double kMinHorizon_s = 0.05;
    ClosedLoopVerification v;
    ControllerDesignOptions o;
    o.reference_Hz = setpoint_hz;
    o.horizon_s = std::max(kMinHorizon_s, measured.empty() ? 0.0 : measured.t.back());
    o.includeDelay = includeDelay;
    const ControllerDesignResult r = ControllerDesign::analyse(design, o);
    v.predicted = r.discrete.simulatedStep;
    v.predictedLinear = r.discrete.linearStep;
    v.predictedStable = r.discrete.stable;
    StepMetricsOptions mo;
    mo.reference = setpoint_hz;
    mo.finalValue = setpoint_hz;
    v.predictedSpeedMetrics = measureStep(v.predicted, mo);
    // The estimate as the robot samples it: at the measured instants.
    TimeSeries magnitude = v.predicted;
    const double sign = setpoint_hz < 0.0 ? -1.0 : 1.0;
    for (double &x : magnitude.value)
        x *= sign;
    v.predictedMeasured = hallEstimate(magnitude, measured.t);
    for (double &x : v.predictedMeasured.value)
        x *= sign;
    v.predictedMetrics = measureStep(v.predictedMeasured, mo);
    v.measuredMetrics = measureStep(measured, mo);
    v.overshootDifference_pts = v.measuredMetrics.overshoot_pct - v.predictedMetrics.overshoot_pct;
    v.settlingRatio = v.measuredMetrics.settlingTime_s / v.predictedMetrics.settlingTime_s;
    v.riseRatio = v.measuredMetrics.riseTime_s / v.predictedMetrics.riseTime_s;
    return v;
}

} // namespace ssl::lti
