#pragma once

#include "lti/StepMetrics.h"
#include "lti/TimeSeries.h"
#include "lti/WheelMotorConfig.h"

#include <vector>

namespace ssl::lti {

// A measured closed-loop speed step (the robot's firmware with the gains
// loaded, the verification of thesis Figs. 3.14/3.16) against what the
// design predicts for it: the design's sampled-data loop (ControllerDesign:
// the firmware's incremental PD every Ts on the exact plant, duty clamped to
// ±600 as the firmware clamps it, with the response delay when includeDelay),
// next to the linear H(z) that ignores the clamp. The prediction is compared
// as the robot's Hall estimate would report it (hallEstimate). Rise
// (10–90 %), overshoot and 2 % settling of both, with the commanded
// setpoint as the final value (the PI has no steady-state error).
struct ClosedLoopVerification
{
    TimeSeries predicted;        // Hall Hz, the wheel's speed (sampled-data loop with the clamp)
    TimeSeries predictedLinear;  // H(z) step, one sample per Ts (no clamp)
    // The same as the robot's Hall estimate reports it (hallEstimate): what
    // the measured samples are compared with — like with like.
    TimeSeries predictedMeasured;
    StepMetrics predictedMetrics; // of predictedMeasured
    StepMetrics predictedSpeedMetrics; // of predicted
    StepMetrics measuredMetrics;
    double overshootDifference_pts = 0.0; // measured − predicted [percentage points]
    double settlingRatio = 0.0;           // measured / predicted settling time
    double riseRatio = 0.0;               // measured / predicted rise time
    bool predictedStable = false;
};

// What the firmware's Hall speed estimator (thesis eqs. 3.1–3.4) reports
// for a wheel whose true Hall frequency is `trueHz` (linearly interpolated
// between its samples, ≥ 0): transitions every 1/6 electrical revolution;
// at each instant of `at` the estimate n/(6 × span of the last n ≤ 6
// transition gaps) as of the last transition, 0 before the second one.
TimeSeries hallEstimate(const TimeSeries &trueHz, const std::vector<double> &at);

ClosedLoopVerification verifyClosedLoopStep(const TimeSeries &measured, const WheelMotorConfig &design,
                                            double setpoint_hz, bool includeDelay);

} // namespace ssl::lti
