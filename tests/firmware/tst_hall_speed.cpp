// HallSpeedEstimator on hand-made capture sequences (1 MHz counter):
// f_hall = 1 / P_e with P_e = 6 inter-transition gaps (thesis eqs. 3.1-3.4).
#include "firmware/core/HallSpeedEstimator.h"
#include "firmware/core/HallTransitionTable.h"
#include "firmware/core/MotorUnits.h"

#include <QtTest>

using namespace ssl::fw;

namespace {

// Feeds transitions with the given gaps, forward (+1) or backward (-1),
// starting after state `state` at `count`; returns the last count.
struct Feeder
{
    HallSpeedEstimator& est;
    int sector = 0; // of kHallSequence
    uint16_t count = 0;

    void step(int dir, uint16_t gap)
    {
        sector = (sector + (dir > 0 ? 1 : 5)) % 6;
        count = static_cast<uint16_t>(count + gap);
        est.onEdge(kHallSequence[sector], count);
    }
    void steps(int n, int dir, uint16_t gap)
    {
        for (int i = 0; i < n; ++i) {
            step(dir, gap);
        }
    }
};

} // namespace

class TestHallSpeed : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void transitionTable()
    {
        // forward 1 3 2 6 4 5 1
        QCOMPARE(hallStep(1, 3), 1);
        QCOMPARE(hallStep(5, 1), 1);
        QCOMPARE(hallStep(3, 1), -1);
        QCOMPARE(hallStep(1, 5), -1);
        QCOMPARE(hallStep(1, 2), 0); // skipped 3
        QCOMPARE(hallStep(1, 6), 0); // opposite
        QCOMPARE(hallStep(1, 1), 0); // no change
        QCOMPARE(hallStep(0, 1), 0);
        QCOMPARE(hallStep(1, 7), 0);
        QCOMPARE(hallStep(9, 1), 0);
    }

    void constantSpeed()
    {
        HallSpeedEstimator est;
        est.reset(kHallSequence[0], 0);
        Feeder f{est};
        f.step(1, 833); // first edge: starts the measurement, no period yet
        QCOMPARE(est.hallHz(), 0.0f);
        f.step(1, 833);
        // 1 MHz / (6 x 833 counts) = 200.08 Hz  (rpm = 60 x 200.08 / 8 = 1500.6)
        QVERIFY(qAbs(est.hallHz() - 200.080f) < 0.01f);
        f.steps(10, 1, 833);
        QVERIFY(qAbs(est.hallHz() - 200.080f) < 0.01f);
        QVERIFY(qAbs(hallHzToMotorRpm(est.hallHz()) - 1500.6f) < 0.1f);
        QVERIFY(!est.stalled());
        QCOMPARE(est.invalidTransitions(), 0u);
    }

    void averageOverOneElectricalPeriod()
    {
        HallSpeedEstimator est;
        est.reset(kHallSequence[0], 0);
        Feeder f{est};
        f.steps(7, 1, 1000); // 6 gaps of 1000: 166.67 Hz
        QVERIFY(qAbs(est.hallHz() - 166.667f) < 0.01f);
        f.step(1, 500); // window: 5 x 1000 + 500 = 5500 counts -> 1e6 / 5500 = 181.82 Hz
        QVERIFY(qAbs(est.hallHz() - 181.818f) < 0.01f);
        f.steps(5, 1, 500); // all 500: 1e6 / 3000 = 333.33 Hz
        QVERIFY(qAbs(est.hallHz() - 333.333f) < 0.01f);
    }

    void partialWindowAtStart()
    {
        HallSpeedEstimator est;
        est.reset(kHallSequence[0], 0);
        Feeder f{est};
        f.steps(3, 1, 1000); // 2 gaps: n f_c / (6 sum) = 2e6 / (6 x 2000) = 166.67 Hz
        QVERIFY(qAbs(est.hallHz() - 166.667f) < 0.01f);
    }

    void singleGapWindow()
    {
        HallConfig cfg;
        cfg.transitionsPerEstimate = 1;
        HallSpeedEstimator est(cfg);
        est.reset(kHallSequence[0], 0);
        Feeder f{est};
        f.steps(4, 1, 1000);
        f.step(1, 250); // 1e6 / (6 x 250) = 666.67 Hz at once
        QVERIFY(qAbs(est.hallHz() - 666.667f) < 0.01f);
    }

    void counterWrapAround()
    {
        HallSpeedEstimator est;
        est.reset(kHallSequence[0], 62000);
        Feeder f{est, 0, 62000};
        // 62000 -> 63000 -> ... -> 65000 -> 464 (66000 - 65536) -> 1464 ...
        for (int i = 0; i < 12; ++i) {
            f.step(1, 1000);
            if (i >= 1) {
                QVERIFY2(qAbs(est.hallHz() - 166.667f) < 0.01f, qPrintable(QString::number(est.hallHz())));
            }
        }
        QVERIFY(f.count < 62000); // really wrapped
    }

    void backwardIsNegative()
    {
        HallSpeedEstimator est;
        est.reset(kHallSequence[0], 0);
        Feeder f{est};
        f.steps(8, -1, 1000);
        QVERIFY(qAbs(est.hallHz() + 166.667f) < 0.01f);
    }

    void reversalPassesThroughZero()
    {
        HallSpeedEstimator est;
        est.reset(kHallSequence[0], 0);
        Feeder f{est};
        f.steps(8, 1, 1000);
        QVERIFY(est.hallHz() > 166.0f);
        f.step(-1, 2000); // turned around
        QCOMPARE(est.hallHz(), 0.0f);
        f.step(-1, 1000); // one backward gap: -1e6 / 6000
        QVERIFY(qAbs(est.hallHz() + 166.667f) < 0.01f);
    }

    void invalidTransitionsCountedAndHeld()
    {
        HallSpeedEstimator est;
        est.reset(kHallSequence[0], 0);
        Feeder f{est};
        f.steps(8, 1, 1000);
        const float before = est.hallHz();
        // skip a step: from sector s to s+2
        f.sector = (f.sector + 1) % 6;
        f.step(1, 1000);
        QCOMPARE(est.invalidTransitions(), 1u);
        QCOMPARE(est.hallHz(), before); // last estimate kept
        est.onEdge(7, static_cast<uint16_t>(f.count + 10)); // impossible state
        QCOMPARE(est.invalidTransitions(), 2u);
        est.onEdge(kHallSequence[f.sector], static_cast<uint16_t>(f.count + 20)); // back to a valid state
        QCOMPARE(est.invalidTransitions(), 3u); // 7 -> valid is not a valid step either
        f.count = static_cast<uint16_t>(f.count + 20);
        f.step(1, 1000); // restarts the measurement
        f.step(1, 1000); // first gap after the fault
        QVERIFY(qAbs(est.hallHz() - 166.667f) < 0.01f);
        QCOMPARE(est.invalidTransitions(), 3u);
    }

    void stallAfterTimeout()
    {
        HallSpeedEstimator est; // 30 ms stall timeout
        est.reset(kHallSequence[0], 0);
        Feeder f{est};
        f.steps(8, 1, 1000); // last edge at count 8000
        est.update(8000 + 1000);
        QVERIFY(est.hallHz() > 0.0f);
        uint16_t now = 9000;
        // control ticks every 2000 counts: 11000, 13000, ... still < 30000 after the edge
        while (static_cast<uint16_t>(now + 2000) < 8000 + 30000) {
            now = static_cast<uint16_t>(now + 2000);
            est.update(now);
            QVERIFY2(est.hallHz() > 0.0f, qPrintable(QString::number(now)));
        }
        est.update(8000 + 30000); // exactly the timeout
        QCOMPARE(est.hallHz(), 0.0f);
        QVERIFY(est.stalled());
        // first edge after a stall gives no period (the gap spans the stall)
        f.count = 40000;
        f.step(1, 0);
        QCOMPARE(est.hallHz(), 0.0f);
        f.step(1, 1000);
        QVERIFY(qAbs(est.hallHz() - 166.667f) < 0.01f);
    }

    void stallDetectionAcrossCounterWrap()
    {
        HallSpeedEstimator est;
        est.reset(kHallSequence[0], 60000);
        Feeder f{est, 0, 60000};
        f.steps(3, 1, 1000); // last edge at 63000
        est.update(63500);
        // 28 ms later, across the wrap: 63000 + 28000 = 91000 -> 25464
        est.update(static_cast<uint16_t>(63000 + 14000));
        est.update(static_cast<uint16_t>(63000 + 28000));
        QVERIFY(est.hallHz() > 0.0f);
        est.update(static_cast<uint16_t>(63000 + 30000));
        QCOMPARE(est.hallHz(), 0.0f);
    }
};

QTEST_APPLESS_MAIN(TestHallSpeed)
#include "tst_hall_speed.moc"
