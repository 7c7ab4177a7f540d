// The robot's real speed loop (firmware core: Hall speed estimate + incremental
// PD, on the host wheel plant) against what the controller design toolkit
// predicts for the same plant and gains. Two independent implementations —
// float firmware code with a Hall-edge speed estimate, and the toolkit's exact
// double-precision sampled-data simulation — must tell the same story.
#include "lti/ControllerDesign.h"
#include "lti/StepMetrics.h"
#include "firmware/core/SpeedController.h"
#include "firmware/ports/host/HostWheel.h"
#include "firmware/ports/host/WheelPlant.h"

#include <QtTest>

#include <cmath>

using namespace ssl;

namespace {

struct Measured
{
    lti::TimeSeries speed;
    lti::StepMetrics metrics;
};

lti::StepMetrics metricsOf(const lti::TimeSeries &s, double reference)
{
    lti::StepMetricsOptions o;
    o.reference = reference;
    return lti::measureStep(s, o);
}

// The firmware's SpeedController on the firmware's WheelPlant, fed the plant's
// true speed at each sample instant: the same loop the toolkit models, in the
// firmware's own float code (duty rounded to whole steps, as on the robot).
Measured runIdealMeasurement(float kpDis, float kdDis, float setpointHz, double duration)
{
    fw::WheelPlant plant;
    fw::SpeedController controller({kpDis, kdDis});
    Measured m;
    for (double t = 0.0; t < duration - 1e-9; t += 0.002) {
        m.speed.append(t, plant.hallHz());
        controller.update(setpointHz, plant.hallHz());
        plant.setDuty(controller.dutySteps());
        plant.advance(2000);
    }
    m.metrics = metricsOf(m.speed, setpointHz);
    return m;
}

// The whole wheel as on the robot: speed from Hall edge intervals (HostWheel).
// HostWheel runs the plant for a period before its first measurement, so its
// response starts one period late; times are taken from that first action.
Measured runFirmwareStep(float kpDis, float kdDis, float setpointHz, float deadTimeS, double duration)
{
    fw::WheelPlantParams plant; // thesis ch. 3 defaults, as in WheelMotorConfig
    plant.deadTimeS = deadTimeS;
    fw::SpeedControllerGains gains;
    gains.kpDis = kpDis;
    gains.kdDis = kdDis;
    fw::HostWheel wheel(plant, gains);
    wheel.setSetpointHz(setpointHz);
    Measured m;
    while (wheel.timeS() < duration + 0.002 - 1e-9) {
        wheel.step();
        m.speed.append(wheel.timeS() - 0.002, wheel.trueHz());
    }
    m.metrics = metricsOf(m.speed, setpointHz);
    return m;
}

} // namespace

class TestFirmwareMatchesDesign : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void thesisGains200Hz()
    {
        const lti::WheelMotorConfig config; // Kp_dis 0.21, Kd_dis 0.004, same plant numbers
        lti::ControllerDesignOptions options;
        options.reference_Hz = 200.0;
        options.horizon_s = 0.4;
        const auto design = lti::ControllerDesign::analyse(config, options);
        const lti::StepMetrics &predicted = design.discrete.linearMetrics;

        // 1. The firmware's controller and plant with an ideal speed measurement: the same
        //    loop, so the same figures up to float arithmetic and whole-step duty
        //    (±0.5 step ≈ ±0.45 Hz): 0.3 points of overshoot, 2 ms (one period) of timing.
        const Measured ideal = runIdealMeasurement(0.21f, 0.004f, 200.0f, 0.4);
        qInfo("predicted: overshoot %.2f %%, settling %.1f ms, rise %.1f ms", predicted.overshoot_pct,
              predicted.settlingTime_s * 1e3, predicted.riseTime_s * 1e3);
        qInfo("firmware, ideal speed sample: %.2f %%, %.1f ms, %.1f ms", ideal.metrics.overshoot_pct,
              ideal.metrics.settlingTime_s * 1e3, ideal.metrics.riseTime_s * 1e3);
        QVERIFY(std::abs(ideal.metrics.overshoot_pct - predicted.overshoot_pct) < 0.3);
        QVERIFY(std::abs(ideal.metrics.settlingTime_s - predicted.settlingTime_s) <= 0.002 + 1e-9);
        QVERIFY(std::abs(ideal.metrics.riseTime_s - predicted.riseTime_s) < 0.002);

        // 2. The firmware as on the robot, speed from Hall periods (thesis 3.1: counter
        //    from one rising edge to the next). From standstill the first period takes
        //    ~12 ms to complete, so the measured speed reads 0 while the wheel is already
        //    at 90 Hz; the controller sees a larger error for longer, pins the duty at 600,
        //    and the wheel rises faster and overshoots more than the ideal-sampler model
        //    predicts. Measured: 15.6 % vs 11.4 % overshoot, rise 21 vs 27 ms, settling
        //    100 vs 110 ms. Tolerance 6 points / 15 ms / 8 ms — the design model's known
        //    blind spot (it has no speed estimator), not noise. The steady state is exact.
        const Measured fw = runFirmwareStep(0.21f, 0.004f, 200.0f, 0.0f, 0.4);
        qInfo("firmware, Hall-edge estimate: %.2f %%, %.1f ms, %.1f ms", fw.metrics.overshoot_pct,
              fw.metrics.settlingTime_s * 1e3, fw.metrics.riseTime_s * 1e3);
        QVERIFY(fw.metrics.overshoot_pct > predicted.overshoot_pct); // the lag's sign is known
        QVERIFY(std::abs(fw.metrics.overshoot_pct - predicted.overshoot_pct) < 6.0);
        QVERIFY(std::abs(fw.metrics.settlingTime_s - predicted.settlingTime_s) < 0.015);
        QVERIFY(std::abs(fw.metrics.riseTime_s - predicted.riseTime_s) < 0.008);
        QVERIFY(std::abs(fw.speed.lastValue() - 200.0) < 1.0);
    }

    void delayMakesBothUnstable()
    {
        // With the 25 ms response delay both say the thesis's gains do not settle:
        // the toolkit by Jury, the firmware by a sustained oscillation.
        lti::ControllerDesignOptions options;
        options.includeDelay = true;
        const auto design = lti::ControllerDesign::analyse(lti::WheelMotorConfig{}, options);
        QVERIFY(!design.discrete.stable);
        const Measured fw = runFirmwareStep(0.21f, 0.004f, 200.0f, 0.025f, 1.0);
        double lateSwing = 0.0;
        for (size_t i = 0; i < fw.speed.size(); ++i)
            if (fw.speed.t[i] > 0.7)
                lateSwing = std::max(lateSwing, std::abs(fw.speed.value[i] - 200.0));
        QVERIFY2(lateSwing > 40.0, qPrintable(QString::number(lateSwing)));
        // Gains inside the delayed region settle in both.
        lti::WheelMotorConfig slow;
        slow.kpDis = 0.05;
        slow.kdDis = 0.002;
        QVERIFY(lti::ControllerDesign::analyse(slow, options).discrete.stable);
        const Measured settled = runFirmwareStep(0.05f, 0.002f, 200.0f, 0.025f, 1.0);
        QVERIFY(std::abs(settled.speed.lastValue() - 200.0) < 4.0);
    }
};

QTEST_APPLESS_MAIN(TestFirmwareMatchesDesign)
#include "tst_firmware_matches_design.moc"
