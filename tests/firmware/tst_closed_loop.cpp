// Closed loop on the host plant: HostWheel = WheelPlant (G_act G_mot) +
// HallSpeedEstimator + SpeedController, thesis gains, 2 ms.
//
// Reference for the transient: the thesis's own discrete closed loop,
// eq. 3.46, simulated here as a difference equation. It predicts for a
// 200 Hz step: overshoot 12.1 %, peak at 64 ms, 2 % settling 114 ms. The
// simulated loop is not that idealisation: (a) the exact ZOH plant is
// 0.0379/(z - 0.9579) where eq. 3.39 rounds to 0.036/(z - 0.96) (5 % more
// loop gain), (b) speed comes from Hall periods averaged over one electrical
// period (5 ms at 200 Hz, i.e. ~2.5 ms of measurement delay the thesis
// ignores), (c) the actuator pole and Hall quantisation are included. Each
// adds overshoot and makes the peak earlier, so the test accepts the thesis
// overshoot up to +6 percentage points, its peak time -12 ms/+5 ms and 2 %
// settling up to 130 ms (thesis model: 114 ms).
// (The engine's design toolkit comparison is a separate station test.)
#include "firmware/ports/host/HostWheel.h"

#include <QtTest>

#include <cmath>
#include <vector>

using namespace ssl::fw;

namespace {

struct StepMetrics
{
    double overshootPct = 0;
    double peakTimeS = 0;
    double settling2PctS = 0;
};

StepMetrics metrics(const std::vector<double>& y, double target, double ts)
{
    StepMetrics m;
    double peak = -1e9;
    for (size_t k = 0; k < y.size(); ++k) {
        if (y[k] > peak) {
            peak = y[k];
            m.peakTimeS = double(k + 1) * ts;
        }
        if (std::abs(y[k] - target) > 0.02 * target) {
            m.settling2PctS = double(k + 1) * ts;
        }
    }
    m.overshootPct = 100.0 * (peak - target) / target;
    return m;
}

// Thesis eq. 3.46 with Kp_dis = 0.21, Kd_dis = 0.004, Ts = 2 ms.
std::vector<double> thesisDiscreteStep(double target, int samples)
{
    const double Ts = 0.002, kp = 0.21, kd = 0.004;
    const double b1 = 18 * (Ts * kp + kd), b0 = -18 * kd;
    const double a1 = -1.96 + 18 * (Ts * kp + kd), a0 = 0.96 - 18 * kd;
    std::vector<double> y = {0.0, 0.0};
    for (int k = 0; k < samples; ++k) {
        const double r1 = k >= 1 ? target : 0.0, r2 = k >= 2 ? target : 0.0;
        y.push_back(-a1 * y[y.size() - 1] - a0 * y[y.size() - 2] + b1 * r1 + b0 * r2);
    }
    return std::vector<double>(y.begin() + 3, y.end());
}

} // namespace

