#include "lti/ControllerDesign.h"

#include "lti/Discretization.h"
#include "lti/LoopSimulator.h"
#include "lti/StateSpace.h"
#include "lti/StepResponse.h"

#include <algorithm>
#include <cmath>

namespace ssl::lti {

TransferFunction ControllerDesign::discretePlant(const WheelMotorConfig &c, DiscretePlant which, bool includeDelay)
{
    const double delay = includeDelay ? c.responseDelay_s : 0.0;
    if (which == DiscretePlant::Exact)
        return zohDiscretize(c.plant(), c.ts_s, delay);
    // thesis eqs. 3.34–3.39: drop the actuator's fast pole, keep K(1−p)/(z−p).
    return zohDiscretize(c.firstOrderPlant(), c.ts_s, delay);
}

AffineCharacteristic ControllerDesign::continuousLoop(const WheelMotorConfig &c)
{
    return AffineCharacteristic::ofLoop(GainParametrizedController::continuousPi(), c.plant());
}

AffineCharacteristic ControllerDesign::discreteLoop(const WheelMotorConfig &c, DiscretePlant which, bool includeDelay)
{
    return AffineCharacteristic::ofLoop(GainParametrizedController::incrementalPd(c.ts_s),
                                        discretePlant(c, which, includeDelay));
}

GainAxis ControllerDesign::defaultKpAxis(int steps)
{
    return {-2.0, 10.0, steps};
}

GainAxis ControllerDesign::defaultKiAxis(const WheelMotorConfig &c, int steps)
{
    // The Routh bound Ki < a2(a1(Kp))/a0-coefficient grows with Kp; show enough to see it.
    const auto edges = linearStabilityConditions(continuousLoop(c));
    double top = 10000.0;
    if (edges) {
        const RegionEdges e = regionEdges(*edges);
        if (std::isfinite(e.g2MaxAtG1Zero))
            top = std::max(1.25 * e.g2MaxAtG1Zero, 4.0 * std::abs(c.ki));
    }
    return {-0.05 * top, top, steps};
}

GainAxis ControllerDesign::defaultKpDisAxis(const WheelMotorConfig &c, int steps)
{
    const auto cond = linearStabilityConditions(discreteLoop(c, DiscretePlant::FirstOrder, false));
    double right = 120.0;
    if (cond) {
        const RegionEdges e = regionEdges(*cond);
        if (std::isfinite(e.g1Max))
            right = 1.15 * e.g1Max;
    }
    return {-0.05 * right, right, steps};
}

GainAxis ControllerDesign::defaultKdDisAxis(const WheelMotorConfig &c, int steps)
{
    const auto cond = linearStabilityConditions(discreteLoop(c, DiscretePlant::FirstOrder, false));
    double top = 0.12, bottom = -0.01;
    if (cond) {
        const RegionEdges e = regionEdges(*cond);
        if (std::isfinite(e.g2MaxAtG1Zero))
            top = 1.15 * e.g2MaxAtG1Zero;
        if (std::isfinite(e.g2Min))
            bottom = std::min(3.0 * e.g2Min, -0.05 * top);
    }
    return {bottom, top, steps};
}

std::pair<GainAxis, GainAxis> ControllerDesign::frameStableRegion(const AffineCharacteristic &loop, GainAxis x,
                                                                  GainAxis y, double g1, double g2, int steps)
{
    constexpr int kProbe = 80;
    constexpr double kEnough = 0.35; // stop once the stable set fills this share of each axis
    for (int round = 0; round < 6; ++round) {
        const GainAxis px{x.min, x.max, kProbe}, py{y.min, y.max, kProbe};
        const StabilityMap probe = sweepStability(loop, px, py);
        int x0 = kProbe, x1 = -1, y0 = kProbe, y1 = -1;
        for (int iy = 0; iy < kProbe; ++iy)
            for (int ix = 0; ix < kProbe; ++ix)
                if (probe.at(ix, iy)) {
                    x0 = std::min(x0, ix);
                    x1 = std::max(x1, ix);
                    y0 = std::min(y0, iy);
                    y1 = std::max(y1, iy);
                }
        if (x1 < 0) {
            // Nothing stable at this resolution: look closer around the design point.
            const double w = (x.max - x.min) / 8.0, h = (y.max - y.min) / 8.0;
            x = {g1 - w / 2.0, g1 + w / 2.0, steps};
            y = {g2 - h / 2.0, g2 + h / 2.0, steps};
            continue;
        }
        const double cellX = (x.max - x.min) / (kProbe - 1), cellY = (y.max - y.min) / (kProbe - 1);
        if ((x1 - x0 + 1) >= kEnough * kProbe && (y1 - y0 + 1) >= kEnough * kProbe)
            break;
        double lo1 = px.value(x0) - cellX, hi1 = px.value(x1) + cellX;
        double lo2 = py.value(y0) - cellY, hi2 = py.value(y1) + cellY;
        lo1 = std::min(lo1, g1);
        hi1 = std::max(hi1, g1);
        lo2 = std::min(lo2, g2);
        hi2 = std::max(hi2, g2);
        const double pad1 = 0.2 * (hi1 - lo1), pad2 = 0.2 * (hi2 - lo2);
        x = {lo1 - pad1, hi1 + pad1, steps};
        y = {lo2 - pad2, hi2 + pad2, steps};
    }
    x.steps = steps;
    y.steps = steps;
    return {x, y};
}

namespace {

// An unstable linear response has no final value, and figures read off a
// diverging curve mean nothing: they are all NaN then (null in JSON).
StepMetrics metricsOf(const TimeSeries &r, double reference, double finalValue, bool stable = true)
{
    if (!stable) {
        StepMetrics m;
        m.riseTime_s = m.peakTime_s = m.peakValue = m.overshoot_pct = m.settlingTime_s = m.steadyState =
            m.steadyStateError = NAN;
        m.settled = false;
        return m;
    }
    StepMetricsOptions o;
    o.reference = reference;
    if (std::isfinite(finalValue))
        o.finalValue = finalValue;
    return measureStep(r, o);
}

} // namespace

ControllerDesignResult ControllerDesign::analyse(const WheelMotorConfig &c, const ControllerDesignOptions &o)
{
    ControllerDesignResult r;
    r.config = c;
    r.options = o;
    const double delay = o.includeDelay ? c.responseDelay_s : 0.0;
    const double duty = c.pwmSteps;

    // --- continuous PI (3.3.1–3.3.4) --------------------------------------
    ContinuousDesign &ct = r.continuous;
    ct.plant = c.plant();
    ct.controller = GainParametrizedController::continuousPi().transferFunction(c.kp, c.ki);
    ct.loopGain = ct.controller * ct.plant;
    ct.closedLoop = ct.loopGain.feedback().normalized();
    ct.poles = ct.closedLoop.poles();
    ct.zeros = ct.closedLoop.zeros();
    ct.routh = routh(ct.closedLoop.denominator());
    ct.stable = ct.routh.stable;
    if (auto cond = linearStabilityConditions(continuousLoop(c))) {
        ct.region = *cond;
        ct.regionEdges = regionEdges(ct.region);
    }
    // Open loop: the duty that would give the reference if the gain were 1 (Fig. 3.12).
    ct.openLoopStep = stepResponse(ct.plant, o.reference_Hz, o.horizon_s, o.fineStep_s, delay);
    ct.openLoopMetrics = metricsOf(ct.openLoopStep, o.reference_Hz, o.reference_Hz * ct.plant.dcGain());
    ct.closedLoopStep = stepResponse(ct.closedLoop, o.reference_Hz, o.horizon_s, o.fineStep_s);
    ct.closedLoopMetrics =
        metricsOf(ct.closedLoopStep, o.reference_Hz, o.reference_Hz * ct.closedLoop.dcGain(), ct.stable);

    LoopSimulationSpec sim;
    sim.plant = StateSpace::fromTransferFunction(ct.plant);
    sim.reference = o.reference_Hz;
    sim.dutyMin = 0.0; // thesis 3.2.1: duty 0…600, one direction
    sim.dutyMax = duty;
    sim.delay_s = delay;
    sim.duration_s = o.horizon_s;
    sim.dt_s = o.fineStep_s;
    sim.controller = LoopSimulationSpec::Controller::ContinuousPi;
    sim.gain1 = c.kp;
    sim.gain2 = c.ki;
    ct.saturatedStep = simulateLoop(sim).output;
    ct.saturatedMetrics = metricsOf(ct.saturatedStep, o.reference_Hz, NAN);

    // --- discrete incremental PD (3.3.6) ----------------------------------
    DiscreteDesign &dt = r.discrete;
    dt.ts_s = c.ts_s;
    dt.delay_s = delay;
    dt.plant = discretePlant(c, DiscretePlant::Exact, o.includeDelay);
    dt.firstOrderPlant = discretePlant(c, DiscretePlant::FirstOrder, false);
    dt.controller = GainParametrizedController::incrementalPd(c.ts_s).transferFunction(c.kpDis, c.kdDis);
    dt.closedLoop = (dt.controller * dt.plant).feedback().normalized();
    dt.poles = dt.closedLoop.poles();
    dt.zeros = dt.closedLoop.zeros();
    dt.jury = jury(dt.closedLoop.denominator());
    dt.stable = dt.jury.stable;
    if (auto cond = linearStabilityConditions(discreteLoop(c, DiscretePlant::FirstOrder, false))) {
        dt.firstOrderRegion = *cond;
        dt.firstOrderEdges = regionEdges(dt.firstOrderRegion);
    }
    dt.linearStep = stepResponse(dt.closedLoop, o.reference_Hz, o.horizon_s);
    dt.linearMetrics =
        metricsOf(dt.linearStep, o.reference_Hz, o.reference_Hz * dt.closedLoop.dcGain(), dt.stable);

    sim.controller = LoopSimulationSpec::Controller::IncrementalPd;
    sim.gain1 = c.kpDis;
    sim.gain2 = c.kdDis;
    sim.ts_s = c.ts_s;
    sim.dutyMin = -duty; // the firmware drives both directions
    const LoopSimulation digital = simulateLoop(sim);
    dt.simulatedStep = digital.output;
    dt.simulatedDuty = digital.duty;
    dt.simulatedMetrics = metricsOf(dt.simulatedStep, o.reference_Hz, NAN);
    return r;
}

} // namespace ssl::lti
