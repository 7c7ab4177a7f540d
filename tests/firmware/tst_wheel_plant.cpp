// WheelPlant against the analytic step response of G_act G_mot (thesis
// eqs. 3.20, 3.22): for a duty step D from rest,
//   f(t) = 0.9 D [1 - (tm e^{-t/tm} - ta e^{-t/ta}) / (tm - ta)],
// tm = 46.5 ms, ta = 0.25 ms; and the Hall transitions it produces.
#include "firmware/core/HallTransitionTable.h"
#include "firmware/ports/host/WheelPlant.h"

#include <QtTest>

#include <cmath>

using namespace ssl::fw;

namespace {
constexpr double kTm = 0.0465, kTa = 0.00025;
double stepResponse(double duty, double t)
{
    if (t <= 0) {
        return 0;
    }
    return 0.9 * duty * (1.0 - (kTm * std::exp(-t / kTm) - kTa * std::exp(-t / kTa)) / (kTm - kTa));
}
// integral of stepResponse from 0 to T [electrical revolutions]
double revolutions(double duty, double T)
{
    const double a = kTm * kTm * (1 - std::exp(-T / kTm)) - kTa * kTa * (1 - std::exp(-T / kTa));
    return 0.9 * duty * (T - a / (kTm - kTa));
}
} // namespace

class TestWheelPlant : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void stepMatchesAnalytic()
    {
        WheelPlant p;
        p.setDuty(600);
        for (int ms = 1; ms <= 500; ++ms) {
            p.advance(1000);
            const double expected = stepResponse(600, ms * 1e-3);
            QVERIFY2(std::abs(p.hallHz() - expected) < 0.05,
                     qPrintable(QString("t=%1 ms: %2 vs %3").arg(ms).arg(p.hallHz()).arg(expected)));
        }
        // thesis: 540 Hz final value; 63 % (340 Hz) near 47 ms
        QVERIFY(std::abs(p.hallHz() - 540.0) < 0.1);
        QVERIFY(std::abs(p.actuatorVolts() - 12.0) < 1e-3);
    }

    void timeConstantPoint()
    {
        WheelPlant p;
        p.setDuty(600);
        p.advance(46500 + 250); // tau_m (+ tau_act lag)
        QVERIFY(std::abs(p.hallHz() - 540.0 * 0.632) < 1.5);
    }

    void dcGain()
    {
        WheelPlant p;
        p.setDuty(100);
        p.advance(600000);
        QVERIFY(std::abs(p.hallHz() - 90.0) < 0.01); // 0.9 Hz per duty step (eq. 3.8)
        p.setDuty(-100);
        p.advance(800000);
        QVERIFY(std::abs(p.hallHz() + 90.0) < 0.01);
    }

    void clampsDuty()
    {
        WheelPlant p;
        p.setDuty(2000);
        QCOMPARE(p.appliedDuty(), int16_t(600));
    }

    void deadTime()
    {
        WheelPlantParams params;
        params.deadTimeS = 0.025f; // thesis Fig. 3.6
        WheelPlant p(params);
        p.setDuty(600);
        p.advance(24000);
        QCOMPARE(p.hallHz(), 0.0f);
        QCOMPARE(p.appliedDuty(), int16_t(0));
        p.advance(1000 + 46500);
        QVERIFY(std::abs(p.hallHz() - stepResponse(600, 0.0465)) < 0.5);
    }

    void load()
    {
        WheelPlantParams params;
        params.loadHz = -50.0f;
        WheelPlant p(params);
        p.setDuty(600);
        p.advance(700000);
        QVERIFY(std::abs(p.hallHz() - 490.0) < 0.1);
    }

    void hallTransitionsFollowRotation()
    {
        WheelPlant p;
        p.setDuty(600);
        hal::HallEdge edges[64];
        uint8_t state = p.hallState();
        uint64_t edgeCount = 0;
        uint16_t lastCount = 0;
        bool haveLast = false;
        for (int ms = 0; ms < 1000; ++ms) {
            p.advance(1000);
            size_t n = p.drainEdges(edges, 64);
            for (size_t i = 0; i < n; ++i) {
                QCOMPARE(hallStep(state, edges[i].state), 1); // forward, never a skipped step
                state = edges[i].state;
                if (ms > 700 && haveLast) {
                    // steady 540 Hz: 1e6 / (6 x 540) = 308.6 us between transitions
                    const uint16_t gap = static_cast<uint16_t>(edges[i].captureCount - lastCount);
                    QVERIFY2(gap >= 307 && gap <= 310, qPrintable(QString::number(gap)));
                }
                lastCount = edges[i].captureCount;
                haveLast = true;
                ++edgeCount;
            }
        }
        QCOMPARE(state, p.hallState());
        QCOMPARE(p.edgeOverflows(), 0u);
        // 6 transitions per electrical revolution
        const double expected = 6.0 * revolutions(600, 1.0); // ~3088.5
        QVERIFY2(std::abs(double(edgeCount) - expected) <= 1.5, qPrintable(QString::number(edgeCount)));
        QVERIFY(std::abs(p.electricalRevolutions() - revolutions(600, 1.0)) < 0.05);
    }

    void backwardRotation()
    {
        WheelPlant p;
        p.setDuty(-300);
        hal::HallEdge edges[64];
        uint8_t state = p.hallState();
        int n = 0;
        for (int ms = 0; ms < 200; ++ms) {
            p.advance(1000);
            const size_t k = p.drainEdges(edges, 64);
            for (size_t i = 0; i < k; ++i) {
                QCOMPARE(hallStep(state, edges[i].state), -1);
                state = edges[i].state;
                ++n;
            }
        }
        QVERIFY(n > 100);
        QVERIFY(p.netTransitions() == -n);
    }
};

QTEST_APPLESS_MAIN(TestWheelPlant)
#include "tst_wheel_plant.moc"