class TestClosedLoop : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void thesisReferenceIsWhatThesisSays()
    {
        const StepMetrics ref = metrics(thesisDiscreteStep(200.0, 500), 200.0, 0.002);
        QVERIFY(std::abs(ref.overshootPct - 12.06) < 0.1);
        QVERIFY(std::abs(ref.peakTimeS - 0.064) < 0.0025);
        QVERIFY(ref.settling2PctS <= 0.116); // thesis 3.3.3: "approximately 100 msec"
    }

    void step200HzSettles()
    {
        HostWheel wheel;
        wheel.setSetpointHz(200.0f);
        std::vector<double> trueHz;
        for (int k = 0; k < 500; ++k) {
            wheel.step();
            trueHz.push_back(wheel.trueHz());
        }
        // No steady-state error (integrator, thesis eq. 3.50).
        QVERIFY2(std::abs(wheel.trueHz() - 200.0) < 0.5, qPrintable(QString::number(wheel.trueHz())));
        QVERIFY(std::abs(wheel.measuredHz() - 200.0) < 0.5);
        // Steady duty: 200 Hz / 0.9 Hz per step = 222 steps (eq. 3.8).
        QVERIFY(std::abs(wheel.duty() - 222) <= 1);

        const StepMetrics ref = metrics(thesisDiscreteStep(200.0, 500), 200.0, 0.002);
        const StepMetrics m = metrics(trueHz, 200.0, 0.002);
        QVERIFY2(m.overshootPct >= ref.overshootPct - 1.0 && m.overshootPct <= ref.overshootPct + 6.0,
                 qPrintable(QString("overshoot %1 %").arg(m.overshootPct)));
        QVERIFY2(m.peakTimeS >= ref.peakTimeS - 0.012 && m.peakTimeS <= ref.peakTimeS + 0.005,
                 qPrintable(QString::number(m.peakTimeS)));
        QVERIFY2(m.settling2PctS <= 0.130, qPrintable(QString::number(m.settling2PctS)));
        // The initial duty is the hand-computed first controller step (442):
        // far from the clamp, so this step response is linear.
        HostWheel fresh;
        fresh.setSetpointHz(200.0f);
        QCOMPARE(fresh.step(), int16_t(442));
    }

    void reverse()
    {
        HostWheel wheel;
        wheel.setSetpointHz(-200.0f);
        wheel.run(400);
        QVERIFY(std::abs(wheel.trueHz() + 200.0) < 0.5);
        QVERIFY(std::abs(wheel.duty() + 222) <= 1);
    }

    void noWindupAfterSaturation()
    {
        HostWheel wheel;
        wheel.setSetpointHz(800.0f); // beyond the 540 Hz the motor can reach
        wheel.run(1000);
        QCOMPARE(wheel.duty(), int16_t(600));
        QVERIFY(std::abs(wheel.trueHz() - 540.0) < 1.0);
        // A positional PI without a clamped integrator would now carry
        // 105 x (800 - 540) x ~1 s = 27300 duty steps of wind-up. Here gamma
        // sat at 600, so the first step of the new setpoint already reverses:
        // CS = 0.21 x (-440) + 2 x (-440 - 260) = -1492 -> gamma = -600.
        wheel.setSetpointHz(100.0f);
        QCOMPARE(wheel.step(), int16_t(-600));
        double lastOutside = 0;
        for (int k = 1; k <= 300; ++k) {
            wheel.step();
            if (std::abs(wheel.trueHz() - 100.0) > 2.0) {
                lastOutside = k * 0.002;
            }
        }
        QVERIFY2(lastOutside < 0.25, qPrintable(QString::number(lastOutside)));
    }

    void rejectsLoad()
    {
        HostWheel wheel;
        wheel.setSetpointHz(200.0f);
        wheel.run(400);
        wheel.plant().setLoadHz(-50.0f); // load torque worth 50 Hz of speed
        wheel.run(400);
        QVERIFY(std::abs(wheel.trueHz() - 200.0) < 1.0);
        // the controller now supplies (200 + 50) / 0.9 = 278 steps
        QVERIFY(std::abs(wheel.duty() - 278) <= 1);
    }

    void thesisGainsDoNotTolerateTheMeasuredDelay()
    {
        // Thesis Fig. 3.6 shows a 25 ms response delay that its controller
        // design then ignores. Hand check: the design's loop crosses over near
        // 51 rad/s with ~67 deg phase margin; 25 ms of delay costs
        // 51 x 0.025 rad = 73 deg there, so the loop must oscillate (bounded
        // only by the duty clamp). Slower gains (Kp_dis 0.05, Kd_dis 0.001)
        // keep it stable.
        WheelPlantParams delayed;
        delayed.deadTimeS = 0.025f;
        HostWheel thesisGains(delayed);
        HostWheel slowGains(delayed, {0.05f, 0.001f});
        thesisGains.setSetpointHz(200.0f);
        slowGains.setSetpointHz(200.0f);
        thesisGains.run(2000);
        slowGains.run(2000);
        double lo = 1e9, hi = -1e9, slo = 1e9, shi = -1e9;
        for (int k = 0; k < 500; ++k) {
            thesisGains.step();
            slowGains.step();
            lo = std::min(lo, double(thesisGains.trueHz()));
            hi = std::max(hi, double(thesisGains.trueHz()));
            slo = std::min(slo, double(slowGains.trueHz()));
            shi = std::max(shi, double(slowGains.trueHz()));
        }
        QVERIFY2(hi - lo > 100.0, qPrintable(QString("%1..%2").arg(lo).arg(hi)));
        QVERIFY2(slo > 198.0 && shi < 202.0, qPrintable(QString("%1..%2").arg(slo).arg(shi)));
    }
};

QTEST_APPLESS_MAIN(TestClosedLoop)
#include "tst_closed_loop.moc"
